#version 120
// osgPovMaterial pigment patterns: POV-Ray 3.7's pattern functions, frequency/phase/waves and
// colour maps, evaluated per pixel in pattern space (the formulas are scene/Pattern.cpp's,
// each checked against povray). Linked into the surface program's fragment stage; a material
// compiles only the one pattern it uses (POV_PATTERN_<KIND>).
#pragma import_defines(POV_SKY, POV_PATTERN, POV_PATTERN_CHECKER, POV_PATTERN_HEXAGON, POV_PATTERN_BRICK, POV_PATTERN_GRADIENT, POV_PATTERN_RADIAL, POV_PATTERN_ONION, POV_PATTERN_SPHERICAL, POV_PATTERN_CYLINDRICAL, POV_PATTERN_BOXED, POV_PATTERN_PLANAR)

#ifdef POV_PATTERN

#define POV_MAP_ENTRIES 32

// frequency, phase, wave (PatternParams::Wave), poly_wave's exponent
uniform vec4 povPatternWave;
// gradient: its vector; brick: brick_size and (w) mortar
uniform vec4 povPatternShape;
// List patterns: one entry per index; map patterns: the colour map, values in .x of the second.
uniform float povMapCount;
uniform vec4 povMapColor[POV_MAP_ENTRIES];         // rgb, filter
uniform vec2 povMapValueTransmit[POV_MAP_ENTRIES]; // value, transmit

const float POV_PI = 3.14159265358979;

// POV-Ray shifts checker's cell boundaries by 1e-10 so that a plane at an integer coordinate
// lies cleanly in one layer; floats need a larger shift, relative to the coordinate's size.
float povCell(float x)
{
    return floor(x + 1e-5 * (1.0 + abs(x)));
}

// POV-Ray's CLIP_DENSITY: 1 − r on [0, 1], 1 below, 0 above.
float povClip(float r)
{
    return r < 0.0 ? 1.0 : (r > 1.0 ? 0.0 : 1.0 - r);
}

// C's fmod: the remainder has the sign of x.
float povFmod(float x, float y)
{
    float q = x / y;
    return x - y * (q < 0.0 ? ceil(q) : floor(q));
}

#ifdef POV_PATTERN_HEXAGON
// The xz plane in blocks half a hexagon side wide and sqrt(3)/2 high, 6 × 6 blocks repeating,
// with POV-Ray's own roundings of those sizes (so the cell edges lie where povray draws them).
float povHexagon(vec3 p)
{
    const float outer[6] = float[6](0.0, 1.0, 1.0, 2.0, 2.0, 0.0); // columns 0 and 5
    const float inner[6] = float[6](2.0, 2.0, 0.0, 0.0, 1.0, 1.0); // columns 2 and 3
    const float below[6] = float[6](0.0, 2.0, 1.0, 0.0, 2.0, 1.0); // columns 1 and 4 ...
    const float above[6] = float[6](2.0, 1.0, 0.0, 2.0, 1.0, 0.0); // ... cut by a diagonal
    float x = abs(p.x);
    // Negative z is shifted by one grid height instead of mirrored, so the tiling continues.
    float z = p.z < 0.0 ? 5.196152424 - abs(p.z) : p.z;
    float xs = x / 0.5;
    float zs = z / 0.866025404;
    xs -= floor(xs / 6.0) * 6.0;
    zs -= floor(zs / 6.0) * 6.0;
    int column = int(mod(floor(xs), 6.0));
    int row = int(mod(floor(zs), 6.0));
    if (column == 0 || column == 5)
        return outer[row];
    if (column == 2 || column == 3)
        return inner[row];
    float u = xs - float(column);
    float v = zs - float(row);
    if (mod(float(column + row), 2.0) == 1.0)
        u = 1.0 - u; // this block's edge slopes the other way
    if (u == 0.0)
        u = 0.0001;
    return v / u < 1.0 ? below[row] : above[row];
}
#endif

#ifdef POV_PATTERN_BRICK
// Fractional part as brick takes it: truncate, then lift negatives by one.
float povWrapUnit(float a)
{
    float f = a - (a < 0.0 ? ceil(a) : floor(a));
    return f < 0.0 ? f + 1.0 : f;
}

// 0 in the mortar, 1 in a brick: courses brick_size.y high, odd and even ones offset by half a
// brick in x (end joints) and in z (the joints seen on the x–y faces).
float povBrick(vec3 point)
{
    vec3 size = povPatternShape.xyz;
    float mortar = povPatternShape.w;
    vec3 p = point + vec3(mortar) + 1e-5 * (vec3(1.0) + abs(point));
    vec3 joint = vec3(mortar) / size;
    if (povWrapUnit(p.y / size.y) <= joint.y)
        return 0.0;
    bool even = povWrapUnit(p.y / size.y * 0.5) <= 0.5;
    if (povWrapUnit(p.x / size.x + (even ? 0.0 : 0.5)) <= joint.x)
        return 0.0;
    if (povWrapUnit(p.z / size.z + (even ? 0.5 : 0.0)) <= joint.z)
        return 0.0;
    return 1.0;
}
#endif

float povPatternRaw(vec3 p)
{
#if defined(POV_PATTERN_CHECKER)
    return mod(povCell(p.x) + povCell(p.y) + povCell(p.z), 2.0);
#elif defined(POV_PATTERN_HEXAGON)
    return povHexagon(p);
#elif defined(POV_PATTERN_BRICK)
    return povBrick(p);
#elif defined(POV_PATTERN_GRADIENT)
    float g = dot(p, normalize(povPatternShape.xyz));
    return g > 1.0 ? g - floor(g) : g;
#elif defined(POV_PATTERN_RADIAL)
    if (abs(p.x) < 0.001 && abs(p.z) < 0.001)
        return 0.25;
    return 0.25 + (atan(p.x, p.z) + POV_PI) / (2.0 * POV_PI);
#elif defined(POV_PATTERN_ONION)
    float r = length(p);
    return r - floor(r);
#elif defined(POV_PATTERN_SPHERICAL)
    return povClip(length(p));
#elif defined(POV_PATTERN_CYLINDRICAL)
    return povClip(length(p.xz));
#elif defined(POV_PATTERN_BOXED)
    vec3 a = abs(p);
    return povClip(max(a.x, max(a.y, a.z)));
#elif defined(POV_PATTERN_PLANAR)
    return povClip(abs(p.y));
#else
    return 0.0;
#endif
}

// Frequency, phase and the wave: what the colour map reads (pov-model of Pattern.cpp §1).
float povMapInput(float raw)
{
    float frequency = povPatternWave.x;
    float v = raw;
    if (frequency != 0.0)
        v = povFmod(raw * frequency + povPatternWave.y, 1.00001);
    if (v < 0.0)
        v -= floor(v);
    float wave = povPatternWave.z;
    if (wave < 0.5)
        return v; // ramp
    if (wave < 1.5)
    {
        float t = fract(v);
        return t >= 0.5 ? 2.0 * (1.0 - t) : 2.0 * t;
    }
    if (wave < 2.5)
        return 0.5 * (1.0 + sin(2.0 * POV_PI * v));
    if (wave < 3.5)
        return abs(sin(POV_PI * v));
    if (wave < 4.5)
        return v * v * (3.0 - 2.0 * v);
    return pow(v, povPatternWave.w);
}

void povMapEntry(int i, out vec3 rgb, out vec2 ft)
{
    rgb = povMapColor[i].rgb;
    ft = vec2(povMapColor[i].a, povMapValueTransmit[i].y);
}

// POV-Ray's colour map: the entries in the order written, blended linearly in all five
// channels; below the first or at and above the last, that entry's colour.
void povColorMap(float v, out vec3 rgb, out vec2 ft)
{
    int last = int(povMapCount) - 1;
    if (v >= povMapValueTransmit[last].x)
    {
        povMapEntry(last, rgb, ft);
        return;
    }
    int i = 0;
    for (int k = 0; k < POV_MAP_ENTRIES; ++k)
    {
        if (k >= last || v <= povMapValueTransmit[k].x)
            break;
        i = k + 1;
    }
    if (i == 0 || v == povMapValueTransmit[i].x)
    {
        povMapEntry(i, rgb, ft);
        return;
    }
    float w = (povMapValueTransmit[i].x - v) /
              (povMapValueTransmit[i].x - povMapValueTransmit[i - 1].x);
    vec3 rgb0;
    vec2 ft0;
    povMapEntry(i - 1, rgb0, ft0);
    povMapEntry(i, rgb, ft);
    rgb = rgb0 * w + rgb * (1.0 - w);
    ft = ft0 * w + ft * (1.0 - w);
}

// The pigment at pattern-space point p: colour and (filter, transmit).
void povPatternPigmentAt(vec3 p, out vec3 rgb, out vec2 ft)
{
    float raw = povPatternRaw(p);
#if defined(POV_PATTERN_CHECKER) || defined(POV_PATTERN_HEXAGON) || defined(POV_PATTERN_BRICK)
    povMapEntry(int(raw + 0.5), rgb, ft);
#else
    povColorMap(povMapInput(raw), rgb, ft);
#endif
}

#ifndef POV_SKY
// Homogeneous, like povWorldPosition: planes have vertices at infinity.
varying vec4 povPatternPosition;

// The pigment at this pixel of a surface.
void povPatternPigment(out vec3 rgb, out vec2 ft)
{
    povPatternPigmentAt(povPatternPosition.xyz / povPatternPosition.w, rgb, ft);
}
#endif

#else
void povPatternNone() {}
#endif
