// SPDX-License-Identifier: MIT
#pragma once

// The one place where POV-Ray's maths conventions meet GLM's (shared/docs/pov-model.md §6).
//
// POV-Ray uses row vectors (p' = p·M) and applies transforms in the order they are written.
// GLM uses column vectors (p' = M·p), so each later transform multiplies on the *left*:
// `translate A rotate B` is rotation(B) * translation(A). The numbers inside each matrix are the
// usual right-handed formulas; POV-Ray's left-handedness is only a matter of the camera.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace osgPov::scene
{

/// `v` as POV-Ray keeps it in a 32-bit float field (frequency, phase, colour-map values,
/// mortar, turbulence's lambda and omega): rounding the same way makes values agree with
/// povray's to the last digit. Through a volatile: GCC 12's SLP vectoriser at -O2/-O3 folds
/// the plain double → float → double round trip away (it did in tests/scene/NoiseTest.cpp).
inline double asStoredFloat(double v)
{
    volatile float stored = static_cast<float>(v);
    return static_cast<double>(stored);
}

/// C's (int) conversion as POV-Ray's x86 builds do it, without C++'s undefined behaviour:
/// truncation, and INT_MIN for NaN and values out of range (f_noise3d(1e300, 0, 0) meets it).
/// The angle of (x, z) from +x towards +z as a share of a turn, in [0, 1): what POV-Ray's
/// image maps and mapping warps take as their longitude. (x, z) must not be (0, 0).
inline double turnAroundY(double x, double z)
{
    const double theta = std::acos(std::clamp(x / std::sqrt(x * x + z * z), -1.0, 1.0));
    return (z < 0.0 ? 2.0 * 3.14159265358979323846 - theta : theta) /
           (2.0 * 3.14159265358979323846);
}

inline int x86Int(double v)
{
    return v > -2147483649.0 && v < 2147483648.0 ? static_cast<int>(v) : -2147483647 - 1;
}

/// Where f changes sign between a and b (f(a) < 0 is `negativeAtA`, f(b) the other way), by 60
/// bisections: to the last bits of the interval.
template <class F> double bisectSignChange(const F& f, double a, double b, bool negativeAtA)
{
    for (int k = 0; k < 60; ++k)
    {
        const double mid = 0.5 * (a + b);
        ((f(mid) < 0.0) == negativeAtA ? a : b) = mid;
    }
    return 0.5 * (a + b);
}

/// Where the line o + t·d lies inside the box lo..hi (slabs): from t0 to t1, false when it
/// misses (t0 > t1, or parallel to a face and outside it). `n0`/`n1`, when given, get the
/// outward normals of the faces entered and left.
inline bool rayBoxSpan(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo,
                       const glm::dvec3& hi, double& t0, double& t1, glm::dvec3* n0 = nullptr,
                       glm::dvec3* n1 = nullptr)
{
    t0 = -HUGE_VAL;
    t1 = HUGE_VAL;
    for (int i = 0; i < 3; ++i)
    {
        if (d[i] == 0.0)
        {
            if (o[i] < lo[i] || o[i] > hi[i])
            {
                return false;
            }
            continue;
        }
        double a = (lo[i] - o[i]) / d[i];
        double b = (hi[i] - o[i]) / d[i];
        if (a > b)
        {
            std::swap(a, b);
        }
        const double side = d[i] > 0.0 ? -1.0 : 1.0; // the normal of the face entered
        if (a > t0)
        {
            t0 = a;
            if (n0)
            {
                *n0 = glm::dvec3(0.0);
                (*n0)[i] = side;
            }
        }
        if (b < t1)
        {
            t1 = b;
            if (n1)
            {
                *n1 = glm::dvec3(0.0);
                (*n1)[i] = -side;
            }
        }
    }
    return t0 <= t1;
}

/// An affine object-to-world transform with its inverse, kept together so normals and
/// patterns never invert at use time.
struct Transform
{
    glm::dmat4 matrix{1.0};
    glm::dmat4 inverse{1.0};

    /// Applies `later` after this transform (POV-Ray's reading order).
    void append(const Transform& later);
    bool isIdentity() const;
    /// The inverse transform (its two matrices swapped).
    Transform inverted() const { return {inverse, matrix}; }

    glm::dvec3 point(const glm::dvec3& p) const;
    glm::dvec3 direction(const glm::dvec3& d) const;
    /// Transforms a surface normal with the inverse transpose; the result is not normalised.
    glm::dvec3 normal(const glm::dvec3& n) const;
};

/// `translate <v>`
Transform translation(const glm::dvec3& v);
/// `scale <v>`: POV-Ray replaces a zero component by 1 (the parser warns).
Transform scaling(const glm::dvec3& v);
/// `rotate <ax, ay, az>` in degrees: about x, then y, then z.
Transform rotation(const glm::dvec3& degrees);
/// `matrix <a,b,c, d,e,f, g,h,i, j,k,l>`: rows of POV-Ray's row-vector matrix, translation last.
/// Returns false in `invertible` when the 3×3 part is singular (the inverse is then identity).
Transform povMatrix(const std::array<double, 12>& m, bool* invertible = nullptr);

} // namespace osgPov::scene
