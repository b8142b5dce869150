#version 120
// osgShadowExt transparent-caster stage: each surface a transparent object puts between the light
// and a receiver filters the light by pigment · filter + transmit per channel (pov-model.md §5;
// a closed object filters twice). rgb blends by multiplication, alpha keeps the nearest distance
// (a MIN blend); the receiver applies rgb only beyond that distance.

#pragma import_defines(POV_PATTERN, POV_PIGMENT_MAP, POV_PATTERN_FUNCTION)

// A patterned pigment filters by its own colour at the crossing (pov_pattern.frag, which this
// program links); pigment maps and function patterns have their code only in the surface
// programs, so those filter by the stand-in colour (MaterialParams::pigment).
#if defined(POV_PATTERN) && !defined(POV_PIGMENT_MAP) && !defined(POV_PATTERN_FUNCTION)
#define POV_TRANSMIT_PATTERN
void povPatternPigment(out vec3 rgb, out vec2 ft);
#endif

uniform float povCasterOrthographic;
uniform vec3 povPigment;
uniform vec2 povFilterTransmit;

varying vec4 povCasterEye;

void main()
{
    vec3 eye = povCasterEye.xyz / povCasterEye.w;
    float d = povCasterOrthographic > 0.5 ? -eye.z : length(eye);
#ifdef POV_TRANSMIT_PATTERN
    vec3 rgb;
    vec2 ft;
    povPatternPigment(rgb, ft);
    vec3 transmittance = max(rgb * ft.x + ft.y, 0.0);
#else
    vec3 transmittance = max(povPigment * povFilterTransmit.x + povFilterTransmit.y, 0.0);
#endif
    gl_FragColor = vec4(transmittance, d);
}
