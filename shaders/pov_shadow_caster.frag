#version 120
// osgShadowExt caster stage: radial distance for cube faces and perspective maps, distance along
// the axis for orthographic maps, both less the map's reach: the eye sits `reach` ahead of the
// light sample (at eye (0, 0, reach); ShadowTiles.h), so eye coordinates stay small and the
// difference is exact where the sample is far (pov_shadow.frag reads it alike).

#pragma import_defines(POV_IMPOSTOR_SPHERE)

uniform float povCasterOrthographic;
uniform float povCasterReach;

varying vec4 povCasterEye;

#ifdef POV_IMPOSTOR_SPHERE
bool povImpostorHit(bool orthographic, float forward, bool bothSides, vec3 viewer,
                    out vec3 point, out vec3 normal, out vec4 eyePoint);
#endif
// pov_shadow_distance.glsl's: the distance from the light sample less the map's reach.
float povCasterDistance(vec3 eye, bool orthographic, float reach);

void main()
{
#ifdef POV_IMPOSTOR_SPHERE
    // A sphere's box: the sphere's own point (a light camera looks along −z).
    vec3 point, normal;
    vec4 hit;
    if (!povImpostorHit(povCasterOrthographic > 0.5, -1.0, false, vec3(0.0, 0.0, povCasterReach),
                        point, normal, hit))
        discard;
    vec3 eye = hit.xyz;
#else
    vec3 eye = povCasterEye.xyz / povCasterEye.w;
#endif
    float d = povCasterDistance(eye, povCasterOrthographic > 0.5, povCasterReach);
    gl_FragColor = vec4(d, 0.0, 0.0, 1.0);
}

