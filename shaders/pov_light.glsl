#version 120
// osgPovMaterial lights: what of light i arrives at a point before shadow maps (pov-model.md
// §4): its colour through a spotlight's or cylinder light's cone, its fade_distance and
// fade_power, the constant media and the fogs it crosses (media_attenuation), and the media of the containers
// its shadow ray crosses (docs/media.md). Linked into the surface program and the media program
// (pov_media.frag), so both see a light alike.
#pragma import_defines(POV_LIGHT_COUNT, POV_LIGHT_PARALLEL, POV_LIGHT_SPOT, POV_LIGHT_CYLINDER, POV_LIGHT_FADE, POV_LIGHT_EXTINCTION, POV_MEDIA_SHADOWS, POV_MEDIA_SHADOW_SOLIDS, POV_LIGHT_FOG, POV_FOG_COUNT)

#ifndef POV_LIGHT_COUNT
#define POV_LIGHT_COUNT 0
#endif

#if POV_LIGHT_COUNT > 0
uniform vec3 povLightPosition[POV_LIGHT_COUNT];
uniform vec3 povLightColor[POV_LIGHT_COUNT];
uniform vec3 povLightDirection[POV_LIGHT_COUNT]; // unit (point_at − location)
// x: 1 for parallel, y: 0 for shadowless (no highlights), z: fade_distance, w: fade_power
uniform vec4 povLightParams[POV_LIGHT_COUNT];
#ifdef POV_LIGHT_EXTINCTION
// What constant media take out of light i per unit of length (media_attenuation).
uniform vec3 povLightExtinction[POV_LIGHT_COUNT];
#endif
#if defined(POV_LIGHT_FOG) && defined(POV_FOG_COUNT)
// 1 for a light that the fogs dim on its way (media_attenuation), 0 for the others.
uniform float povLightFog[POV_LIGHT_COUNT];
vec3 povFogThrough(vec3 origin, vec3 dir, float depth); // pov_common.glsl
#endif
#if defined(POV_LIGHT_SPOT) || defined(POV_LIGHT_CYLINDER)
// x: 0 none, 1 spotlight, 2 cylinder; y, z: radius and falloff (cosines for a spotlight);
// w: tightness
uniform vec4 povLightCone[POV_LIGHT_COUNT];

// smooth(lo, hi, x) of pov-model.md §4.3; lo ≥ hi gives a hard step at hi.
float povSmooth(float lo, float hi, float x)
{
    if (x < lo)
        return 0.0;
    if (x >= hi)
        return 1.0;
    float s = (x - lo) / (hi - lo);
    return s * s * (3.0 - 2.0 * s);
}

// The cone of a spotlight (§4.3) or a cylinder light (§4.4): 0 outside, up to 1 inside.
float povConeAttenuation(int i, vec3 P, vec3 L)
{
    vec4 cone = povLightCone[i];
    vec3 axis = povLightDirection[i];
    if (cone.x > 1.5)
    {
        vec3 V = P - povLightPosition[i];
        float s = dot(V, axis);
        if (s <= 0.0)
            return 0.0;
        float rho = length(V - s * axis);
        if (rho >= cone.z)
            return 0.0;
        float u = 1.0 - rho / cone.z;
        float a = pow(u, cone.w);
        if (cone.y > 0.0 && rho > cone.y)
            a *= povSmooth(0.0, 1.0 - cone.y / cone.z, u);
        return a;
    }
    if (cone.x > 0.5)
    {
        float c = dot(-L, axis);
        if (c <= 0.0)
            return 0.0;
        float a = pow(c, cone.w);
        if (cone.y > 0.0 && c < cone.y)
            a *= povSmooth(cone.z, cone.y, c);
        return a;
    }
    return 1.0;
}
#endif

#ifdef POV_MEDIA_SHADOWS
// MaterialLibrary::addMediaShadows: per container its extinction and how its solids combine
// (w: 0 merge, 1 intersection, 2 difference), its first solid and their count; per solid three
// rows of world → its own coordinates, its sphere (centre, radius) or box minimum, and its box
// maximum (w: 1 box, 0 sphere).
uniform vec4 povMediaShadowVolume[POV_MEDIA_SHADOWS];
uniform vec2 povMediaShadowParts[POV_MEDIA_SHADOWS];
uniform vec4 povMediaShadowToLocal[3 * POV_MEDIA_SHADOW_SOLIDS];
uniform vec4 povMediaShadowShape[2 * POV_MEDIA_SHADOW_SOLIDS];
vec2 povSolidSpan(vec3 o, vec3 d, bool box, vec3 lo, vec3 hi, vec4 sphere); // pov_common.glsl

// Where the segment P + t·L, t in [0, reach], lies inside solid s (x ≥ y: nowhere).
vec2 povMediaShadowSpan(int s, vec3 P, vec3 L, float reach)
{
    vec4 p = vec4(P, 1.0);
    vec4 l = vec4(L, 0.0);
    vec4 r0 = povMediaShadowToLocal[3 * s];
    vec4 r1 = povMediaShadowToLocal[3 * s + 1];
    vec4 r2 = povMediaShadowToLocal[3 * s + 2];
    vec3 o = vec3(dot(r0, p), dot(r1, p), dot(r2, p));
    vec3 d = vec3(dot(r0, l), dot(r1, l), dot(r2, l));
    vec4 a = povMediaShadowShape[2 * s];
    vec4 b = povMediaShadowShape[2 * s + 1];
    vec2 span = povSolidSpan(o, d, b.w > 0.5, a.xyz, b.xyz, a);
    return vec2(max(span.x, 0.0), min(span.y, reach));
}

// The length of the union of the first n (≤ 4) spans: the sum, by inclusion and exclusion, of
// their intersections (each an interval).
float povMediaShadowUnion(vec2 spans[4], int n)
{
    float total = 0.0;
    for (int mask = 1; mask < 16; ++mask)
    {
        vec2 r = vec2(-1e30, 1e30);
        float count = 0.0;
        bool used = true;
        int m = mask;
        for (int k = 0; k < 4; ++k)
        {
            if (m - 2 * (m / 2) == 1)
            {
                used = used && k < n;
                r = vec2(max(r.x, spans[k].x), min(r.y, spans[k].y));
                count += 1.0;
            }
            m /= 2;
        }
        if (used)
            total += (mod(count, 2.0) > 0.5 ? 1.0 : -1.0) * max(r.y - r.x, 0.0);
    }
    return total;
}

// What the containers' media let through of light on its way from P towards L over `reach`.
// POV-Ray counts them only up to the ray's last crossing of a container's surface: the part
// from there on to a light inside a container is left out (checked with povray: a light and a
// point inside one box of media, or a light inside it and a point outside, are not dimmed).
vec3 povMediaShadow(vec3 P, vec3 L, float reach)
{
    vec2 every[POV_MEDIA_SHADOW_SOLIDS];
    float last = 0.0;
    for (int s = 0; s < POV_MEDIA_SHADOW_SOLIDS; ++s)
    {
        vec2 span = povMediaShadowSpan(s, P, L, reach);
        every[s] = span;
        if (span.x < span.y)
        {
            if (span.x > 0.0)
                last = max(last, span.x);
            if (span.y < reach)
                last = max(last, span.y);
        }
    }
    vec3 depth = vec3(0.0);
#if POV_MEDIA_SHADOW_SOLIDS == POV_MEDIA_SHADOWS
    // Each container one solid.
    for (int c = 0; c < POV_MEDIA_SHADOWS; ++c)
        depth += povMediaShadowVolume[c].xyz * max(min(every[c].y, last) - every[c].x, 0.0);
#else
    for (int c = 0; c < POV_MEDIA_SHADOWS; ++c)
    {
        int first = int(povMediaShadowParts[c].x);
        int n = int(povMediaShadowParts[c].y);
        float combine = povMediaShadowVolume[c].w;
        vec2 spans[4];
        vec2 all = vec2(-1e30, 1e30);
        for (int k = 0; k < 4; ++k)
        {
            spans[k] = vec2(1.0, -1.0);
            if (k < n)
            {
                vec2 span = every[first + k];
                spans[k] = vec2(span.x, min(span.y, last));
                all = vec2(max(all.x, spans[k].x), min(all.y, spans[k].y));
            }
        }
        float inside = max(spans[0].y - spans[0].x, 0.0);
        if (n > 1 && combine > 1.5)
        {
            // The first solid less the others: less each other's part within the first.
            vec2 cut[4];
            cut[3] = vec2(1.0, -1.0);
            for (int k = 0; k < 3; ++k)
                cut[k] = vec2(max(spans[0].x, spans[k + 1].x), min(spans[0].y, spans[k + 1].y));
            inside -= n == 2 ? max(cut[0].y - cut[0].x, 0.0) : povMediaShadowUnion(cut, n - 1);
        }
        else if (n > 1 && combine > 0.5)
            inside = max(all.y - all.x, 0.0);
        else if (n > 1)
            inside = povMediaShadowUnion(spans, n);
        depth += povMediaShadowVolume[c].xyz * max(inside, 0.0);
    }
#endif
    return exp(-depth);
}
#endif

// Light i's colour arriving at P before shadows, with the unit direction L towards it and its
// distance (a parallel light's along its axis); black where none arrives.
vec3 povLightArriving(int i, vec3 P, out vec3 L, out float dist)
{
#ifdef POV_LIGHT_PARALLEL
    if (povLightParams[i].x > 0.5)
    {
        L = -povLightDirection[i];
        dist = dot(L, povLightPosition[i] - P);
    }
    else
#endif
    {
        vec3 toLight = povLightPosition[i] - P;
        dist = length(toLight);
        if (dist < 1e-10)
        {
            L = vec3(0.0, 0.0, 1.0);
            return vec3(0.0);
        }
        L = toLight / dist;
    }
    vec3 lightColor = povLightColor[i];
#if defined(POV_LIGHT_SPOT) || defined(POV_LIGHT_CYLINDER)
    lightColor *= max(povConeAttenuation(i, P, L), 0.0);
#endif
#ifdef POV_LIGHT_FADE
    float fadeDistance = povLightParams[i].z;
    float fadePower = povLightParams[i].w;
    if (fadePower > 0.0 && abs(fadeDistance) > 1e-10)
        lightColor *= 2.0 / (1.0 + pow(abs(dist / fadeDistance), fadePower));
#endif
#ifdef POV_LIGHT_EXTINCTION
    lightColor *= exp(-povLightExtinction[i] * max(dist, 0.0));
#endif
#if defined(POV_LIGHT_FOG) && defined(POV_FOG_COUNT)
    if (povLightFog[i] > 0.5)
        lightColor *= povFogThrough(P, L, max(dist, 0.0));
#endif
#ifdef POV_MEDIA_SHADOWS
    // A light that casts shadows: its shadow ray loses what the containers' media take out.
    if (povLightParams[i].y > 0.5)
        lightColor *= povMediaShadow(P, L, max(dist, 0.0));
#endif
    return lightColor;
}
#else
// A translation unit may not be empty: this stands in when the scene has no light.
void povLightNone() {}
#endif
