#version 120
// osgPovMaterial lights: what of light i arrives at a point before shadows (pov-model.md §4):
// its colour through a spotlight's or cylinder light's cone, its fade_distance and fade_power,
// and the constant media it crosses (media_attenuation). Linked into the surface program and the media program (pov_media.frag), so both
// see a light alike.
#pragma import_defines(POV_LIGHT_COUNT, POV_LIGHT_PARALLEL, POV_LIGHT_SPOT, POV_LIGHT_CYLINDER, POV_LIGHT_FADE, POV_LIGHT_EXTINCTION)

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
    return lightColor;
}
#else
// A translation unit may not be empty: this stands in when the scene has no light.
void povLightNone() {}
#endif
