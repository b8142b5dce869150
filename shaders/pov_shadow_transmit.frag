#version 120
// osgShadowExt transparent-caster stage: each surface a transparent object puts between the light
// and a receiver filters the light by pigment · filter + transmit per channel (pov-model.md §5;
// a closed object filters twice). rgb blends by multiplication, alpha keeps the nearest distance
// (a MIN blend); the receiver applies rgb only beyond that distance.

uniform float povCasterOrthographic;
uniform vec3 povPigment;
uniform vec2 povFilterTransmit;

varying vec4 povCasterEye;

void main()
{
    vec3 eye = povCasterEye.xyz / povCasterEye.w;
    float d = povCasterOrthographic > 0.5 ? -eye.z : length(eye);
    vec3 transmittance = max(povPigment * povFilterTransmit.x + povFilterTransmit.y, 0.0);
    gl_FragColor = vec4(transmittance, d);
}
