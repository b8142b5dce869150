#version 120
// What pov_pattern.frag calls but the transparent-caster program does not hold (pigment maps'
// entries and function patterns live in the surface programs): never called there, since
// pov_shadow_transmit.frag falls back to the stand-in colour for them, but the link needs them.
#pragma import_defines(POV_PATTERN, POV_PIGMENT_MAP, POV_PATTERN_FUNCTION)

#ifdef POV_PATTERN
#ifdef POV_PATTERN_FUNCTION
float povFunctionPattern(vec3 p) { return 0.0; }
#endif
#ifdef POV_PIGMENT_MAP
void povPigmentMapBlend(int i0, float w0, int i1, float w1, vec3 p, out vec3 rgb, out vec2 ft)
{
    rgb = vec3(1.0);
    ft = vec2(0.0, 1.0);
}
void povPigmentMapAverage(vec3 p, out vec3 rgb, out vec2 ft)
{
    rgb = vec3(1.0);
    ft = vec2(0.0, 1.0);
}
#endif
#endif

// A translation unit may not be empty (a pattern needs neither stub).
void povTransmitStubsNone() {}
