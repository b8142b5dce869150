// A flat mesh camera, all faces looking the same way: an orthographic camera in disguise.
#declare Floor_Reflection = 0.25;
#include "room.inc"
#include "mesh_camera.inc"
#declare Faces = FlatMesh(image_width, image_height, 5)
camera {
    mesh_camera { 1 0
        mesh { Faces LookFrom(<1, 4, -4>, <0, 1, 5>) }
    }
    location <0, 0, -0.01>
}
