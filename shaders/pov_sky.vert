#version 120
// osgPovMaterial sky: one triangle over the whole screen at the far end (depth 1), so that
// every pixel no surface covers sees the sky_sphere (pov-model.md §8). It hands the fragment
// stage the world-space point of its pixel on the camera's z = 0 clip plane, homogeneous, from
// which the ray direction follows exactly for any camera matrix.

uniform mat4 osg_ViewMatrixInverse;

varying vec4 povSkyPoint;

void main()
{
    vec2 corner = gl_Vertex.xy; // (-1, -1), (3, -1), (-1, 3)
    gl_Position = vec4(corner, 1.0, 1.0);
    povSkyPoint = osg_ViewMatrixInverse * (gl_ProjectionMatrixInverse * vec4(corner, 0.0, 1.0));
}
