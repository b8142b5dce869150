#version 130
// osgPovMaterial normal patterns: POV-Ray 3.7's perturbation of the shading normal
// (docs/noise-patterns.md §4). The normal is taken into the normal pattern's space, tilted
// there, and brought back: bumps, dents, wrinkles, ripples and waves by their own vector
// formulas, every other pattern by the slope of its value at four points `accuracy` apart.
// The pattern code is pov_normal_pattern.frag, the POVN_ copy of pov_pattern.frag.
#pragma import_defines(POV_NORMAL, POVN_PATTERN_BUMPS, POVN_PATTERN_DENTS, POVN_PATTERN_WRINKLES, POVN_PATTERN_RIPPLES, POVN_PATTERN_WAVES, POVN_PATTERN_QUILTED, POVN_PATTERN_IMAGE, POVN_SLOPE_MAP)

#ifdef POV_NORMAL
uniform mat4 osg_ViewMatrix;
// The geometry's coordinates → the normal's pattern space, and its inverse transpose (3×3)
// for normals.
uniform mat4 povNPatternMatrix;
uniform mat3 povNormalToPattern;
// (amount, accuracy)
uniform vec2 povNormalAmount;
varying vec4 povNPatternPosition;
varying vec3 povLocalNormal;

vec3 povNPatternWarp(vec3 p);
float povNPatternValue(vec3 p);
float povNMapInput(float raw);
#if defined(POVN_PATTERN_BUMPS) || defined(POVN_PATTERN_DENTS) || defined(POVN_PATTERN_WRINKLES)
float povNNoise(vec3 p);
vec3 povNDNoise(vec3 p);
#endif

#ifdef POVN_PATTERN_QUILTED
vec3 povNQuiltedOffset(vec3 p); // the POVN_ copy of pov_pattern.frag's
#endif

#ifdef POVN_SLOPE_MAP
// The slope map rides in the copy's colour map (MaterialLibrary): each entry's value, and its
// height and slope as red and green.
void povNMapBlend(float v, out int i0, out int i1, out float w);
void povNMapEntry(int i, out vec3 rgb, out vec2 ft);

// A sampled value through the slope map, as POV-Ray's: below the first entry or at and above
// the last, that entry's height; between two, the Hermite cubic through their heights with
// their slopes, in the share t of the way from one to the next.
float povSlopeMapped(float v)
{
    int i0;
    int i1;
    float w;
    povNMapBlend(v, i0, i1, w);
    vec3 a;
    vec3 b;
    vec2 unused;
    povNMapEntry(i0, a, unused);
    povNMapEntry(i1, b, unused);
    if (i0 == i1)
        return b.x;
    float t = 1.0 - w;
    float t2 = t * t;
    return t2 * t * (a.y + b.y + 2.0 * (a.x - b.x)) - t2 * (2.0 * a.y + b.y + 3.0 * (a.x - b.x)) +
           t * a.y + a.x;
}
#endif

#if defined(POVN_PATTERN_RIPPLES) || defined(POVN_PATTERN_WAVES)
vec3 povNWavesTilt(vec3 p); // the POVN_ copy of pov_pattern.frag's
#endif

#ifdef POVN_PATTERN_IMAGE
// The POVN_ copy of pov_pattern.frag's image lookup.
uniform vec4 povNImageSizeFT;
uniform vec4 povNImageParams; // w: 1 the texels hold palette indices
bool povNImagePixel(vec3 p, out vec2 xy);
vec4 povNImageColourAt(vec2 xy);

// The height at pixel coordinates xy: the colour's grey, or a palette picture's index
// (interpolated, then truncated as POV-Ray's int conversion does).
float povBumpHeight(vec2 xy)
{
    vec4 c = povNImageColourAt(xy);
    return abs(povNImageParams.w - 1.0) < 0.5 ? floor(c.r + 1e-4) : dot(c.rgb, vec3(0.297, 0.589, 0.114));
}

// POV-Ray's bump_map: heights amount · povBumpHeight at the point's pixel and one pixel to the left and
// right on the next row (wrapped around the image), the normal of the triangle through them,
// laid in the frame of the normal n (its y; n × y its x). Off a `once` image: n.
vec3 povBumpMapped(vec3 p, vec3 n)
{
    vec2 xy;
    if (!povNImagePixel(p, xy))
        return n;
    vec2 size = povNImageSizeFT.xy;
    float amount = povNormalAmount.x;
    vec2 left = xy + vec2(-1.0, 1.0);
    left -= size * floor(left / size);
    vec2 right = vec2(left.x + 2.0, left.y);
    right.x -= size.x * floor(right.x / size.x);
    vec3 p1 = vec3(0.0, amount * povBumpHeight(xy), 0.0);
    vec3 p2 = vec3(-1.0, amount * povBumpHeight(left), 1.0);
    vec3 p3 = vec3(1.0, amount * povBumpHeight(right), 1.0);
    vec3 bump = normalize(cross(p3 - p2, p1 - p2));
    vec3 up = n;
    vec3 across = cross(up, vec3(0.0, 1.0, 0.0));
    float len = length(across);
    if (len < 1e-6)
    {
        up = vec3(0.0, n.y > 0.0 ? 1.0 : -1.0, 0.0);
        across = vec3(1.0, 0.0, 0.0);
        len = 1.0;
    }
    across /= len;
    vec3 depth = normalize(cross(across, up));
    return across * bump.x + up * bump.y - depth * bump.z;
}
#endif

// The tilt of a unit pattern-space normal at pattern point p (already warped).
vec3 povNormalTilt(vec3 p)
{
    float amount = povNormalAmount.x;
#if defined(POVN_PATTERN_BUMPS)
    return amount * povNDNoise(p);
#elif defined(POVN_PATTERN_DENTS)
    float n = povNNoise(p);
    return amount * n * n * n * povNDNoise(p);
#elif defined(POVN_PATTERN_WRINKLES)
    vec3 sum = vec3(0.0);
    float scale = 1.0;
    for (int i = 0; i < 10; ++i)
    {
        sum += abs(povNDNoise(scale * p)) / scale;
        scale *= 2.0;
    }
    return amount * sum;
#elif defined(POVN_PATTERN_QUILTED)
    // POV-Ray's own normal for quilted: the shaped offset itself, not a slope.
    return amount * povNQuiltedOffset(p);
#elif defined(POVN_PATTERN_RIPPLES) || defined(POVN_PATTERN_WAVES)
    return amount * povNWavesTilt(p);
#else
    // Any other pattern: its value at the corners of a tetrahedron around p; the constant part
    // cancels, what is left is the slope, scaled to be independent of the accuracy.
    const vec3 corners[4] = vec3[4](vec3(0.942809041, -0.333333333, 0.0),
                                    vec3(-0.471404521, -0.333333333, 0.816496581),
                                    vec3(-0.471404521, -0.333333333, -0.816496581),
                                    vec3(0.0, 1.0, 0.0));
    // POV-Ray's result hardly depends on the accuracy (the 0.02 / accuracy factor cancels the
    // sample spacing), but a float cannot tell points closer than its precision apart: a tiny
    // accuracy is widened to what the pattern-space position can resolve.
    vec3 a = abs(p);
    float accuracy = max(povNormalAmount.y, 2e-5 * (1.0 + max(a.x, max(a.y, a.z))));
    float k = -5.0 * amount * (0.02 / accuracy);
    vec3 tilt = vec3(0.0);
    for (int i = 0; i < 4; ++i)
    {
        float v = povNMapInput(povNPatternValue(p + accuracy * corners[i]));
#ifdef POVN_SLOPE_MAP
        v = povSlopeMapped(v);
#endif
        tilt += k * v * corners[i];
    }
    return tilt;
#endif
}

// The perturbed world-space shading normal at a point (in the normal pattern's space,
// homogeneous) whose geometry's normal is `localNormal`: turned to face the ray where `back`,
// then tilted, as POV-Ray orders the two.
vec3 povPerturbedNormalAt(bool back, vec3 localNormal, vec4 patternPosition)
{
    vec3 n = normalize(povNormalToPattern * localNormal);
    if (back)
        n = -n;
    vec3 p = povNPatternWarp(patternPosition.xyz / patternPosition.w);
#ifdef POVN_PATTERN_IMAGE
    n = povBumpMapped(p, n);
#else
    n += povNormalTilt(p);
#endif
    // Pattern space → the geometry's (transpose of the point map) → world, as the vertex stage
    // takes normals to world space.
    vec3 local = transpose(mat3(povNPatternMatrix)) * n;
    return normalize((vec4(gl_NormalMatrix * local, 0.0) * osg_ViewMatrix).xyz);
}

// The same at this pixel of the surface.
vec3 povPerturbedNormal(bool back)
{
    return povPerturbedNormalAt(back, povLocalNormal, povNPatternPosition);
}
#else
void povNormalNone() {}
#endif
