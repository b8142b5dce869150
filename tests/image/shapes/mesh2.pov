// Shape mask scene (see mask.inc): a mesh2 octahedron with normals, and a small triangle
// beside it
#include "mask.inc"
mesh2 {
    vertex_vectors { 9,
        <0, 1.4, 0>, <-1.3, 0, -0.4>, <0.2, 0, -1.3>, <1.4, 0, 0.3>, <-0.1, 0, 1.2>,
        <0, -1.2, 0.1>, <1.3, 1, 0>, <1.9, 1.1, 0>, <1.6, 1.5, 0> }
    normal_vectors { 6, y, -x, -z, x, z, -y }
    face_indices { 9,
        <0, 1, 2>, <0, 2, 3>, <0, 3, 4>, <0, 4, 1>, <5, 2, 1>, <5, 3, 2>, <5, 4, 3>, <5, 1, 4>,
        <6, 7, 8> }
    normal_indices { 8,
        <0, 1, 2>, <0, 2, 3>, <0, 3, 4>, <0, 4, 1>, <5, 2, 1>, <5, 3, 2>, <5, 4, 3>, <5, 1, 4> }
    rotate <0, 20, 15>
}
