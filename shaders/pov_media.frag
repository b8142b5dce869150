#version 120
// osgPovMaterial media: what POV-Ray's media inside a sphere or box (`interior { media {...} }`)
// do to each camera ray that crosses it. The ray is cast here, per pixel, through the container
// and cut where the opaque surfaces drawn before lie (their depth, copied by MediaDraw). Along
// the part inside, at a point of density d (the product of the densities, pov_pattern.frag's
// copies), the media emit d·emission and scatter d·scattering of each light towards the eye,
// weighted by the mean of their phases, and take σ = d·(absorption + extinction·scattering) out
// of the ray per unit of length. The march integrates each step's attenuation exactly, as
// POV-Ray's sampling does within an interval: L += T·e·(1 − e^(−σΔ))/σ, T ·= e^(−σΔ). What
// lies behind (the framebuffer's copy) comes through dimmed by T: c = behind·T + L.
#pragma import_defines(POV_TRANSPARENT, POV_LIGHT_COUNT, POV_SHADOWS, POV_MEDIA_COUNT, POV_MEDIA_SOLIDS, POV_MEDIA_COMBINE, POV_MEDIA_EVERYWHERE, POV_MEDIA_SCATTERING, POV_MIRROR)

#ifndef POV_LIGHT_COUNT
#define POV_LIGHT_COUNT 0
#endif
#ifndef POV_MEDIA_COUNT
#define POV_MEDIA_COUNT 1
#endif

#ifndef POV_MEDIA_SOLIDS
#define POV_MEDIA_SOLIDS 1
#endif
#ifndef POV_MEDIA_COMBINE
#define POV_MEDIA_COMBINE 0
#endif
// The most spans of a ray inside the container: a difference of four solids splits one span
// into at most four.
#define POV_MEDIA_SPANS 4

uniform mat4 osg_ViewMatrixInverse;
// World → the container's own coordinates, where the densities are read.
uniform mat4 povMediaToObject;
// The solids the container combines (POV_MEDIA_COMBINE 0: merge, 1: intersection, 2: the first
// less the others): world → the solid's coordinates, its sphere (centre, radius) or box (w of
// the minimum corner 1).
uniform mat4 povMediaSolidToLocal[POV_MEDIA_SOLIDS];
uniform vec4 povMediaSolidSphere[POV_MEDIA_SOLIDS];
uniform vec4 povMediaSolidMin[POV_MEDIA_SOLIDS];
uniform vec3 povMediaSolidMax[POV_MEDIA_SOLIDS];
uniform float povMediaSteps;
uniform vec3 povMediaEmission[POV_MEDIA_COUNT];
uniform vec3 povMediaExtinction[POV_MEDIA_COUNT]; // absorption + extinction·scattering
uniform vec3 povMediaScattering[POV_MEDIA_COUNT];
uniform vec2 povMediaPhase[POV_MEDIA_COUNT]; // scattering type, eccentricity
uniform sampler2DRect povMediaDepthMap;
uniform sampler2DRect povBehindMap;

varying vec2 povMediaNdc;

// The product of media m's densities at a point of the container's own coordinates (the
// program's generated dispatcher).
vec3 povMediaDensity(int m, vec3 p);
vec3 povDecodeOutput(vec3 c);
vec3 povEncodeOutput(vec3 c);
vec2 povSolidSpan(vec3 o, vec3 d, bool box, vec3 lo, vec3 hi, vec4 sphere); // pov_common.glsl

#if POV_LIGHT_COUNT > 0 && defined(POV_MEDIA_SCATTERING)
#define POV_MEDIA_LIT
uniform float povMediaLightScatters[POV_LIGHT_COUNT]; // media_interaction
vec3 povLightArriving(int i, vec3 P, out vec3 L, out float dist);
#ifdef POV_SHADOWS
vec3 povShadowTransmittance(int light, vec3 P, vec3 N, vec3 lightColor);
#endif

// POV-Ray's phase of scattering type `type` for the cosine between the ray towards the light
// and the camera ray (1 for isotropic scattering).
float povPhase(vec2 phase, float cosine)
{
    if (phase.x > 4.5)
    {
        float g = phase.y;
        return (1.0 - g * g) / pow(max(1.0 + g * g - 2.0 * g * cosine, 1e-6), 1.5);
    }
    if (phase.x > 3.5)
        return 0.799372013 * (1.0 + cosine * cosine);
    if (phase.x > 2.5)
        return 0.495714547 * (1.0 + 50.0 * pow(0.5 * (1.0 + cosine), 32.0));
    if (phase.x > 1.5)
        return 0.576655375 * (1.0 + 9.0 * pow(0.5 * (1.0 + cosine), 8.0));
    return 1.0;
}
#endif

// The world point at this pixel's clip-space depth z (−1 near, 1 far).
vec3 povMediaUnproject(float z)
{
    vec4 eye = gl_ProjectionMatrixInverse * vec4(povMediaNdc, z, 1.0);
    return (osg_ViewMatrixInverse * vec4(eye.xyz / eye.w, 1.0)).xyz;
}

// Where the world ray o + t·d enters and leaves solid i (t0 ≥ t1: it misses).
vec2 povMediaSolidSpan(int i, vec3 origin, vec3 D)
{
    vec3 o = (povMediaSolidToLocal[i] * vec4(origin, 1.0)).xyz;
    vec3 d = mat3(povMediaSolidToLocal[i]) * D;
    return povSolidSpan(o, d, povMediaSolidMin[i].w > 0.5, povMediaSolidMin[i].xyz,
                        povMediaSolidMax[i], povMediaSolidSphere[i]);
}

// The ray's spans inside the container, in order along it; returns how many.
int povMediaSpans(vec3 origin, vec3 D, out vec2 spans[POV_MEDIA_SPANS])
{
    for (int k = 0; k < POV_MEDIA_SPANS; ++k)
        spans[k] = vec2(0.0);
#ifdef POV_MEDIA_EVERYWHERE
    spans[0] = vec2(0.0, 1e7); // POV-Ray's longest ray
    return 1;
#else
    int n = 0;
#if POV_MEDIA_COMBINE == 1
    vec2 r = povMediaSolidSpan(0, origin, D);
    for (int i = 1; i < POV_MEDIA_SOLIDS; ++i)
    {
        vec2 s = povMediaSolidSpan(i, origin, D);
        r = vec2(max(r.x, s.x), min(r.y, s.y));
    }
    spans[0] = r;
    n = r.x < r.y ? 1 : 0;
#elif POV_MEDIA_COMBINE == 2
    spans[0] = povMediaSolidSpan(0, origin, D);
    n = spans[0].x < spans[0].y ? 1 : 0;
    for (int i = 1; i < POV_MEDIA_SOLIDS; ++i)
    {
        vec2 b = povMediaSolidSpan(i, origin, D);
        if (!(b.x < b.y))
            continue;
        vec2 kept[POV_MEDIA_SPANS];
        for (int k = 0; k < POV_MEDIA_SPANS; ++k)
            kept[k] = vec2(0.0);
        int m = 0;
        for (int k = 0; k < POV_MEDIA_SPANS; ++k)
        {
            if (k >= n)
                continue;
            vec2 a = spans[k];
            if (b.y <= a.x || b.x >= a.y)
            {
                kept[m++] = a;
                continue;
            }
            if (a.x < b.x && m < POV_MEDIA_SPANS)
                kept[m++] = vec2(a.x, b.x);
            if (b.y < a.y && m < POV_MEDIA_SPANS)
                kept[m++] = vec2(b.y, a.y);
        }
        spans = kept;
        n = m;
    }
#else
    // Merge: every solid's span, sorted by where it starts, overlapping ones joined.
    for (int i = 0; i < POV_MEDIA_SOLIDS; ++i)
    {
        vec2 s = povMediaSolidSpan(i, origin, D);
        if (!(s.x < s.y))
            continue;
        if (n >= POV_MEDIA_SPANS)
            continue;
        int at = n;
        for (int k = POV_MEDIA_SPANS - 1; k > 0; --k)
        {
            if (k <= n && spans[k - 1].x > s.x)
            {
                spans[k] = spans[k - 1]; // later starts move up one
                at = k - 1;
            }
        }
        spans[at] = s;
        ++n;
    }
    int m = 0;
    for (int k = 0; k < POV_MEDIA_SPANS; ++k)
    {
        if (k >= n)
            continue;
        if (m > 0 && spans[k].x <= spans[m - 1].y)
            spans[m - 1].y = max(spans[m - 1].y, spans[k].y);
        else
            spans[m++] = spans[k];
    }
    n = m;
#endif
    return n;
#endif
}

// Marches the span [t0, t1] of the ray in `steps` steps: what it gives is added to `light`
// through what the span before let through, and `through` is dimmed by it.
void povMediaMarch(vec3 origin, vec3 D, float t0, float t1, int steps, inout vec3 through,
                   inout vec3 light)
{
    float dt = (t1 - t0) / float(steps);
    for (int s = 0; s < steps; ++s)
    {
        float t = t0 + (float(s) + 0.5) * dt;
        vec3 P = origin + t * D;
        vec3 q = (povMediaToObject * vec4(P, 1.0)).xyz;
        vec3 sigma = vec3(0.0);
        vec3 emitted = vec3(0.0);
        vec3 scattering = vec3(0.0);
        for (int m = 0; m < POV_MEDIA_COUNT; ++m)
        {
            vec3 d = povMediaDensity(m, q);
            sigma += d * povMediaExtinction[m];
            emitted += d * povMediaEmission[m];
            scattering += d * povMediaScattering[m];
        }
#ifdef POV_MEDIA_LIT
        if (dot(scattering, scattering) > 0.0)
        {
            for (int i = 0; i < POV_LIGHT_COUNT; ++i)
            {
                if (povMediaLightScatters[i] < 0.5)
                    continue;
                vec3 L;
                float dist;
                vec3 c = povLightArriving(i, P, L, dist);
                if (dot(c, c) <= 0.0)
                    continue;
#ifdef POV_SHADOWS
                c *= povShadowTransmittance(i, P, L, c);
#endif
                // POV-Ray weighs the total scattering by the mean phase of the media.
                float phase = 0.0;
                for (int m = 0; m < POV_MEDIA_COUNT; ++m)
                    phase += povPhase(povMediaPhase[m], dot(L, D));
                emitted += scattering * c * (phase / float(POV_MEDIA_COUNT));
            }
        }
#endif
        vec3 x = sigma * dt;
        // ∫ over the step of e^(−σ·s) ds, its series where σΔ is too small to divide by.
        vec3 within = dt * mix(1.0 - 0.5 * x, (1.0 - exp(-x)) / max(x, vec3(1e-30)),
                               step(vec3(1e-4), x));
        light += through * emitted * within;
        through *= exp(-x);
    }
}

void main()
{
    vec3 origin = povMediaUnproject(-1.0);
    // Through the middle of the depth range: the far plane may lie at infinity.
    vec3 D = normalize(povMediaUnproject(0.0) - origin);
    vec2 spans[POV_MEDIA_SPANS];
    int n = povMediaSpans(origin, D, spans);
    float depth = texture2DRect(povMediaDepthMap, gl_FragCoord.xy).r;
    float surface = depth < 1.0 ? length(povMediaUnproject(2.0 * depth - 1.0) - origin) : 1e30;
    // The spans cut to what lies between the eye and the surfaces drawn before.
    float total = 0.0;
    for (int k = 0; k < POV_MEDIA_SPANS; ++k)
    {
        spans[k] = vec2(max(spans[k].x, 0.0), min(spans[k].y, surface));
        if (k < n && spans[k].y > spans[k].x)
            total += spans[k].y - spans[k].x;
    }
    if (!(total > 0.0))
        discard;

    vec3 through = vec3(1.0); // T
    vec3 light = vec3(0.0);   // L
    for (int k = 0; k < POV_MEDIA_SPANS; ++k)
    {
        float span = spans[k].y - spans[k].x;
        if (k >= n || !(span > 0.0))
            continue;
        // The steps shared by length, at least one per span.
        int steps = int(max(1.0, floor(povMediaSteps * span / total + 0.5)));
        povMediaMarch(origin, D, spans[k].x, spans[k].y, steps, through, light);
    }
    vec4 behind = texture2DRect(povBehindMap, gl_FragCoord.xy);
#ifdef POV_TRANSPARENT
    vec3 c = povDecodeOutput(behind.rgb) * through + light;
#else
    vec3 c = behind.rgb * through + light; // only the define-less compile of GLObjectsVisitor
#endif
    gl_FragColor = vec4(povEncodeOutput(c), behind.a); // a: a mirror pass's distance, kept
}
