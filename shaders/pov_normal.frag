#version 130
// osgPovMaterial normal patterns: POV-Ray 3.7's perturbation of the shading normal
// (docs/noise-patterns.md §4). The normal is taken into the normal pattern's space, tilted
// there (pov_normal_tilt.frag's povN copy, or a normal map's entries), and brought back. The
// pattern code is pov_normal_pattern.frag, the POVN_ copy of pov_pattern.frag.
#pragma import_defines(POV_NORMAL, POVN_NORMAL_MAP)

#ifdef POV_NORMAL
uniform mat4 osg_ViewMatrix;
// The geometry's coordinates → the normal's pattern space, and its inverse transpose (3×3)
// for normals.
uniform mat4 povNPatternMatrix;
uniform mat3 povNNormalToPattern;
varying vec4 povNPatternPosition;
varying vec3 povLocalNormal;

vec3 povNPatternWarp(vec3 p);
#ifdef POVN_NORMAL_MAP
// MaterialLibrary's normal map code: n (unit, in this pattern's space) tilted by the map's
// entries at the pattern's point p, blended as POV-Ray blends them.
vec3 povNNormalMapped(vec3 p, vec3 n);
#else
vec3 povNTiltedNormal(vec3 p, vec3 n); // pov_normal_tilt.frag's povN copy
#endif

// The perturbed world-space shading normal at a point (in the normal pattern's space,
// homogeneous) whose geometry's normal is `localNormal`: turned to face the ray where `back`,
// then tilted, as POV-Ray orders the two.
vec3 povPerturbedNormalAt(bool back, vec3 localNormal, vec4 patternPosition)
{
    vec3 n = normalize(povNNormalToPattern * localNormal);
    if (back)
        n = -n;
    vec3 p = povNPatternWarp(patternPosition.xyz / patternPosition.w);
#ifdef POVN_NORMAL_MAP
    n = povNNormalMapped(p, n);
#else
    n = povNTiltedNormal(p, n);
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
