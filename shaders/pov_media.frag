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
#pragma import_defines(POV_TRANSPARENT, POV_LIGHT_COUNT, POV_SHADOWS, POV_MEDIA_COUNT, POV_MEDIA_BOX, POV_MEDIA_EVERYWHERE, POV_MEDIA_SCATTERING, POV_MIRROR)

#ifndef POV_LIGHT_COUNT
#define POV_LIGHT_COUNT 0
#endif
#ifndef POV_MEDIA_COUNT
#define POV_MEDIA_COUNT 1
#endif

uniform mat4 osg_ViewMatrixInverse;
// World → the container's own coordinates; its sphere (centre, radius) or box.
uniform mat4 povMediaToObject;
uniform vec4 povMediaSphere;
uniform vec3 povMediaBoxMin;
uniform vec3 povMediaBoxMax;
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

// Where the ray o + t·d of the container's coordinates enters and leaves it (t0 > t1: misses).
vec2 povMediaSpan(vec3 o, vec3 d)
{
#if defined(POV_MEDIA_EVERYWHERE)
    return vec2(0.0, 1e7); // POV-Ray's longest ray
#elif defined(POV_MEDIA_BOX)
    vec3 inv = 1.0 / d;
    vec3 a = (povMediaBoxMin - o) * inv;
    vec3 b = (povMediaBoxMax - o) * inv;
    vec3 lo = min(a, b);
    vec3 hi = max(a, b);
    return vec2(max(max(lo.x, lo.y), lo.z), min(min(hi.x, hi.y), hi.z));
#else
    vec3 oc = o - povMediaSphere.xyz;
    float a = dot(d, d);
    float b = dot(oc, d);
    float c = dot(oc, oc) - povMediaSphere.w * povMediaSphere.w;
    float disc = b * b - a * c;
    if (disc < 0.0)
        return vec2(1.0, -1.0);
    float root = sqrt(disc);
    return vec2((-b - root) / a, (-b + root) / a);
#endif
}

void main()
{
    vec3 origin = povMediaUnproject(-1.0);
    // Through the middle of the depth range: the far plane may lie at infinity.
    vec3 D = normalize(povMediaUnproject(0.0) - origin);
    vec2 span = povMediaSpan((povMediaToObject * vec4(origin, 1.0)).xyz,
                             mat3(povMediaToObject) * D);
    float depth = texture2DRect(povMediaDepthMap, gl_FragCoord.xy).r;
    float surface = depth < 1.0 ? length(povMediaUnproject(2.0 * depth - 1.0) - origin) : 1e30;
    float t0 = max(span.x, 0.0);
    float t1 = min(span.y, surface);
    if (!(t1 > t0))
        discard;

    int steps = int(povMediaSteps);
    float dt = (t1 - t0) / povMediaSteps;
    vec3 through = vec3(1.0); // T
    vec3 light = vec3(0.0);   // L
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
    vec4 behind = texture2DRect(povBehindMap, gl_FragCoord.xy);
#ifdef POV_TRANSPARENT
    vec3 c = povDecodeOutput(behind.rgb) * through + light;
#else
    vec3 c = behind.rgb * through + light; // only the define-less compile of GLObjectsVisitor
#endif
    gl_FragColor = vec4(povEncodeOutput(c), behind.a); // a: a mirror pass's distance, kept
}
