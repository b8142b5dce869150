#version 120
// osgShadowExt caster stage: radial distance for cube faces and perspective maps, distance along
// the axis for orthographic maps (the light's plane is at eye z = 0).

uniform float povCasterOrthographic;

varying vec4 povCasterEye;

void main()
{
    vec3 eye = povCasterEye.xyz / povCasterEye.w;
    float d = povCasterOrthographic > 0.5 ? -eye.z : length(eye);
    gl_FragColor = vec4(d, 0.0, 0.0, 1.0);
}
