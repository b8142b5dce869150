#version 120
// osgPovMaterial: the parts of POV-Ray's surface model that both stages of the surface program
// use. The same source is compiled once as a vertex and once as a fragment shader object: the
// fragment stage encodes shaded colours, and surfaces without any light (the ambient-only
// "level 0" of the paper) get their constant colour computed and encoded per vertex.

#pragma import_defines(POV_GAMMA, POV_GAMMA_NEUTRAL, POV_WORKING_GAMMA_ONE, POV_LEGACY_TRANSPARENCY, POV_FOG_COUNT, POV_FOG_TURBULENCE, POV_RAW_OUTPUT, POV_MIRROR)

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
#if defined(POV_RAW_OUTPUT) || defined(POV_MIRROR)
    // Numerical-stability tests and the mirror pass read the working values themselves.
    return c;
#endif
    c = clamp(c, 0.0, 1.0);
#if defined(POV_GAMMA) && !defined(POV_GAMMA_NEUTRAL)
#ifndef POV_WORKING_GAMMA_ONE
    c = pow(c, vec3(povWorkingGamma));
#endif
    c = clamp(povSrgbEncode(c), 0.0, 1.0);
#endif
    return c;
}

#ifdef POV_FOG_COUNT
// POV-Ray's fogs (docs/fog.md): rgb and filter; type (1 constant, 2 ground), distance,
// transmit, fog_alt; unit up and fog_offset.
uniform vec4 povFogColor[POV_FOG_COUNT];
uniform vec4 povFogParams[POV_FOG_COUNT];
uniform vec4 povFogUp[POV_FOG_COUNT];

// ∫ density dh of the ground fog, whose density is 1 below h = 0 and 1 / (1 + h²) above.
float povGroundFogIntegral(float h)
{
    return h <= 0.0 ? h : atan(h);
}

// The optical depth of fog i along the ray origin + t·dir, t from 0 to depth; depth < 0: the
// ray hits nothing (POV-Ray's 2·10^10, taken to its limit so that floats keep their precision).
float povFogDepthUnstirred(int i, vec3 origin, vec3 dir, float depth)
{
    float distance = povFogParams[i].y;
    bool miss = depth < 0.0;
    if (povFogParams[i].x < 1.5)
        return (miss ? 2e10 : depth) / distance;
    float alt = povFogParams[i].w;
    vec3 up = povFogUp[i].xyz;
    float offset = povFogUp[i].w;
    float rise = dot(dir, up);
    if (abs(alt) < 1e-30)
    {
        // fog_alt 0 (POV-Ray's default) is the limit of a thin fog: full density below the
        // offset, none above. POV-Ray divides by zero here; the limit keeps the result finite.
        float below = offset - dot(origin, up); // > 0: the ray starts in the fog
        float length = miss ? 1e30 : depth;
        float inFog = rise > 0.0 ? clamp(below / rise, 0.0, length)
                    : rise < 0.0 ? length - clamp(below / rise, 0.0, length)
                                 : (below > 0.0 ? length : 0.0);
        return inFog / distance;
    }
    float s = (dot(origin, up) - offset) / alt;
    if (miss)
    {
        // Rays that rise leave through a finite amount of fog; the others stay in it.
        return rise > 0.0 ? alt * (1.5707963267948966 - povGroundFogIntegral(s)) /
                                (distance * rise)
                          : 1e30;
    }
    float e = (dot(origin + dir * depth, up) - offset) / alt;
    // POV-Ray's mean density over the segment, exact from the integral; level rays: the density.
    float density = abs(s - e) > 1e-10
                        ? (povGroundFogIntegral(s) - povGroundFogIntegral(e)) / (s - e)
                        : (s <= 0.0 ? 1.0 : 1.0 / (1.0 + s * s));
    return depth * density / distance;
}

#ifdef POV_FOG_TURBULENCE
// Fog i's turbulence: (lambda, omega, octaves, turb_depth), and its vector (w: 1 when the fog
// has turbulence). The noise is the povF copy of pov_pattern.frag's (MaterialLibrary).
uniform vec4 povFogTurbulence[POV_FOG_COUNT];
uniform vec4 povFogTurbulenceVector[POV_FOG_COUNT];
uniform vec4 povFNoiseParams; // (w) the scene's noise generator
float povFNoise(vec3 p);

// POV-Ray's Turbulence(): octaves of noise, lambda times finer and omega times weaker each;
// with the range-corrected generators 2·noise − 0.5, the first octave clamped to [0, 1].
float povFogTurbulenceValue(int i, vec3 q)
{
    vec4 t = povFogTurbulence[i];
    bool corrected = povFNoiseParams.w > 1.5;
    float n = povFNoise(q);
    float value = corrected ? clamp(2.0 * n - 0.5, 0.0, 1.0) : n;
    float l = t.x;
    float o = t.y;
    for (int k = 2; k <= 10; ++k)
    {
        if (float(k) > t.z)
            break;
        n = povFNoise(q * l);
        value += o * (corrected ? 2.0 * n - 0.5 : n);
        l *= t.x;
        o *= t.y;
    }
    return value;
}
#endif

// With turbulence POV-Ray thins the fog along a ray that ends on a surface by the noise at the
// segment's midpoint, scaled per axis by the turbulence vector, less so the longer the ray
// (docs/fog.md): the optical depth times 1 − e^(−depth/distance) · min(1, T · turb_depth).
float povFogDepth(int i, vec3 origin, vec3 dir, float depth)
{
    float opticalDepth = povFogDepthUnstirred(i, origin, dir, depth);
#ifdef POV_FOG_TURBULENCE
    if (depth >= 0.0 && povFogTurbulenceVector[i].w > 0.5)
    {
        vec3 q = (origin + dir * (0.5 * depth)) * povFogTurbulenceVector[i].xyz;
        float k = exp(-depth / povFogParams[i].y);
        opticalDepth *= 1.0 - k * min(1.0, povFogTurbulenceValue(i, q) * povFogTurbulence[i].w);
    }
#endif
    return opticalDepth;
}

// What fog i lets through along the ray: max(e^−depth, transmit). A negative distance
// brightens (POV-Ray then clips); kept finite for floats.
float povFogAttenuation(int i, vec3 origin, vec3 dir, float depth)
{
    return max(exp(clamp(-povFogDepth(i, origin, dir, depth), -80.0, 80.0)), povFogParams[i].z);
}

// Fog i's tint of what it lets through: its filter share of its colour.
vec3 povFogTint(int i)
{
    float filter = povFogColor[i].a;
    return vec3(1.0 - filter) + filter * povFogColor[i].rgb;
}

// The ray's colour seen through every fog, in linear working colour: each fog lets
// max(e^−depth, transmit) through, tinted by its filter, and adds its colour for the rest.
vec3 povApplyFog(vec3 c, vec3 origin, vec3 dir, float depth)
{
    vec3 through = vec3(1.0);
    vec3 added = vec3(0.0);
    for (int i = 0; i < POV_FOG_COUNT; ++i)
    {
        float att = povFogAttenuation(i, origin, dir, depth);
        through *= att * povFogTint(i);
        added += (1.0 - att) * povFogColor[i].rgb;
    }
    return added + through * c;
}

// What of a light's colour comes through every fog on its way (media_attenuation): the same
// share and tint as of a ray's colour, and none of the fogs' own colour (checked with povray:
// a light 50 units away through a fog of distance 20 arrives at e^−2.5, tinted by its filter).
vec3 povFogThrough(vec3 origin, vec3 dir, float depth)
{
    vec3 through = vec3(1.0);
    for (int i = 0; i < POV_FOG_COUNT; ++i)
    {
        through *= povFogAttenuation(i, origin, dir, depth) * povFogTint(i);
    }
    return through;
}
#endif

// Where the ray o + t·d, in a solid's own coordinates, lies inside a box (lo to hi) or a sphere
// (centre, radius): t0 ≥ t1 where it misses. What media containers and the shadow rays through
// them cast against (pov_media.frag, pov_light.glsl).
vec2 povSolidSpan(vec3 o, vec3 d, bool box, vec3 lo, vec3 hi, vec4 sphere)
{
    if (box)
    {
        d += vec3(equal(d, vec3(0.0))) * 1e-30; // a slab the ray runs along: no division by 0
        vec3 a = (lo - o) / d;
        vec3 b = (hi - o) / d;
        vec3 near = min(a, b);
        vec3 far = max(a, b);
        return vec2(max(max(near.x, near.y), near.z), min(min(far.x, far.y), far.z));
    }
    vec3 oc = o - sphere.xyz;
    float qa = dot(d, d);
    float qb = dot(oc, d);
    float disc = qb * qb - qa * (dot(oc, oc) - sphere.w * sphere.w);
    if (disc < 0.0 || qa <= 0.0)
        return vec2(1.0, -1.0);
    float root = sqrt(disc);
    return vec2(-qb - root, -qb + root) / qa;
}
