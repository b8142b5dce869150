#version 120
// osgShadowExt receiver stage, linked into osgPovMaterial's surface program: POV-Ray's shadow
// rays (shared/docs/pov-model.md §5, §4.7) answered from a shadow-map atlas. Every map stores,
// per texel, the distance from its light sample to the nearest caster: radial for cube faces and
// perspective maps, along the axis for orthographic ones. One sampler serves all lights.
#pragma import_defines(POV_SHADOWS, POV_LIGHT_COUNT, POV_SHADOW_SAMPLES, POV_SHADOW_TRANSMIT, POV_SHADOW_FILTERED)

#if defined(POV_SHADOWS) && defined(POV_LIGHT_COUNT) && defined(POV_SHADOW_SAMPLES)

uniform sampler2D povShadowAtlas;
// x: tile edge N in texels, y: tiles per atlas row, z, w: 1 / atlas width and height
uniform vec4 povShadowLayout;
// x: 0 no map, 1 cube (6 tiles per sample), 2 perspective, 3 orthographic;
// y: first sample, z: sample count, w: first tile
uniform vec4 povShadowLight[POV_LIGHT_COUNT];
// Perspective and orthographic frames: right, up, forward axes; w of right and up: half extent
// (tan of the half-angle, or scene units); w of forward: POV-Ray's 1e-3 tolerance or more.
uniform vec4 povShadowRight[POV_LIGHT_COUNT];
uniform vec4 povShadowUp[POV_LIGHT_COUNT];
uniform vec4 povShadowForward[POV_LIGHT_COUNT];
// Orthographic window centre in (right, up) coordinates, relative to the sample.
uniform vec2 povShadowCentre[POV_LIGHT_COUNT];
// Sample positions (world) and their weights in POV-Ray's average (§4.7).
uniform vec4 povShadowSample[POV_SHADOW_SAMPLES];
#ifdef POV_SHADOW_FILTERED
// x > 0: a large area light drawn from one map at its centre, softened by percentage-closer
// soft shadows for a disc light of this radius (ShadowSettings::LargeAreaMethod::Filtered).
uniform vec4 povShadowArea[POV_LIGHT_COUNT];
#endif

#ifdef POV_SHADOW_TRANSMIT
// The transmittance atlas, texel for texel: rgb is the product of (pigment·filter + transmit)
// over every transparent surface the light crosses (§5: each crossing filters), a its nearest
// distance from the light sample. Only receivers beyond that surface are filtered.
uniform sampler2D povShadowTransmitAtlas;
#endif

// What reaches `depth` through one texel: 0 behind an opaque caster, else the transmittance.
vec3 povShadowTexel(vec2 texel, float depth)
{
    vec2 at = texel * povShadowLayout.zw;
    float lit = step(depth, texture2D(povShadowAtlas, at).r);
#ifdef POV_SHADOW_TRANSMIT
    vec4 t = texture2D(povShadowTransmitAtlas, at);
    return lit * (depth > t.a ? t.rgb : vec3(1.0));
#else
    return vec3(lit);
#endif
}

// Where inner coordinates uv ∈ [0,1]² of tile `tile` lie in atlas texels, and the tile's
// texel-centre bounds: each map has a one-texel border beyond its inner window, so a filter
// clamped to the bounds never reads a neighbouring tile.
vec2 povShadowTexelOf(float tile, vec2 uv, out vec2 lo, out vec2 hi)
{
    float n = povShadowLayout.x;
    float row = floor(tile / povShadowLayout.y);
    vec2 origin = vec2(tile - row * povShadowLayout.y, row) * n;
    lo = origin + 0.5;
    hi = origin + n - 0.5;
    return origin + 1.0 + clamp(uv, 0.0, 1.0) * (n - 2.0);
}

// The 2×2 percentage-closer lookup of tile `tile` at inner coordinates uv.
vec3 povShadowLookup(float tile, vec2 uv, float depth)
{
    vec2 lo;
    vec2 hi;
    vec2 texel = povShadowTexelOf(tile, uv, lo, hi) - 0.5;
    vec2 f = fract(texel);
    vec2 base = floor(texel) + 0.5;
    vec3 a = povShadowTexel(clamp(base, lo, hi), depth);
    vec3 b = povShadowTexel(clamp(base + vec2(1.0, 0.0), lo, hi), depth);
    vec3 c = povShadowTexel(clamp(base + vec2(0.0, 1.0), lo, hi), depth);
    vec3 d = povShadowTexel(clamp(base + vec2(1.0, 1.0), lo, hi), depth);
    return mix(mix(a, b, f.x), mix(c, d, f.x), f.y);
}

#ifdef POV_SHADOW_FILTERED
// Percentage-closer soft shadows (Fernando 2005) from the map at the light's centre: the mean
// distance of the blockers found within the light's footprint, then the penumbra a disc light of
// `radius` gives behind blockers at that distance, filtered over that width. The map's frame is
// F (forward), R, U with uv = 0.5 + toUv · tangent; each tap compares with the distance at which
// its own ray meets the receiver's plane (through Q, normal Nl), so a sloping receiver does not
// shadow itself.
float povShadowPlaneDepth(vec2 uv, float toUv, vec3 Q, vec3 Nl, vec3 F, vec3 R, vec3 U,
                          float depth)
{
    vec2 t = (uv - 0.5) / toUv;
    vec3 ray = normalize(F + t.x * R + t.y * U);
    float facing = dot(ray, Nl);
    return facing < -1e-4 ? dot(Q, Nl) / facing : depth;
}

vec3 povShadowSoft(float tile, vec2 uv, float depth, float bias, float radius, float toUv,
                   vec3 Q, vec3 Nl, vec3 F, vec3 R, vec3 U)
{
    vec2 lo;
    vec2 hi;
    float search = radius / depth * toUv; // the footprint of blockers half way to the light
    float blockers = 0.0;
    float count = 0.0;
    for (int j = 0; j < 4; ++j)
    {
        for (int i = 0; i < 4; ++i)
        {
            vec2 at = uv + (vec2(float(i), float(j)) - 1.5) / 1.5 * search;
            vec2 texel = povShadowTexelOf(tile, at, lo, hi);
            float stored = texture2D(povShadowAtlas, clamp(texel, lo, hi) * povShadowLayout.zw).r;
            if (stored < povShadowPlaneDepth(at, toUv, Q, Nl, F, R, U, depth) - bias)
            {
                blockers += stored;
                count += 1.0;
            }
        }
    }
    if (count == 0.0)
        return povShadowLookup(tile, uv, depth - bias);
    float blocker = blockers / count;
    float penumbra = max(radius * (depth - blocker) / (blocker * depth) * toUv,
                         1.0 / povShadowLayout.x);
    vec3 sum = vec3(0.0);
    for (int j = 0; j < 4; ++j)
    {
        for (int i = 0; i < 4; ++i)
        {
            vec2 at = uv + (vec2(float(i), float(j)) - 1.5) / 1.5 * penumbra;
            sum += povShadowLookup(tile, at, povShadowPlaneDepth(at, toUv, Q, Nl, F, R, U, depth) -
                                                 bias);
        }
    }
    return sum / 16.0;
}
#endif

#ifndef POV_SHADOW_NORMAL_OFFSET
#define POV_SHADOW_NORMAL_OFFSET 0.0
#endif
#ifndef POV_SHADOW_SLOPE
#define POV_SHADOW_SLOPE 2.0
#endif
#ifndef POV_SHADOW_SLOPE_MAX
#define POV_SHADOW_SLOPE_MAX 5.0
#endif

// The depth bias in texels for a surface at angle θ to the light (cosθ = c): a map texel spans
// tanθ texels of depth there, and a tessellated curve's facets near its terminator lie that
// much behind their neighbours.
float povShadowSlope(float c)
{
    c = clamp(abs(c), 1e-3, 1.0);
    return POV_SHADOW_SLOPE * min(sqrt(1.0 - c * c) / c, POV_SHADOW_SLOPE_MAX);
}

// The cube face a direction falls on, with its frame: the same table as ShadowAtlas.cpp.
void povCubeFace(vec3 v, out float face, out vec3 forward, out vec3 up)
{
    vec3 a = abs(v);
    if (a.x >= a.y && a.x >= a.z)
    {
        face = v.x >= 0.0 ? 0.0 : 1.0;
        forward = vec3(sign(v.x) + (v.x == 0.0 ? 1.0 : 0.0), 0.0, 0.0);
        up = vec3(0.0, 1.0, 0.0);
    }
    else if (a.y >= a.z)
    {
        face = v.y >= 0.0 ? 2.0 : 3.0;
        forward = vec3(0.0, v.y >= 0.0 ? 1.0 : -1.0, 0.0);
        up = vec3(0.0, 0.0, 1.0);
    }
    else
    {
        face = v.z >= 0.0 ? 4.0 : 5.0;
        forward = vec3(0.0, 0.0, v.z >= 0.0 ? 1.0 : -1.0);
        up = vec3(0.0, 1.0, 0.0);
    }
}

vec3 povShadowTransmittance(int light, vec3 P, vec3 N)
{
    vec4 info = povShadowLight[light];
    if (info.x < 0.5)
        return vec3(1.0);
    int first = int(info.y);
    int end = first + int(info.z);
    float n = povShadowLayout.x;
    float tolerance = povShadowForward[light].w;
    vec3 visible = vec3(0.0);
    for (int s = first; s < end; ++s)
    {
        vec3 S = povShadowSample[s].xyz;
        float tile = info.w + float(s - first) * (info.x < 1.5 ? 6.0 : 1.0);
        vec3 toP = P - S;
        // The side of the surface the light sees, for the normal offset.
        vec3 Nl = dot(N, toP) > 0.0 ? -N : N;
        vec3 lit;
        if (info.x > 2.5)
        {
            vec3 F = povShadowForward[light].xyz;
            float texelSize = 2.0 * povShadowRight[light].w / (n - 2.0);
            vec3 Q = toP + Nl * (POV_SHADOW_NORMAL_OFFSET * texelSize);
            float bias = tolerance + texelSize * povShadowSlope(dot(Nl, -F));
            vec2 local = vec2(dot(Q, povShadowRight[light].xyz), dot(Q, povShadowUp[light].xyz)) -
                         povShadowCentre[light];
            vec2 uv = 0.5 + 0.5 * local / vec2(povShadowRight[light].w, povShadowUp[light].w);
            if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))))
                lit = vec3(1.0); // outside the window no caster can be in front
            else
                lit = povShadowLookup(tile, uv, dot(Q, F) - bias);
        }
        else
        {
            float dist = length(toP);
            vec3 F;
            vec3 U;
            float tanHalf = 1.0;
            if (info.x < 1.5)
            {
                float face;
                povCubeFace(toP, face, F, U);
                tile += face;
            }
            else
            {
                F = povShadowForward[light].xyz;
                U = povShadowUp[light].xyz;
                tanHalf = povShadowRight[light].w;
            }
            float texelSize = dist * 2.0 * tanHalf / (n - 2.0);
            vec3 Q = toP + Nl * (POV_SHADOW_NORMAL_OFFSET * texelSize);
            float bias = tolerance + texelSize * povShadowSlope(dot(Nl, -toP) / max(dist, 1e-30));
            vec3 R = cross(F, U);
            float z = dot(Q, F);
            if (z <= 0.0)
                lit = vec3(1.0); // behind a perspective map: outside its cone
            else
            {
                vec2 uv = 0.5 + 0.5 * vec2(dot(Q, R), dot(Q, U)) / (z * tanHalf);
                if (info.x > 1.5 && (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))))
                    lit = vec3(1.0);
                else
                {
#ifdef POV_SHADOW_FILTERED
                    float radius = povShadowArea[light].x;
                    if (radius > 0.0)
                        lit = povShadowSoft(tile, uv, length(Q), bias, radius, 0.5 / tanHalf, Q,
                                            Nl, F, R, U);
                    else
#endif
                        lit = povShadowLookup(tile, uv, length(Q) - bias);
                }
            }
        }
        visible += povShadowSample[s].w * lit;
    }
    return visible;
}

#else
// A translation unit may not be empty: this stands in when the program draws without shadows.
void povShadowNone() {}
#endif
