// Distribution 2: two pinhole meshes side by side, the left half of the image seen from one eye
// and the right half from another 0.4 units away; osgPov reads each half from its own cube.
#declare Floor_Reflection = 0.25;
#include "room.inc"
#include "mesh_camera.inc"
#declare Half = PinholeMesh(image_width / 2, image_height, 50, 0)
camera {
    mesh_camera { 1 2
        mesh { Half LookFrom(<0.3, 1.5, 0.3>, <0, 1, 5>) }
        mesh { Half LookFrom(<0.7, 1.5, 0.3>, <0, 1, 5>) }
    }
    location <0, 0, -0.01>
}
