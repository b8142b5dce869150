#version 130
// osgPovMaterial pigment patterns: POV-Ray 3.7's pattern functions, frequency/phase/waves and
// colour maps, evaluated per pixel in pattern space (the formulas are scene/Pattern.cpp's and
// scene/NoisePattern.cpp's, each checked against povray). Linked into the surface program's
// fragment stage; a material compiles only the one pattern it uses (POV_PATTERN_<KIND>), and
// the noise code only when it reads noise (POV_NOISE) or is moved by turbulence
// (POV_TURBULENCE). GLSL 1.30 for the integer hashing of the noise lattice.
//
// The build makes a second copy of this file for normal patterns, pov_normal_pattern.frag,
// with every "pov" name turned into "povN" and every "POV_" define into "POVN_"
// (shaders/CMakeLists.txt): a material's pigment and normal can be two different patterns.
#pragma import_defines(POV_NO_VARYING, POV_LONG_MAP, POV_PIGMENT_MAP, POV_PATTERN, POV_PATTERN_CHECKER, POV_PATTERN_HEXAGON, POV_PATTERN_BRICK, POV_PATTERN_GRADIENT, POV_PATTERN_RADIAL, POV_PATTERN_ONION, POV_PATTERN_SPHERICAL, POV_PATTERN_CYLINDRICAL, POV_PATTERN_BOXED, POV_PATTERN_PLANAR, POV_PATTERN_BOZO, POV_PATTERN_DENTS, POV_PATTERN_GRANITE, POV_PATTERN_LEOPARD, POV_PATTERN_MARBLE, POV_PATTERN_WOOD, POV_PATTERN_AGATE, POV_PATTERN_WRINKLES, POV_PATTERN_RIPPLES, POV_PATTERN_WAVES, POV_WAVE_SOURCES, POV_PATTERN_CRACKLE, POV_PATTERN_AVERAGE, POV_PATTERN_FUNCTION, POV_PATTERN_IMAGE, POV_PATTERN_SPIRAL1, POV_PATTERN_SPIRAL2, POV_PATTERN_QUILTED, POV_PATTERN_MANDEL, POV_PATTERN_JULIA, POV_PATTERN_SLOPE, POV_NOISE, POV_TURBULENCE, POV_WARPS)

#ifdef POV_PATTERN

// A colour map of more than 64 entries (POV-Ray allows 256) selects the long arrays; the rest
// keep the short ones, which every GL 3 fragment stage holds beside the other uniforms.
#ifdef POV_LONG_MAP
#define POV_MAP_ENTRIES 256
#else
#define POV_MAP_ENTRIES 64
#endif

// frequency, phase, wave (PatternParams::Wave), poly_wave's exponent
uniform vec4 povPatternWave;
// gradient: its vector; brick: brick_size and (w) mortar; crackle: its form
uniform vec4 povPatternShape;
// List patterns: one entry per index; map patterns: the colour map, values in .x of the second.
uniform float povMapCount;
uniform vec4 povMapColor[POV_MAP_ENTRIES]; // rgb, filter
// Two entries per element, (value, transmit) of entry 2k then of 2k + 1: arrays of vec2 take a
// whole vec4 slot each on most GPUs.
uniform vec4 povMapValueTransmit[POV_MAP_ENTRIES / 2];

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

// POV-Ray's triangle wave: 0 at the integers, 1 halfway.
float povTriangleWave(float v)
{
    float t = v - floor(v);
    return t >= 0.5 ? 2.0 * (1.0 - t) : 2.0 * t;
}

#ifdef POV_PATTERN_QUILTED
// quilted: the offset from the centre of p's unit cell, scaled by the cubic through 0,
// control0, control1 and 1 (in .x, .y) of its length, with POV-Ray's 1 / sqrt(3/4). A pigment
// takes the mean of its absolute coordinates, a normal (pov_normal.frag) the vector.
vec3 povQuiltedOffset(vec3 p)
{
    vec3 v = p - floor(p) - vec3(0.5);
    float t = length(v);
    float u = 1.0 - t;
    float c0 = povPatternShape.x;
    float c1 = povPatternShape.y;
    return v * ((t * t * t + 3.0 * t * u * u * c0 + 3.0 * t * t * u * c1) * 1.154700538);
}
#endif

#if defined(POV_PATTERN_RIPPLES) || defined(POV_PATTERN_WAVES)
#ifndef POV_WAVE_SOURCES
#define POV_WAVE_SOURCES 10
#endif
// POV-Ray's wave sources, `number_of_waves` of them (MaterialLibrary sets the count): centre
// and (w) frequency (scene::waveSources).
uniform vec4 povWaveSources[POV_WAVE_SOURCES];

// sin(2πv) of v's fraction, which a float keeps for rings far from their source.
float povWaveCycloidal(float v)
{
    return sin(fract(v) * 2.0 * POV_PI);
}

// Source k's wave at p, with p's offset from it and the offset's length d (1 at the source
// itself): ripples' sin(2π(d·frequency + phase)); waves' at d times the source's own
// frequency too, divided by that frequency (scene::wavesValue).
float povWaveOf(int k, vec3 p, out vec3 offset, out float d)
{
    offset = p - povWaveSources[k].xyz;
    d = length(offset);
    if (d == 0.0)
        d = 1.0;
#ifdef POV_PATTERN_RIPPLES
    return povWaveCycloidal(d * povPatternWave.x + povPatternWave.y);
#else
    float f = povWaveSources[k].w;
    return povWaveCycloidal(d * povPatternWave.x * f + povPatternWave.y) / f;
#endif
}

// The mean of the sources' waves at p: the pigment's value before its mapping.
float povWavesMean(vec3 p)
{
    float sum = 0.0;
    vec3 offset;
    float d;
    for (int k = 0; k < POV_WAVE_SOURCES; ++k)
        sum += povWaveOf(k, p, offset, d);
    return sum / float(POV_WAVE_SOURCES);
}

// The mean of the sources' waves along their unit offsets: a normal's tilt (pov_normal.frag).
vec3 povWavesTilt(vec3 p)
{
    vec3 tilt = vec3(0.0);
    vec3 offset;
    float d;
    for (int k = 0; k < POV_WAVE_SOURCES; ++k)
    {
        float w = povWaveOf(k, p, offset, d);
        tilt += (w / d) * offset;
    }
    return tilt / float(POV_WAVE_SOURCES);
}
#endif

#if defined(POV_PATTERN_MANDEL) || defined(POV_PATTERN_JULIA)
// mandel, julia and magnet (scene/FractalPattern.cpp): iterations, exponent (2 to 33), magnet
// type (0: z^n + c), unused; julia's c in povPatternShape.xy.
uniform vec4 povPatternFractal;
// interior type, interior factor, exterior type, exterior factor
uniform vec4 povPatternFractalValue;

vec2 povComplexMul(vec2 a, vec2 b)
{
    return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x);
}

vec2 povComplexDiv(vec2 a, vec2 b)
{
    return vec2(a.x * b.x + a.y * b.y, a.y * b.x - a.x * b.y) / dot(b, b);
}

// One step of the orbit: z^n + c, or POV-Ray's magnet map of type 1 or 2.
vec2 povFractalStep(vec2 z, vec2 c, int exponent, int magnet)
{
    vec2 one = vec2(1.0, 0.0);
    if (magnet == 0)
    {
        vec2 w = z;
        for (int k = 1; k < exponent; ++k)
            w = povComplexMul(w, z);
        return w + c;
    }
    vec2 z2 = povComplexMul(z, z);
    vec2 q;
    if (magnet == 1)
    {
        q = povComplexDiv(z2 + c - one, 2.0 * z + c - 2.0 * one);
    }
    else
    {
        vec2 c1c2 = povComplexMul(c - one, c - 2.0 * one);
        q = povComplexDiv(povComplexMul(z2, z) + 3.0 * povComplexMul(c - one, z) + c1c2,
                          3.0 * z2 + 3.0 * povComplexMul(c - 2.0 * one, z) + c1c2 + one);
    }
    return povComplexMul(q, q);
}

// What the last z (and the iteration, the least |z|²) reads: the exterior or interior type.
float povFractalColour(float type, float factor, vec2 z, float iteration, float least)
{
    if (type < 0.5)
        return factor;
    if (type < 1.5) // exterior: the share of the iterations; interior: the least |z|
        return iteration >= 0.0 ? iteration / povPatternFractal.x : sqrt(least) * factor;
    if (type < 2.5)
        return z.x * factor;
    if (type < 3.5)
        return z.y * factor;
    if (type < 4.5)
        return z.x * z.x * factor;
    if (type < 5.5)
        return z.y * z.y * factor;
    if (type < 6.5) // exterior: |z|·factor; interior: POV-Ray's a² + b²·factor
        return iteration >= 0.0 ? length(z) * factor : z.x * z.x + z.y * z.y * factor;
    // exterior 7 and 8: bands of the factor's (8: 1 + the factor's) whole iterations
    return mod(iteration, floor(type < 7.5 ? factor : 1.0 + factor)) / factor;
}

float povFractal(vec2 p)
{
    int iterations = int(povPatternFractal.x);
    int exponent = int(povPatternFractal.y);
    int magnet = int(povPatternFractal.z);
#ifdef POV_PATTERN_JULIA
    vec2 z = p;
    vec2 c = povPatternShape.xy;
    float least = dot(z, z);
#else
    // mandel starts at z = c (magnet at z = 0)
    vec2 z = magnet == 0 ? p : vec2(0.0);
    vec2 c = p;
    float least = magnet == 0 ? dot(z, z) : 10000.0;
#endif
    for (int i = 0; i < iterations; ++i)
    {
        z = povFractalStep(z, c, exponent, magnet);
        float norm = dot(z, z);
        least = min(least, norm);
        vec2 d = z - vec2(1.0, 0.0);
        if (magnet == 0 ? norm > 4.0 : norm > 10000.0 || dot(d, d) < 1.0e-4)
            return povFractalColour(povPatternFractalValue.z, povPatternFractalValue.w, z,
                                    float(i), least);
    }
    return povFractalColour(povPatternFractalValue.x, povPatternFractalValue.y, z, -1.0, least);
}
#endif

// The angle of (x, z) from +x towards +z as a share of a turn, in [0, 1): the longitude of the
// image maps and the mapping warps.
float povTurnAroundY(float x, float z)
{
    float theta = acos(clamp(x / sqrt(x * x + z * z), -1.0, 1.0));
    return (z < 0.0 ? 2.0 * POV_PI - theta : theta) / (2.0 * POV_PI);
}

// C's fmod: the remainder has the sign of x.
float povFmod(float x, float y)
{
    float q = x / y;
    return x - y * (q < 0.0 ? ceil(q) : floor(q));
}

#ifdef POV_PATTERN_SLOPE
// slope (scene/SlopePattern.cpp): the slope's low value, range and weight, point_at (0 or 1);
// the unit altitude vector and its weight; the altitude's low value and range. The slope's
// unit vector, or point_at's world point, in povPatternShape.xyz.
uniform vec4 povPatternSlope;
uniform vec4 povPatternAltitude;
uniform vec2 povPatternAltitudeRange;
// The surface at this pixel, set by pov_surface.frag's main: its world normal, turned to face
// the ray, and its world point. Every renamed copy of this code reads the same two.
vec3 osgPovSlopeNormal;
vec3 osgPovSlopePoint;

float povSlope(vec3 p)
{
    vec3 towards = povPatternSlope.w > 0.5 ? normalize(povPatternShape.xyz - osgPovSlopePoint)
                                           : povPatternShape.xyz;
    float value = (asin(clamp(dot(osgPovSlopeNormal, towards), -1.0, 1.0)) * 2.0 / POV_PI + 1.0) *
                  0.5;
    if (povPatternSlope.y != 0.0)
        value = (value - povPatternSlope.x) / povPatternSlope.y;
    if (povPatternAltitude.w == 0.0 && value == 1.0)
        return 0.99999994; // a slope alone keeps its top just below 1
    if (povPatternAltitude.w != 0.0)
    {
        float altitude = dot(p, povPatternAltitude.xyz);
        if (povPatternAltitudeRange.y != 0.0)
            altitude = (altitude - povPatternAltitudeRange.x) / povPatternAltitudeRange.y;
        value = povPatternSlope.z * value + povPatternAltitude.w * altitude;
    }
    return value < 0.0 ? 1.0 + povFmod(value, 1.0) : povFmod(value, 1.0);
}
#endif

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

#ifdef POV_NOISE
// POV-Ray's lattice noise (scene/Noise.cpp): the hash permutation, doubled, one texel each, and
// per table entry k the texel (value[k] / 2, value[k + 1], value[k + 2], value[k + 3]): a
// corner's half value and gradient in one fetch.
uniform sampler1D povNoiseHash;
uniform sampler1D povNoiseValues;
// crackle's cell points (texels 0 to 4095), then generator 3's Perlin tables: texel 4096 + k
// holds gradient k (rgb) and permutation value k (a), k up to 4097 (NoiseTextures.cpp).
uniform sampler1D povCrackleCells;
// (lambda, omega, agate_turb, generator); turbulence's amount and (w) octaves.
uniform vec4 povNoiseParams;
uniform vec4 povTurbulence;

int povHash(int i)
{
    return int(texelFetch(povNoiseHash, i, 0).r);
}

vec4 povNoiseEntry(int k)
{
    return texelFetch(povNoiseValues, k, 0);
}

// The lattice cell of p (wrapped to 4096 as POV-Ray offsets and wraps it) and the offset in it.
void povLatticeCell(vec3 p, out ivec3 cell, out vec3 f)
{
    vec3 fl = floor(p);
    f = p - fl;
    cell = (ivec3(fl) + ivec3(10000)) & ivec3(0xFFF);
}

// The eight corners' table entries, in the order (x, y, z) = 000, 100, 010, 110, 001, ...
void povCornerEntries(ivec3 c, out int e[8])
{
    int hx0 = povHash(c.x);
    int hx1 = povHash(c.x + 1);
    int h00 = povHash(hx0 ^ c.y);
    int h10 = povHash(hx1 ^ c.y);
    int h01 = povHash(hx0 ^ (c.y + 1));
    int h11 = povHash(hx1 ^ (c.y + 1));
    for (int cz = 0; cz < 2; ++cz)
    {
        int z = c.z + cz;
        e[4 * cz + 0] = povHash(h00 ^ z) & 0xFF;
        e[4 * cz + 1] = povHash(h10 ^ z) & 0xFF;
        e[4 * cz + 2] = povHash(h01 ^ z) & 0xFF;
        e[4 * cz + 3] = povHash(h11 ^ z) & 0xFF;
    }
}

float povCornerWeight(vec3 s, int corner)
{
    vec3 pick = vec3(corner & 1, (corner >> 1) & 1, corner >> 2);
    vec3 w = mix(vec3(1.0) - s, s, pick);
    return w.x * w.y * w.z;
}

vec3 povCornerOffset(vec3 f, int corner)
{
    return f - vec3(corner & 1, (corner >> 1) & 1, corner >> 2);
}

int povPerlinPermutation(int k)
{
    return int(texelFetch(povCrackleCells, 4096 + k, 0).a);
}

// Generator 3: Perlin's gradient noise over 2048 unit gradients (scene/Noise.cpp). POV-Ray adds
// 10000000.023157213 to each coordinate before it takes the lattice cell; a float cannot hold
// that sum, so its whole part (10000000, 1664 modulo 2048) goes to the cell index instead.
float povPerlinNoise(vec3 p)
{
    vec3 q = p + vec3(0.023157213);
    vec3 fl = floor(q);
    vec3 r = q - fl;
    ivec3 b0 = (ivec3(fl) + ivec3(1664)) & ivec3(2047);
    ivec3 b1 = (b0 + ivec3(1)) & ivec3(2047);
    int i = povPerlinPermutation(b0.x);
    int j = povPerlinPermutation(b1.x);
    int rows[4];
    rows[0] = povPerlinPermutation(i + b0.y);
    rows[1] = povPerlinPermutation(j + b0.y);
    rows[2] = povPerlinPermutation(i + b1.y);
    rows[3] = povPerlinPermutation(j + b1.y);
    vec3 s = r * r * (3.0 - 2.0 * r);
    float planes[2];
    for (int cz = 0; cz < 2; ++cz)
    {
        int bz = cz == 0 ? b0.z : b1.z;
        float lines[2];
        for (int cy = 0; cy < 2; ++cy)
        {
            float ends[2];
            for (int cx = 0; cx < 2; ++cx)
            {
                vec3 d = r - vec3(float(cx), float(cy), float(cz));
                vec3 g = texelFetch(povCrackleCells, 4096 + rows[2 * cy + cx] + bz, 0).rgb;
                ends[cx] = dot(g, d);
            }
            lines[cy] = ends[0] + s.x * (ends[1] - ends[0]);
        }
        planes[cz] = lines[0] + s.y * (lines[1] - lines[0]);
    }
    return planes[0] + s.z * (planes[1] - planes[0]);
}

// POV-Ray's Noise() by generator (below 1.5: the original range; 2: the corrected one; 3:
// Perlin's, with POV-Ray's correction of its bias and range): in [0, 1].
float povNoiseBy(vec3 p, float generator)
{
    if (generator > 2.5)
        return clamp(0.5 * (1.59 * povPerlinNoise(p) + 0.985), 0.0, 1.0);
    ivec3 c;
    vec3 f;
    povLatticeCell(p, c, f);
    vec3 s = f * f * (3.0 - 2.0 * f);
    int e[8];
    povCornerEntries(c, e);
    float sum = 0.0;
    for (int k = 0; k < 8; ++k)
    {
        vec4 t = povNoiseEntry(e[k]);
        sum += povCornerWeight(s, k) * (t.x + dot(t.yzw, povCornerOffset(f, k)));
    }
    float n = generator < 1.5 ? sum + 0.5 : (sum + 1.05242) * 0.48985582;
    return clamp(n, 0.0, 1.0);
}

// The same by the pattern's generator (noise_generator, 1 or 2).
float povNoise(vec3 p)
{
    return povNoiseBy(p, povNoiseParams.w);
}

// POV-Ray's DNoise(): components from table entries k, k + 4 and k + 8.
vec3 povDNoise(vec3 p)
{
    ivec3 c;
    vec3 f;
    povLatticeCell(p, c, f);
    vec3 s = f * f * (3.0 - 2.0 * f);
    int e[8];
    povCornerEntries(c, e);
    vec3 sum = vec3(0.0);
    for (int k = 0; k < 8; ++k)
    {
        vec3 d = povCornerOffset(f, k);
        vec4 tx = povNoiseEntry(e[k]);
        vec4 ty = povNoiseEntry(e[k] + 4);
        vec4 tz = povNoiseEntry(e[k] + 8);
        sum += povCornerWeight(s, k) *
               vec3(tx.x + dot(tx.yzw, d), ty.x + dot(ty.yzw, d), tz.x + dot(tz.yzw, d));
    }
    return sum;
}

// One octave of Turbulence(): generator 1 takes noise as it is, generator 2 2·noise − 0.5,
// clamped in the first octave only.
float povOctave(vec3 p, bool first)
{
    float n = povNoise(p);
    if (povNoiseParams.w < 1.5)
        return n;
    float v = 2.0 * n - 0.5;
    return first ? clamp(v, 0.0, 1.0) : v;
}

float povTurbulenceValue(vec3 p)
{
    float value = povOctave(p, true);
    float l = povNoiseParams.x;
    float o = povNoiseParams.y;
    int octaves = int(povTurbulence.w);
    for (int i = 2; i <= 10; ++i)
    {
        if (i > octaves)
            break;
        value += o * povOctave(p * l, false);
        l *= povNoiseParams.x;
        o *= povNoiseParams.y;
    }
    return value;
}

// DTurbulence() of `octaves` octaves, each `lambda` times finer and `omega` times weaker.
vec3 povDTurbulenceOf(vec3 p, int octaves, float lambda, float omega)
{
    vec3 value = povDNoise(p);
    float l = lambda;
    float o = omega;
    for (int i = 2; i <= 10; ++i)
    {
        if (i > octaves)
            break;
        value += o * povDNoise(p * l);
        l *= lambda;
        o *= omega;
    }
    return value;
}

vec3 povDTurbulence(vec3 p)
{
    return povDTurbulenceOf(p, int(povTurbulence.w), povNoiseParams.x, povNoiseParams.y);
}

// POV-Ray's cycloidal(): sin(2πv) of the fractional part.
float povCycloidal(float v)
{
    return sin(fract(v) * 2.0 * POV_PI);
}
#endif

#ifdef POV_PATTERN_CRACKLE
// crackle (scene/CracklePattern.cpp): one point per unit cell, at the cell's corner plus the
// texel of the cell's hash (POV-Ray's pattern random table entries s, s + 1, s + 2), in
// povCrackleCells.
// metric, offset, solid (0 or 1)
uniform vec4 povPatternCrackle;

// The distance in the metric, without its root: squared for 2, Manhattan for 1.
float povCrackleSum(vec3 d, float metric)
{
    if (metric == 2.0)
        return dot(d, d);
    vec3 a = abs(d);
    if (metric == 1.0)
        return a.x + a.y + a.z;
    return pow(a.x, metric) + pow(a.y, metric) + pow(a.z, metric);
}

float povCrackleRoot(float sum, float metric)
{
    return metric == 2.0 ? sqrt(sum) : (metric == 1.0 ? sum : pow(sum, 1.0 / metric));
}

float povCrackle(vec3 p)
{
    float metric = povPatternCrackle.x;
    // The cells POV-Ray searches: offsets −2..2 with at most one ±2. Distances are taken from
    // the point's place in its own cell, so that floats keep their precision far out.
    vec3 cellOrigin = floor(p - vec3(1e-10));
    ivec3 cell = ivec3(cellOrigin);
    vec3 q = p - cellOrigin;
    vec3 d = vec3(1e30); // the three smallest sums, in order
    vec3 nearest = vec3(0.0);
    for (int x = -2; x <= 2; ++x)
    {
        int hx = povHash((cell.x + x) & 0xFFF);
        for (int y = -2; y <= 2; ++y)
        {
            if (abs(x) == 2 && abs(y) == 2)
                continue;
            int hxy = povHash(hx ^ ((cell.y + y) & 0xFFF));
            for (int z = -2; z <= 2; ++z)
            {
                if (abs(z) == 2 && (abs(x) == 2 || abs(y) == 2))
                    continue;
                int seed = povHash(hxy ^ ((cell.z + z) & 0xFFF));
                vec3 point = vec3(x, y, z) + texelFetch(povCrackleCells, seed, 0).rgb;
                float sum = povCrackleSum(point - q, metric);
                if (sum < d.x)
                {
                    d = vec3(sum, d.xy);
                    nearest = point;
                }
                else if (sum < d.y)
                    d.yz = vec2(sum, d.y);
                else if (sum < d.z)
                    d.z = sum;
            }
        }
    }
    float offset = povPatternCrackle.y;
    if (offset != 0.0)
        d += vec3(metric == 2.0 ? offset * offset : (metric == 1.0 ? offset : pow(offset, metric)));
    float value;
    if (povPatternCrackle.z > 0.5)
        value = povNoise(cellOrigin + nearest); // one value per cell: its point's noise
    else
        value = dot(povPatternShape.xyz,
                    vec3(povCrackleRoot(d.x, metric), povCrackleRoot(d.y, metric),
                         povCrackleRoot(d.z, metric)));
    return clamp(value, 0.0, 1.0);
}
#endif

#ifdef POV_WARPS
// The pattern's warps (WarpParams, scene/Pattern.cpp's Warp::apply): A = (kind, axis, width,
// octaves), B = the vector, C = (lambda, omega) or the repeat's flip; povWarpMatrix undoes the
// transforms written before each.
uniform mat4 povWarpMatrix[POV_WARPS];
uniform vec4 povWarpA[POV_WARPS];
uniform vec4 povWarpB[POV_WARPS];
uniform vec4 povWarpC[POV_WARPS];

// A mapping warp's result turned by its orientation o (none for z).
vec3 povWarpOriented(vec3 p, vec3 o)
{
    if (o == vec3(0.0, 0.0, 1.0))
        return p;
    return vec3(o.x * p.z + o.y * p.x + o.z * p.x, o.x * p.y - o.y * p.z + o.z * p.y,
                -o.x * p.x + o.y * p.y + o.z * p.z);
}

float povWarpDistanceScale(float d, float e)
{
    return e == 0.0 ? 1.0 : e == 1.0 ? d : pow(d, e);
}

vec3 povWarpCubic(vec3 p)
{
    vec3 a = abs(p);
    const float third = 1.0 / 3.0;
    if (p.x >= 0.0 && p.x >= a.y && p.x >= a.z)
        return vec3(0.75 - 0.125 * (p.z / p.x + 1.0), third + third * 0.5 * (p.y / p.x + 1.0), p.x);
    if (p.y >= 0.0 && p.y >= a.x && p.y >= a.z)
        return vec3(0.25 + 0.125 * (p.x / p.y + 1.0), 1.0 - third * 0.5 * (p.z / p.y + 1.0), p.y);
    if (p.z >= 0.0 && p.z >= a.x && p.z >= a.y)
        return vec3(0.25 + 0.125 * (p.x / p.z + 1.0), third + third * 0.5 * (p.y / p.z + 1.0), p.z);
    if (p.x < 0.0 && p.x <= -a.y && p.x <= -a.z)
        return vec3(0.125 * (p.z / -p.x + 1.0), third + third * 0.5 * (p.y / -p.x + 1.0), -p.x);
    if (p.y < 0.0 && p.y <= -a.x && p.y <= -a.z)
        return vec3(0.25 + 0.125 * (p.x / -p.y + 1.0), third * 0.5 * (p.z / -p.y + 1.0), -p.y);
    return vec3(1.0 - 0.125 * (p.x / -p.z + 1.0), third + third * 0.5 * (p.y / -p.z + 1.0), -p.z);
}

// The mapping warps and the black hole (kinds 2 .. 7).
vec3 povWarpMapped(int i, vec3 p)
{
    vec4 a = povWarpA[i];
    vec3 o = povWarpB[i].xyz;
    float e = povWarpC[i].x;
    if (a.x < 2.5) // planar
        return povWarpOriented(vec3(p.xy, a.z), o);
    if (a.x < 3.5) // cylindrical
    {
        float across = length(p.xz);
        if (across == 0.0)
            return p;
        return povWarpOriented(
            vec3(povTurnAroundY(p.x, p.z) * povWarpDistanceScale(across, e), p.y, across), o);
    }
    if (a.x < 4.5) // spherical
    {
        float d = length(p);
        if (d == 0.0)
            return p;
        vec3 n = p / d;
        float latitude = 0.5 + asin(clamp(n.y, -1.0, 1.0)) / POV_PI;
        float longitude = n.x == 0.0 && n.z == 0.0 ? 0.0 : povTurnAroundY(n.x, n.z);
        float s = povWarpDistanceScale(d, e);
        return povWarpOriented(vec3(longitude * s, latitude * s, d), o);
    }
    if (a.x < 5.5) // toroidal
    {
        float across = length(p.xz);
        if (across == 0.0)
            return p;
        float ring = across - a.z;
        float d = length(vec2(ring, p.y));
        float phi = acos(clamp(-ring / d, -1.0, 1.0));
        if (p.y > 0.0)
            phi = 2.0 * POV_PI - phi;
        float s = povWarpDistanceScale(d, e);
        return povWarpOriented(vec3(povTurnAroundY(p.x, p.z) * s, phi / (2.0 * POV_PI) * s, d), o);
    }
    if (a.x < 6.5)
        return povWarpCubic(p);
    // black hole: a share of the way to the centre (away from it, inverse)
    vec3 delta = p - o;
    float l = length(delta);
    if (l >= a.z)
        return p;
    float pull = min(pow((a.z - l) / a.z, e) * povWarpC[i].y, 1.0);
    return p + delta * (a.y > 0.5 ? -pull : pull);
}

vec3 povWarpPoint(int i, vec3 p)
{
    vec4 a = povWarpA[i];
    if (a.x > 1.5)
        return povWarpMapped(i, p);
    if (a.x < 0.5)
    {
#ifdef POV_NOISE
        p += povDTurbulenceOf(p, int(a.w), povWarpC[i].x, povWarpC[i].y) * povWarpB[i].xyz;
#endif
        return p;
    }
    // repeat: the first slab's copy, flipped in odd slabs within the slab, offset per slab.
    vec3 e = vec3(a.y < 0.5 ? 1.0 : 0.0, a.y > 0.5 && a.y < 1.5 ? 1.0 : 0.0, a.y > 1.5 ? 1.0 : 0.0);
    float slab = floor(dot(p, e) / a.z);
    p -= e * (slab * a.z);
    if (mod(slab, 2.0) != 0.0)
    {
        vec3 flip = povWarpC[i].xyz;
        p *= flip;
        if (dot(flip, e) < 0.0)
            p += e * a.z;
    }
    return p + slab * povWarpB[i].xyz;
}
#endif

// The warps, the last written first, each followed by the transforms written before it; then
// the classic turbulence warp, after every transform, before the pattern reads the point.
vec3 povPatternWarp(vec3 p)
{
#ifdef POV_WARPS
    for (int i = POV_WARPS - 1; i >= 0; --i)
        p = (povWarpMatrix[i] * vec4(povWarpPoint(i, p), 1.0)).xyz;
#endif
#ifdef POV_TURBULENCE
    p += povDTurbulence(p) * povTurbulence.xyz;
#endif
    return p;
}

#ifdef POV_PATTERN_IMAGE
// image_map (scene/ImageMap.cpp, POV-Ray's mappings and pixel lookup): the picture in linear
// float texels, nearest, repeated (clamped with `once`); interpolation by four fetches.
uniform sampler2D povImage;
uniform vec4 povImageParams; // mapping (0 planar, 1 spherical, 2 cylindrical, 5 torus), once,
                             // interpolate; w: 1 the texels hold palette indices, 2 the
                             // texture's lower half of rows holds each pixel's filter (in r)
uniform vec4 povImageSizeFT; // width, height, filter all, transmit all

// The pixel (column, row from the top) at pattern-space point p; false off the image.
bool povImagePixel(vec3 p, out vec2 xy)
{
    float w = povImageSizeFT.x;
    float h = povImageSizeFT.y;
    bool once = povImageParams.y > 0.5;
    float u = 0.0;
    float v = 0.0;
    xy = vec2(0.0);
    if (povImageParams.x < 0.5)
    {
        if (once && (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0))
            return false;
        u = povFmod(p.x * w, w);
        v = povFmod(p.y * h, h);
    }
    else if (povImageParams.x < 1.5)
    {
        float len = length(p);
        if (len == 0.0)
            return false;
        vec3 n = p / len;
        u = (length(n.xz) == 0.0 ? 0.0 : povTurnAroundY(n.x, n.z)) * w;
        v = (0.5 + asin(clamp(n.y, -1.0, 1.0)) / POV_PI) * h;
    }
    else if (povImageParams.x < 2.5)
    {
        if (once && (p.y < 0.0 || p.y > 1.0))
            return false;
        v = povFmod(p.y * h, h);
        float len = length(p);
        if (len == 0.0 || (p.x == 0.0 && p.z == 0.0))
            return false;
        u = povTurnAroundY(p.x / len, p.z / len) * w;
    }
    else
    {
        float across = length(p.xz);
        if (across == 0.0)
            return false;
        float turn = povTurnAroundY(p.x, p.z);
        float ring = across - 1.0;
        float phi = acos(clamp(-ring / length(vec2(ring, p.y)), -1.0, 1.0));
        if (p.y > 0.0)
            phi = 2.0 * POV_PI - phi;
        u = turn * w;
        v = phi / (2.0 * POV_PI) * h;
    }
    if (once && (u >= w || v >= h || u < 0.0 || v < 0.0))
        return false;
    xy = vec2(u - w * floor(u / w), -v - h * floor(-v / h));
    return true;
}

// Pixel ij's colour (lower 0) or filter (lower 1: the texture's lower half), wrapped, or
// clamped with `once`.
vec4 povImageTexel(vec2 ij, float lower)
{
    vec2 size = povImageSizeFT.xy;
    ij = povImageParams.y > 0.5 ? clamp(ij, vec2(0.0), size - 1.0) : ij - size * floor(ij / size);
    ij = min(ij, size - 1.0); // the division's rounding
    float rows = povImageParams.w > 1.5 ? 2.0 : 1.0;
    return texture2D(povImage, (ij + vec2(0.0, lower * size.y) + 0.5) / vec2(size.x, size.y * rows));
}

// The colour (lower 0) or the filter (lower 1) at pixel coordinates xy, through the image's
// interpolation (POV-Ray blends each corner's filter and transmit with its colour).
vec4 povImageBlendAt(vec2 xy, float lower)
{
    vec4 c;
    if (povImageParams.z < 0.5)
    {
        c = povImageTexel(floor(xy), lower);
    }
    else
    {
        vec2 s = xy + 0.5;
        vec2 i = floor(s);
        vec2 f = s - i;
        vec4 w = vec4(f.x * f.y, (1.0 - f.x) * f.y, f.x * (1.0 - f.y), (1.0 - f.x) * (1.0 - f.y));
        if (povImageParams.z > 3.5)
        {
            // interpolate 4: each corner by its inverse squared distance
            vec2 g = 1.0 - f;
            w = 1.0 / max(vec4(dot(g, g), dot(vec2(f.x, g.y), vec2(f.x, g.y)),
                               dot(vec2(g.x, f.y), vec2(g.x, f.y)), dot(f, f)),
                          vec4(1e-30));
            w /= w.x + w.y + w.z + w.w;
        }
        c = povImageTexel(i, lower) * w.x + povImageTexel(i - vec2(1.0, 0.0), lower) * w.y +
            povImageTexel(i - vec2(0.0, 1.0), lower) * w.z + povImageTexel(i - 1.0, lower) * w.w;
    }
    return c;
}

// The colour at pixel coordinates xy, through the image's interpolation.
vec4 povImageColourAt(vec2 xy)
{
    return povImageBlendAt(xy, 0.0);
}

void povImagePigment(vec3 p, out vec3 rgb, out vec2 ft)
{
    vec2 xy;
    if (!povImagePixel(p, xy))
    {
        rgb = vec3(1.0); // off the image: clear
        ft = vec2(0.0, 1.0);
        return;
    }
    vec4 c = povImageColourAt(xy);
    rgb = c.rgb;
    float entryFilter = povImageParams.w > 1.5 ? povImageBlendAt(xy, 1.0).r : 0.0;
    ft = vec2(povImageSizeFT.z + entryFilter, 1.0 - c.a + povImageSizeFT.w);
}
#endif

#ifdef POV_PATTERN_FUNCTION
// The user function's value: MaterialLibrary's copy of the GLSL the pattern holds.
float povFunctionPattern(vec3 p);
#endif

// The raw value at an already warped point.
float povPatternValue(vec3 p)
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
#elif defined(POV_PATTERN_BOZO)
    return povNoise(p); // bozo, spotted, bumps
#elif defined(POV_PATTERN_DENTS)
    float n = povNoise(p);
    return n * n * n;
#elif defined(POV_PATTERN_GRANITE)
    float sum = 0.0;
    float f = 1.0;
    for (int i = 0; i < 6; ++i)
    {
        float n = povNoise(4.0 * f * p);
        sum += (povNoiseParams.w < 1.5 ? abs(0.5 - n) : min(abs(1.0 - 2.0 * n), 0.5)) / f;
        f *= 2.0;
    }
    return sum;
#elif defined(POV_PATTERN_LEOPARD)
    float s = (sin(p.x) + sin(p.y) + sin(p.z)) / 3.0;
    return s * s;
#elif defined(POV_PATTERN_MARBLE)
    return povTurbulence.x == 0.0 ? p.x : p.x + povTurbulence.x * povTurbulenceValue(p);
#elif defined(POV_PATTERN_WOOD)
    float a = p.x;
    float b = p.y;
    if (povTurbulence.xy != vec2(0.0))
    {
        vec3 d = povDTurbulence(p);
        a += povCycloidal((p.x + d.x) * povTurbulence.x);
        b += povCycloidal((p.y + d.y) * povTurbulence.y);
    }
    return sqrt(a * a + b * b);
#elif defined(POV_PATTERN_AGATE)
    float t = povNoiseParams.z * povTurbulenceValue(p);
    float n = 0.5 * (povCycloidal(1.3 * t + 1.1 * p.z) + 1.0);
    return n < 0.0 ? 0.0 : pow(min(n, 1.0), 0.77);
#elif defined(POV_PATTERN_WRINKLES)
    float value = 0.0;
    float weight = 1.0;
    float scale = 1.0;
    for (int i = 0; i < 10; ++i)
    {
        float n = povNoise(scale * p);
        value += weight * (povNoiseParams.w < 1.5 ? n : clamp(2.0 * n - 0.5, 0.0, 1.0));
        weight *= 0.5;
        scale *= 2.0;
    }
    return value / 2.0;
#elif defined(POV_PATTERN_CRACKLE)
    return povCrackle(p);
#elif defined(POV_PATTERN_SPIRAL1) || defined(POV_PATTERN_SPIRAL2)
    // The angle around z from −y, as POV-Ray's asin form gives it; the arms in .x. The
    // turbulence counts twice, as in POV-Ray: p has moved by it, and its value is added.
    float r = length(p.xy);
    float angle = 0.0;
    if (r != 0.0)
    {
        float a = asin(clamp(p.y / r, -1.0, 1.0));
        angle = p.x < 0.0 ? 1.5 * POV_PI - a : 0.5 * POV_PI + a;
    }
    float turb = povTurbulence.x == 0.0 ? 0.0 : povTurbulence.x * povTurbulenceValue(p);
    float value = p.z + r + povPatternShape.x * angle / (2.0 * POV_PI) + turb;
#if defined(POV_PATTERN_SPIRAL1)
    return value;
#else
    return povTriangleWave(value) + povTriangleWave(r);
#endif
#elif defined(POV_PATTERN_QUILTED)
    vec3 q = abs(povQuiltedOffset(p));
    return (q.x + q.y + q.z) / 3.0;
#elif defined(POV_PATTERN_RIPPLES)
    return 0.5 * (1.0 + povWavesMean(p));
#elif defined(POV_PATTERN_WAVES)
    return 0.2 * (2.5 + povWavesMean(p));
#elif defined(POV_PATTERN_MANDEL) || defined(POV_PATTERN_JULIA)
    return povFractal(p.xy);
#elif defined(POV_PATTERN_SLOPE)
    return povSlope(p);
#elif defined(POV_PATTERN_FUNCTION)
    return povFunctionPattern(p);
#else
    return 0.0;
#endif
}

float povPatternRaw(vec3 p)
{
    return povPatternValue(povPatternWarp(p));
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
        return povTriangleWave(v);
    if (wave < 2.5)
        return 0.5 * (1.0 + sin(2.0 * POV_PI * v));
    if (wave < 3.5)
        return abs(sin(POV_PI * v));
    if (wave < 4.5)
        return v * v * (3.0 - 2.0 * v);
    return pow(v, povPatternWave.w);
}

// Entry i's (value, transmit).
vec2 povMapValueTransmitOf(int i)
{
    vec4 pair = povMapValueTransmit[i / 2];
    return (i - 2 * (i / 2)) == 0 ? pair.xy : pair.zw;
}

float povMapValue(int i)
{
    return povMapValueTransmitOf(i).x;
}

void povMapEntry(int i, out vec3 rgb, out vec2 ft)
{
    rgb = povMapColor[i].rgb;
    ft = vec2(povMapColor[i].a, povMapValueTransmitOf(i).y);
}

#ifdef POV_PIGMENT_MAP
// A pigment map's entries i0 and i1 at this pattern's point p, weighted w0 and w1, summed; or
// every entry weighted by its value (average). The generated dispatcher of MaterialLibrary's
// pigment-map code, which holds each entry's pattern once.
void povPigmentMapBlend(int i0, float w0, int i1, float w1, vec3 p, out vec3 rgb, out vec2 ft);
void povPigmentMapAverage(vec3 p, out vec3 rgb, out vec2 ft);
#endif

// Which entries POV-Ray's map blends at v: the entries in the order written, the first whose
// value is not below v (i1) and the one before (i0) weighted w; below the first or at and
// above the last, that entry alone (w = 1).
void povMapBlend(float v, out int i0, out int i1, out float w)
{
    int last = int(povMapCount) - 1;
    i0 = last;
    i1 = last;
    w = 1.0;
    if (v >= povMapValue(last))
        return;
    int i = 0;
    for (int k = 0; k < POV_MAP_ENTRIES; ++k)
    {
        if (k >= last || v <= povMapValue(k))
            break;
        i = k + 1;
    }
    i1 = i;
    if (i == 0 || v == povMapValue(i))
    {
        i0 = i;
        return;
    }
    i0 = i - 1;
    w = (povMapValue(i) - v) / (povMapValue(i) - povMapValue(i - 1));
}

// The colour or pigment map at v, blended linearly in all five channels.
void povColorMap(float v, vec3 p, out vec3 rgb, out vec2 ft)
{
    int i0;
    int i1;
    float w;
    povMapBlend(v, i0, i1, w);
#ifdef POV_PIGMENT_MAP
    povPigmentMapBlend(i0, w, i1, 1.0 - w, p, rgb, ft);
#else
    vec3 rgb0;
    vec2 ft0;
    povMapEntry(i0, rgb0, ft0);
    povMapEntry(i1, rgb, ft);
    rgb = rgb0 * w + rgb * (1.0 - w);
    ft = ft0 * w + ft * (1.0 - w);
#endif
}

// The pigment at pattern-space point p: colour and (filter, transmit). A pigment map's entries
// lie in this pattern's space and are evaluated at the point it reads, after its warps.
void povPatternPigmentAt(vec3 p, out vec3 rgb, out vec2 ft)
{
    vec3 w = povPatternWarp(p);
#if defined(POV_PATTERN_IMAGE)
    povImagePigment(w, rgb, ft);
#elif defined(POV_PATTERN_AVERAGE) && defined(POV_PIGMENT_MAP)
    povPigmentMapAverage(w, rgb, ft);
#elif defined(POV_PATTERN_CHECKER) || defined(POV_PATTERN_HEXAGON) || defined(POV_PATTERN_BRICK)
    int i = int(povPatternValue(w) + 0.5);
#ifdef POV_PIGMENT_MAP
    povPigmentMapBlend(i, 1.0, i, 0.0, w, rgb, ft);
#else
    povMapEntry(i, rgb, ft);
#endif
#else
    povColorMap(povMapInput(povPatternValue(w)), w, rgb, ft);
#endif
}

// What `function { pattern { P } }` gives at pattern-space point p: what the colour map reads
// (a list pattern: the entry's index).
float povPatternFunctionValue(vec3 p)
{
#if defined(POV_PATTERN_CHECKER) || defined(POV_PATTERN_HEXAGON) || defined(POV_PATTERN_BRICK)
    return floor(povPatternRaw(p) + 0.5);
#else
    return povMapInput(povPatternRaw(p));
#endif
}

// A sky layer or a pigment map's entry is evaluated only at the points it is given.
#ifndef POV_NO_VARYING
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
