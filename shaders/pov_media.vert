#version 120
// osgPovMaterial media: one triangle over the whole screen (MaterialLibrary::createMedia); the
// fragment stage casts each pixel's ray through the container itself.

varying vec2 povMediaNdc;

void main()
{
    povMediaNdc = gl_Vertex.xy; // (-1, -1), (3, -1), (-1, 3)
    gl_Position = vec4(gl_Vertex.xy, 0.0, 1.0);
}
