#version 120
// osgPovMaterial: the parts of POV-Ray's surface model that both stages of the surface program
// use. The same source is compiled once as a vertex and once as a fragment shader object: the
// fragment stage encodes shaded colours, and surfaces without any light (the ambient-only
// "level 0" of the paper) get their constant colour computed and encoded per vertex.

#pragma import_defines(POV_GAMMA, POV_GAMMA_NEUTRAL, POV_WORKING_GAMMA_ONE, POV_LEGACY_TRANSPARENCY)

uniform vec3 povAmbientLight;
uniform float povWorkingGamma;
uniform vec3 povAmbient;
uniform vec3 povEmission;

// How much of the surface's own colour the pigment's filter and transmit (ft) leave
// (pov-model.md §1.2).
float povOpacity(vec3 pigment, vec2 ft)
{
#ifdef POV_LEGACY_TRANSPARENCY
    return 1.0 - (ft.x * max(pigment.r, max(pigment.g, pigment.b)) + ft.y);
#else
    return 1.0 - ft.x - ft.y;
#endif
}

// Ambient and emission: the colour of a surface that no light reaches.
vec3 povAmbientColor(vec3 pigment, float opacity)
{
    return pigment * (povAmbient * povAmbientLight + povEmission) * opacity;
}

// sRGB's curve 1.055·x^(1/2.4) − 0.055 from three square roots instead of a pow (exp2 and log2,
// the most expensive per-pixel step on a software rasterizer). The four weights were fitted by
// iteratively reweighted least squares on [0.0031308, 1]; the largest error is 0.012 of an 8-bit
// level, so the 8-bit output matches the exact curve's.
vec3 povSrgbEncode(vec3 x)
{
    vec3 s1 = sqrt(x);
    vec3 s2 = sqrt(s1);
    vec3 s3 = sqrt(s2);
    vec3 curve = 0.64237886 * s1 + 0.71211042 * s2 - 0.33687392 * s3 - 0.01756949 * x;
    return mix(curve, 12.92 * x, step(x, vec3(0.0031308)));
}

// Working colour → output (pov-model.md §3): sRGB(v^assumed_gamma) for 3.7 scenes, the values
// as they are for legacy ones; never clamped before this point. Both curves are monotonic and
// keep 0 and 1, so clamping first gives the same result.
vec3 povEncodeOutput(vec3 c)
{
    c = clamp(c, 0.0, 1.0);
#if defined(POV_GAMMA) && !defined(POV_GAMMA_NEUTRAL)
#ifndef POV_WORKING_GAMMA_ONE
    c = pow(c, vec3(povWorkingGamma));
#endif
    c = clamp(povSrgbEncode(c), 0.0, 1.0);
#endif
    return c;
}
