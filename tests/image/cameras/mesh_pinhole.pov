// A mesh camera of one triangle a pixel on a sphere around the eye: a pinhole camera in
// disguise, which osgPov draws as the perspective camera it makes up.
#declare Floor_Reflection = 0.25;
#include "room.inc"
#include "mesh_camera.inc"
#declare Faces = PinholeMesh(image_width, image_height, 64, 0)
camera {
    mesh_camera { 1 0
        mesh { Faces LookFrom(<0.5, 1.5, 0.3>, <0, 1, 5>) }
    }
    location <0, 0, -0.01>
}
