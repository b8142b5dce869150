#version 120
// osgShadowExt caster stage: radial distance for cube faces and perspective maps, distance along
// the axis for orthographic maps (the light's plane is at eye z = 0).

#pragma import_defines(POV_IMPOSTOR_SPHERE)

uniform float povCasterOrthographic;

varying vec4 povCasterEye;

#ifdef POV_IMPOSTOR_SPHERE
bool povImpostorHit(bool orthographic, float forward, bool bothSides, out vec3 point,
                    out vec3 normal, out vec4 eyePoint);
#endif

void main()
{
#ifdef POV_IMPOSTOR_SPHERE
    // A sphere's box: the sphere's own point (a light camera looks along −z).
    vec3 point, normal;
    vec4 hit;
    if (!povImpostorHit(povCasterOrthographic > 0.5, -1.0, false, point, normal, hit))
        discard;
    vec3 eye = hit.xyz;
#else
    vec3 eye = povCasterEye.xyz / povCasterEye.w;
#endif
    float d = povCasterOrthographic > 0.5 ? -eye.z : length(eye);
    gl_FragColor = vec4(d, 0.0, 0.0, 1.0);
}
