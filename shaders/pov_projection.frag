#version 120
// osgPovMaterial projection screen pass: the pixel's ray, as POV-Ray casts it, reads the scene
// rendered around the eye; where the projection casts no ray the pixel is black.

uniform sampler2D povRayDirections;
uniform samplerCube povProjectionCube;

varying vec2 povScreen;

void main()
{
    vec4 ray = texture2D(povRayDirections, povScreen);
    gl_FragColor = ray.a > 0.5 ? vec4(textureCube(povProjectionCube, ray.xyz).rgb, 1.0)
                               : vec4(0.0, 0.0, 0.0, 1.0);
}
