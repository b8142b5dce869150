#version 120
// osgShadowExt transparent-caster stage: each surface a transparent object puts between the light
// and a receiver filters the light by pigment · filter + transmit per channel (pov-model.md §5;
// a closed object filters twice). rgb blends by multiplication, alpha keeps the nearest distance
// (a MIN blend); the receiver applies rgb only beyond that distance.

#pragma import_defines(POV_IMPOSTOR_SPHERE, POV_PATTERN, POV_PIGMENT_MAP, POV_PATTERN_FUNCTION)

// A patterned pigment filters by its own colour at the crossing (pov_pattern.frag, which this
// program links); pigment maps and function patterns have their code only in the surface
// programs, so those filter by the stand-in colour (MaterialParams::pigment).
#if defined(POV_PATTERN) && !defined(POV_PIGMENT_MAP) && !defined(POV_PATTERN_FUNCTION)
#define POV_TRANSMIT_PATTERN
void povPatternPigment(out vec3 rgb, out vec2 ft);
void povPatternPigmentAt(vec3 p, out vec3 rgb, out vec2 ft);
uniform mat4 povPatternMatrix;
#endif
#ifdef POV_IMPOSTOR_SPHERE
bool povImpostorHit(bool orthographic, float forward, bool bothSides, vec3 viewer,
                    out vec3 point, out vec3 normal, out vec4 eyePoint);
#endif
// pov_shadow_caster.frag's: the distance from the light sample less the map's reach.
float povCasterDistance(vec3 eye, bool orthographic, float reach);

uniform float povCasterOrthographic;
uniform float povCasterReach;
uniform vec3 povPigment;
uniform vec2 povFilterTransmit;

varying vec4 povCasterEye;

void main()
{
#ifdef POV_IMPOSTOR_SPHERE
    // A sphere's box: the sphere's near and far sides both filter (a light camera looks
    // along −z).
    vec3 point, normal;
    vec4 hit;
    if (!povImpostorHit(povCasterOrthographic > 0.5, -1.0, true, vec3(0.0, 0.0, povCasterReach),
                        point, normal, hit))
        discard;
    vec3 eye = hit.xyz;
#else
    vec3 eye = povCasterEye.xyz / povCasterEye.w;
#endif
    float d = povCasterDistance(eye, povCasterOrthographic > 0.5, povCasterReach);
#ifdef POV_TRANSMIT_PATTERN
    vec3 rgb;
    vec2 ft;
#ifdef POV_IMPOSTOR_SPHERE
    vec4 patternPoint = povPatternMatrix * vec4(point, 1.0);
    povPatternPigmentAt(patternPoint.xyz / patternPoint.w, rgb, ft);
#else
    povPatternPigment(rgb, ft);
#endif
    vec3 transmittance = max(rgb * ft.x + ft.y, 0.0);
#else
    vec3 transmittance = max(povPigment * povFilterTransmit.x + povFilterTransmit.y, 0.0);
#endif
    gl_FragColor = vec4(transmittance, d);
}
