// Mesh cameras for the camera tests (written here): one small triangle a pixel, row by row from
// the top, each facing where a camera would look through that pixel, and a macro that puts a
// mesh at an eye looking at a point.
#include "transforms.inc"

// A pinhole camera of `Angle` degrees across: the triangles' corners on a unit sphere around
// the eye (their normals then pass near it), then moved back by `Barrel` · (x² + y²), which
// tilts the faces outward more toward the edges and bends the view like a lens.
#macro PinholeMesh(W, H, Angle, Barrel)
  #local F = 0.5 * (W / H) / tan(radians(Angle) / 2);
  #local Px = 1 / H;
  mesh {
    #local J = 0;
    #while (J < H)
      #local I = 0;
      #while (I < W)
        #local C = <(I + 0.5) * Px - 0.5 * W / H, 0.5 - (J + 0.5) * Px, F>;
        #local A = vnormalize(C + <0, Px * 0.4, 0>);
        #local B = vnormalize(C + <Px * 0.35, -Px * 0.2, 0>);
        #local D = vnormalize(C + <-Px * 0.35, -Px * 0.2, 0>);
        triangle { A - Barrel * (A.x * A.x + A.y * A.y) * z,
                   B - Barrel * (B.x * B.x + B.y * B.y) * z,
                   D - Barrel * (D.x * D.x + D.y * D.y) * z }
        #local I = I + 1;
      #end
      #local J = J + 1;
    #end
  }
#end

// An orthographic camera `Height` units high: a flat grid of triangles all facing +z.
#macro FlatMesh(W, H, Height)
  #local Px = Height / H;
  mesh {
    #local J = 0;
    #while (J < H)
      #local I = 0;
      #while (I < W)
        #local C = <(I + 0.5 - W / 2) * Px, (H / 2 - J - 0.5) * Px, 0>;
        triangle { C + <0, Px * 0.4, 0>, C + <Px * 0.35, -Px * 0.2, 0>,
                   C + <-Px * 0.35, -Px * 0.2, 0> }
        #local I = I + 1;
      #end
      #local J = J + 1;
    #end
  }
#end

// The mesh's +z turned toward `At`, its origin moved to `Eye`.
#macro LookFrom(Eye, At)
  transform { Reorient_Trans(z, At - Eye) }
  translate Eye
#end
