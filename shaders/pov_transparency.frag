#version 120
#pragma import_defines(POV_TRANSPARENT, POV_GAMMA, POV_GAMMA_NEUTRAL, POV_WORKING_GAMMA_ONE, POV_RAW_OUTPUT, POV_MIRROR)
#ifdef POV_TRANSPARENT
#extension GL_ARB_texture_rectangle : require
#endif
// Declared outside the variant's part: a shader with no declaration at all does not compile.
uniform float povWorkingGamma;
#ifdef POV_TRANSPARENT
// osgPovMaterial: what lies behind a see-through surface (or below a texture layer). The draw
// (TransparencyDraw) copies the framebuffer under the surface into a rectangle texture just
// before the surface is drawn; this reads it back at the pixel and undoes the output encoding.

uniform sampler2DRect povBehindMap;

// The inverse of povEncodeOutput (pov_common.glsl): output → working values. The framebuffer
// holds values clipped to [0, 1], so brighter ones come back as 1.
vec3 povDecodeOutput(vec3 c)
{
#if defined(POV_RAW_OUTPUT) || defined(POV_MIRROR)
    return c;
#endif
#if defined(POV_GAMMA) && !defined(POV_GAMMA_NEUTRAL)
    vec3 linear = mix(pow((c + 0.055) / 1.055, vec3(2.4)), c / 12.92, step(c, vec3(0.04045)));
#ifdef POV_WORKING_GAMMA_ONE
    return linear;
#else
    return pow(linear, vec3(1.0 / povWorkingGamma));
#endif
#else
    return c;
#endif
}

vec3 povBehind()
{
    return povDecodeOutput(texture2DRect(povBehindMap, gl_FragCoord.xy).rgb);
}
#endif
