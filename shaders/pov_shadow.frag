#version 120
// osgShadowExt receiver stage, linked into osgPovMaterial's surface program: POV-Ray's shadow
// rays (shared/docs/pov-model.md §5, §4.7) answered from a shadow-map atlas. Every map stores,
// per texel, the distance from its light sample to the nearest caster: radial for cube faces and
// perspective maps, along the axis for orthographic ones. One sampler serves all lights.
#pragma import_defines(POV_SHADOWS, POV_LIGHT_COUNT, POV_SHADOW_SAMPLES, POV_SHADOW_ADAPTIVE, POV_SHADOW_GRID_MAX, POV_SHADOW_TRANSMIT, POV_SHADOW_FILTERED)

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
// Per sample, in grid order (u fastest): the point its map measures from, `reach` units along
// the map's axis from the sample (from its window's centre for an orthographic map, on whose
// axis it lies), and the sample's weight in POV-Ray's average when every sample counts
// (§4.7). Distances are compared less the reach, from positions relative to that point:
// exact to float precision of the scene's size even where the light is 10^5 units away.
uniform vec4 povShadowSample[POV_SHADOW_SAMPLES];
uniform float povShadowReach[POV_SHADOW_SAMPLES];
// Area lights: grid sizes n1, n2, POV-Ray's `adaptive`, and w = 1 where `adaptive` is below the
// grid's depth, so that POV-Ray may skip samples (samples are in grid order).
uniform vec4 povShadowGrid[POV_LIGHT_COUNT];
#ifndef POV_SHADOW_GRID_MAX
#define POV_SHADOW_GRID_MAX 1
#endif
// Regions pending at once: three per level of the grid's depth, and one.
#define POV_SHADOW_STACK 32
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

// Distances here are from the sample (`depth`, Q); the map stores them less `reach`.
vec3 povShadowSoft(float tile, vec2 uv, float depth, float reach, float bias, float radius,
                   float toUv, vec3 Q, vec3 Nl, vec3 F, vec3 R, vec3 U)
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
            float stored =
                texture2D(povShadowAtlas, clamp(texel, lo, hi) * povShadowLayout.zw).r + reach;
            if (stored < povShadowPlaneDepth(at, toUv, Q, Nl, F, R, U, depth) - bias)
            {
                blockers += stored;
                count += 1.0;
            }
        }
    }
    if (count == 0.0)
        return povShadowLookup(tile, uv, depth - reach - bias);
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
                                                 reach - bias);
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

// What reaches P from sample s (the s-th of light `light`'s samples): 1 in light, 0 behind an
// opaque caster, the product of transmittances through transparent ones.
vec3 povShadowVisibility(int light, int s, vec3 P, vec3 N)
{
    vec4 info = povShadowLight[light];
    int first = int(info.y);
    float n = povShadowLayout.x;
    float tolerance = povShadowForward[light].w;
    float reach = povShadowReach[s];
    float tile = info.w + float(s - first) * (info.x < 1.5 ? 6.0 : 1.0);
    // From the point the map measures from: small and exact where the sample is far.
    vec3 fromOrigin = P - povShadowSample[s].xyz;
    vec3 lit;
    if (info.x > 2.5)
    {
        vec3 F = povShadowForward[light].xyz;
        // The side of the surface the light sees, for the normal offset.
        vec3 Nl = dot(N, F) > 0.0 ? -N : N;
        float texelSize = 2.0 * povShadowRight[light].w / (n - 2.0);
        vec3 Q = fromOrigin + Nl * (POV_SHADOW_NORMAL_OFFSET * texelSize);
        float bias = tolerance + texelSize * povShadowSlope(dot(Nl, -F));
        vec2 local = vec2(dot(Q, povShadowRight[light].xyz), dot(Q, povShadowUp[light].xyz));
        vec2 uv = 0.5 + 0.5 * local / vec2(povShadowRight[light].w, povShadowUp[light].w);
        if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))))
            lit = vec3(1.0); // outside the window no caster can be in front
        else
            lit = povShadowLookup(tile, uv, dot(Q, F) - bias);
    }
    else
    {
        // A cube's maps have no reach; a perspective map's axis is povShadowForward.
        vec3 axis = povShadowForward[light].xyz;
        vec3 toP = fromOrigin + axis * reach;
        vec3 Nl = dot(N, toP) > 0.0 ? -N : N;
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
        // Q from the map's origin; from the sample it is Q + axis·reach. Across the axis the
        // two agree (a cube face's axis has no reach).
        vec3 Q = fromOrigin + Nl * (POV_SHADOW_NORMAL_OFFSET * texelSize);
        float bias = tolerance + texelSize * povShadowSlope(dot(Nl, -toP) / max(dist, 1e-30));
        vec3 R = cross(F, U);
        float along = dot(Q, axis);
        float z = dot(Q, F) + reach;
        if (z <= 0.0)
            lit = vec3(1.0); // behind a perspective map: outside its cone
        else
        {
            vec2 uv = 0.5 + 0.5 * vec2(dot(Q, R), dot(Q, U)) / (z * tanHalf);
            // |Q + axis·reach| − reach, as pov_shadow_distance.glsl takes it.
            float fromSample = length(Q + axis * reach);
            float depth = (dot(Q, Q) + 2.0 * reach * along) / (fromSample + reach);
            if (info.x > 1.5 && (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))))
                lit = vec3(1.0);
            else
            {
#ifdef POV_SHADOW_FILTERED
                float radius = povShadowArea[light].x;
                if (radius > 0.0)
                    lit = povShadowSoft(tile, uv, fromSample, reach, bias, radius, 0.5 / tanHalf,
                                        Q + axis * reach, Nl, F, R, U);
                else
#endif
                    lit = povShadowLookup(tile, uv, depth - bias);
            }
        }
    }
    return lit;
}

// POV-Ray's adaptive average over an area light's grid (pov-model.md §4.7): a region's four
// corners are traced (once each, cached); it is split at its middle while it spans more than
// two samples and its level is below `adaptive` or two neighbouring corners' light colours
// differ by more than 0.1 (|Δr| + |Δg| + |Δb|); its value is the mean of its four parts, or
// of its corners. With adaptive ≥ the grid's depth every sample counts, with the weights of
// areaLightWeights().
#ifdef POV_SHADOW_ADAPTIVE
vec3 povShadowAdaptive(int light, vec3 P, vec3 N, vec3 lightColor)
{
    vec4 info = povShadowLight[light];
    vec4 grid = povShadowGrid[light]; // n1, n2, adaptive
    int first = int(info.y);
    int n1 = int(grid.x);
    vec3 cache[POV_SHADOW_GRID_MAX];
    float known[POV_SHADOW_GRID_MAX];
    for (int i = 0; i < POV_SHADOW_GRID_MAX; ++i)
        known[i] = 0.0;
    // Regions to do: (u1, v1, u2, v2) and (level, weight).
    vec4 regions[POV_SHADOW_STACK];
    vec2 levels[POV_SHADOW_STACK];
    int top = 0;
    regions[0] = vec4(0.0, 0.0, grid.x - 1.0, grid.y - 1.0);
    levels[0] = vec2(0.0, 1.0);
    top = 1;
    vec3 result = vec3(0.0);
    for (int guard = 0; guard < 4 * POV_SHADOW_GRID_MAX && top > 0; ++guard)
    {
        top -= 1;
        vec4 r = regions[top];
        vec2 lw = levels[top];
        vec3 c[4];
        for (int k = 0; k < 4; ++k)
        {
            float u = (k == 0 || k == 2) ? r.x : r.z;
            float v = k < 2 ? r.y : r.w;
            int index = int(v) * n1 + int(u);
            if (known[index] < 0.5)
            {
                cache[index] = povShadowVisibility(light, first + index, P, N);
                known[index] = 1.0;
            }
            c[k] = cache[index];
        }
        bool wide = r.z - r.x > 1.0 || r.w - r.y > 1.0;
        bool differ = false;
        if (wide && lw.x >= grid.z)
        {
            vec3 d01 = abs(c[0] - c[1]) * lightColor;
            vec3 d23 = abs(c[2] - c[3]) * lightColor;
            vec3 d02 = abs(c[0] - c[2]) * lightColor;
            vec3 d13 = abs(c[1] - c[3]) * lightColor;
            differ = max(max(d01.r + d01.g + d01.b, d23.r + d23.g + d23.b),
                         max(d02.r + d02.g + d02.b, d13.r + d13.g + d13.b)) > 0.1;
        }
        if (wide && (lw.x < grid.z || differ) && top + 4 <= POV_SHADOW_STACK)
        {
            float mu = 0.5 * (r.x + r.z);
            float mv = 0.5 * (r.y + r.w);
            vec2 next = vec2(lw.x + 1.0, 0.25 * lw.y);
            regions[top] = vec4(r.x, r.y, floor(mu), floor(mv));
            levels[top] = next;
            regions[top + 1] = vec4(ceil(mu), r.y, r.z, floor(mv));
            levels[top + 1] = next;
            regions[top + 2] = vec4(r.x, ceil(mv), floor(mu), r.w);
            levels[top + 2] = next;
            regions[top + 3] = vec4(ceil(mu), ceil(mv), r.z, r.w);
            levels[top + 3] = next;
            top += 4;
        }
        else
            result += lw.y * 0.25 * (c[0] + c[1] + c[2] + c[3]);
    }
    return result;
}
#endif

vec3 povShadowTransmittance(int light, vec3 P, vec3 N, vec3 lightColor)
{
    vec4 info = povShadowLight[light];
    if (info.x < 0.5)
        return vec3(1.0);
    int first = int(info.y);
    if (info.z < 1.5)
        return povShadowVisibility(light, first, P, N);
#ifdef POV_SHADOW_ADAPTIVE
    if (povShadowGrid[light].w > 0.5)
        return povShadowAdaptive(light, P, N, lightColor);
#endif
    // Every sample counts: the weights of the full subdivision.
    vec3 visible = vec3(0.0);
    int end = first + int(info.z);
    for (int s = first; s < end; ++s)
        visible += povShadowSample[s].w * povShadowVisibility(light, s, P, N);
    return visible;
}

#else
// A translation unit may not be empty: this stands in when the program draws without shadows.
void povShadowNone() {}
#endif
