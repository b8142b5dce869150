#version 120
// osgPovMaterial projection screen pass: one triangle over the viewport; each pixel finds its
// ray in the directions texture at its own texel (ProjectionCube).

varying vec2 povScreen;

void main()
{
    vec2 corner = gl_Vertex.xy; // (-1, -1), (3, -1), (-1, 3)
    gl_Position = vec4(corner, 0.0, 1.0);
    povScreen = 0.5 * corner + 0.5;
}
