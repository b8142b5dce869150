#version 120
// osgPovMaterial sky layer: one pigment of a sky_sphere at the ray's unit direction. The sky's
// program holds one copy of this file and of pov_pattern.frag per pigment, every "pov" name
// turned into "povS<k>" and every "POV_" define into "POVS<k>_" (MaterialLibrary's sky
// program), so that each layer can be another pattern; pov_sky.frag composes them.
#pragma import_defines(POV_PATTERN)

uniform vec3 povPigment;
uniform vec2 povFilterTransmit;
#ifdef POV_PATTERN
// Unit world direction, taken as a point through the inverse sky and pigment transforms.
uniform mat4 povPatternMatrix;
void povPatternPigmentAt(vec3 p, out vec3 rgb, out vec2 ft);
#endif

void povSkyLayerPigment(vec3 direction, out vec3 rgb, out vec2 ft)
{
    rgb = povPigment;
    ft = povFilterTransmit;
#ifdef POV_PATTERN
    povPatternPigmentAt((povPatternMatrix * vec4(direction, 1.0)).xyz, rgb, ft);
#endif
}
