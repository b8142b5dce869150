// A mesh camera whose faces leave the sphere toward the image's edges, bending the view like a
// barrel lens: its rays meet in no point, and osgPov reads them from a cube around the point
// nearest them all.
#declare Floor_Reflection = 0.25;
#include "room.inc"
#include "mesh_camera.inc"
#declare Faces = PinholeMesh(image_width, image_height, 80, 0.15)
camera {
    mesh_camera { 1 0
        mesh { Faces LookFrom(<0.5, 1.5, 0.3>, <0, 1, 5>) }
    }
    location <0, 0, -0.01>
}
