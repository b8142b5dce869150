#version 130
// osgPovMaterial normal tilts: POV-Ray 3.7's perturbation of a normal by one normal pattern
// (docs/noise-patterns.md §4), in that pattern's space: bumps, dents, wrinkles, quilted,
// ripples and waves by their own vector formulas, a bump_map by its picture's heights, every
// other pattern by the slope of its value at four points `accuracy` apart.
//
// Written against a copy of the pattern code under the same prefix: MaterialLibrary renames
// both together ("pov" to "povN" for a material's normal, to "povN<i>" for its normal map's
// entry i; "POV_" defines likewise), as the pattern code itself is renamed.
#pragma import_defines(POV_PATTERN, POV_PATTERN_BUMPS, POV_PATTERN_DENTS, POV_PATTERN_WRINKLES, POV_PATTERN_RIPPLES, POV_PATTERN_WAVES, POV_PATTERN_QUILTED, POV_PATTERN_IMAGE, POV_SLOPE_MAP)

#ifdef POV_PATTERN
// (amount, accuracy)
uniform vec2 povTiltAmount;

float povPatternValue(vec3 p);
float povMapInput(float raw);
#if defined(POV_PATTERN_BUMPS) || defined(POV_PATTERN_DENTS) || defined(POV_PATTERN_WRINKLES)
float povNoise(vec3 p);
vec3 povDNoise(vec3 p);
#endif

#ifdef POV_PATTERN_QUILTED
vec3 povQuiltedOffset(vec3 p);
#endif

#ifdef POV_SLOPE_MAP
// The slope map rides in the copy's colour map (MaterialLibrary): each entry's value, and its
// height and slope as red and green.
void povMapBlend(float v, out int i0, out int i1, out float w);
void povMapEntry(int i, out vec3 rgb, out vec2 ft);

// A sampled value through the slope map, as POV-Ray's: below the first entry or at and above
// the last, that entry's height; between two, the Hermite cubic through their heights with
// their slopes, in the share t of the way from one to the next.
float povSlopeMapped(float v)
{
    int i0;
    int i1;
    float w;
    povMapBlend(v, i0, i1, w);
    vec3 a;
    vec3 b;
    vec2 unused;
    povMapEntry(i0, a, unused);
    povMapEntry(i1, b, unused);
    if (i0 == i1)
        return b.x;
    float t = 1.0 - w;
    float t2 = t * t;
    return t2 * t * (a.y + b.y + 2.0 * (a.x - b.x)) - t2 * (2.0 * a.y + b.y + 3.0 * (a.x - b.x)) +
           t * a.y + a.x;
}
#endif

#if defined(POV_PATTERN_RIPPLES) || defined(POV_PATTERN_WAVES)
vec3 povWavesTilt(vec3 p);
#endif

#ifdef POV_PATTERN_IMAGE
uniform vec4 povImageSizeFT;
uniform vec4 povImageParams; // w: 1 the texels hold palette indices
bool povImagePixel(vec3 p, out vec2 xy);
vec4 povImageColourAt(vec2 xy);

// The height at pixel coordinates xy: the colour's grey, or a palette picture's index
// (interpolated, then truncated as POV-Ray's int conversion does).
float povBumpHeight(vec2 xy)
{
    vec4 c = povImageColourAt(xy);
    return abs(povImageParams.w - 1.0) < 0.5 ? floor(c.r + 1e-4) : dot(c.rgb, vec3(0.297, 0.589, 0.114));
}

// POV-Ray's bump_map: heights amount · povBumpHeight at the point's pixel and one pixel to the left and
// right on the next row (wrapped around the image), the normal of the triangle through them,
// laid in the frame of the normal n (its y; n × y its x). Off a `once` image: n.
vec3 povBumpMapped(vec3 p, vec3 n)
{
    vec2 xy;
    if (!povImagePixel(p, xy))
        return n;
    vec2 size = povImageSizeFT.xy;
    float amount = povTiltAmount.x;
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
    float amount = povTiltAmount.x;
#if defined(POV_PATTERN_BUMPS)
    return amount * povDNoise(p);
#elif defined(POV_PATTERN_DENTS)
    float n = povNoise(p);
    return amount * n * n * n * povDNoise(p);
#elif defined(POV_PATTERN_WRINKLES)
    vec3 sum = vec3(0.0);
    float scale = 1.0;
    for (int i = 0; i < 10; ++i)
    {
        sum += abs(povDNoise(scale * p)) / scale;
        scale *= 2.0;
    }
    return amount * sum;
#elif defined(POV_PATTERN_QUILTED)
    // POV-Ray's own normal for quilted: the shaped offset itself, not a slope.
    return amount * povQuiltedOffset(p);
#elif defined(POV_PATTERN_RIPPLES) || defined(POV_PATTERN_WAVES)
    return amount * povWavesTilt(p);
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
    float accuracy = max(povTiltAmount.y, 2e-5 * (1.0 + max(a.x, max(a.y, a.z))));
    float k = -5.0 * amount * (0.02 / accuracy);
    vec3 tilt = vec3(0.0);
    for (int i = 0; i < 4; ++i)
    {
        float v = povMapInput(povPatternValue(p + accuracy * corners[i]));
#ifdef POV_SLOPE_MAP
        v = povSlopeMapped(v);
#endif
        tilt += k * v * corners[i];
    }
    return tilt;
#endif
}

// The unit pattern-space normal n tilted at the (warped) pattern point p: unnormalised, as
// POV-Ray's normal maps blend their entries' tilted normals.
vec3 povTiltedNormal(vec3 p, vec3 n)
{
#ifdef POV_PATTERN_IMAGE
    return povBumpMapped(p, n);
#else
    return n + povNormalTilt(p);
#endif
}
#else
void povTiltNone() {}
#endif
