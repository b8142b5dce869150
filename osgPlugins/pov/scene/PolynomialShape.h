// SPDX-License-Identifier: MIT
#pragma once

// The algebra of POV-Ray's polynomial shapes (scene::Polynomial): which coefficient belongs to
// which term, the value and gradient at a point, and the polynomial along a ray; and the
// superellipsoid's implicit function.

#include "Object.h"

#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace osgPov::scene
{

/// The number of terms x^i·y^j·z^k with i + j + k <= order: (n + 1)(n + 2)(n + 3) / 6.
int polynomialTermCount(int order);

/// The exponents {i, j, k} of each coefficient, in POV-Ray's order: i from `order` down to 0,
/// then j from order − i down to 0, then k from order − i − j down to 0. For order 2 that is
/// x², xy, xz, x, y², yz, y, z², z, 1 (POV-Ray's manual lists it so for poly 2).
std::vector<std::array<int, 3>> polynomialTerms(int order);

/// The coefficient slot of x^i·y^j·z^k in that order; -1 when i + j + k > order or a power
/// is negative.
int polynomialTermIndex(int order, int i, int j, int k);

/// The highest order POV-Ray 3.7 accepts (its manual: poly and polynomial up to 35).
constexpr int maxPolynomialOrder = 35;

/// The polynomial's value at p (object coordinates).
double evaluate(const Polynomial& polynomial, const glm::dvec3& p);

/// Its gradient at p: the outward normal's direction where the value is 0.
glm::dvec3 gradient(const Polynomial& polynomial, const glm::dvec3& p);

/// The polynomial along the ray origin + t·direction as coefficients of t, lowest power
/// first (order + 1 of them), expanded exactly rather than fitted.
std::vector<double> alongRay(const Polynomial& polynomial, const glm::dvec3& origin,
                             const glm::dvec3& direction);

/// A superellipsoid's implicit function, (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) − 1:
/// negative inside.
double evaluate(const Superellipsoid& shape, const glm::dvec3& p);

/// A blob's threshold less its field: negative inside, as the other implicit functions.
double evaluate(const Blob& blob, const glm::dvec3& p);

/// Its gradient (the field's, negated: outwards).
glm::dvec3 gradient(const Blob& blob, const glm::dvec3& p);

/// The box that holds every component of positive strength, in the blob's coordinates;
/// false when there is none (no surface). `asPovRay`: POV-Ray's box (min_extent), which bounds
/// a transformed sphere component by a sphere of its radius times the transform's largest
/// scale; otherwise the tight box of each transformed component.
bool blobBounds(const Blob& blob, glm::dvec3& lo, glm::dvec3& hi, bool asPovRay = false);

/// A polygon's plane and loops: its unit normal (from the first loop's turn, as POV-Ray
/// orients it), two axes spanning it and its loops in those axes' coordinates.
struct PolygonPlane
{
    glm::dvec3 origin{0.0};
    glm::dvec3 u{1.0, 0.0, 0.0};
    glm::dvec3 v{0.0, 1.0, 0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0};
    std::vector<std::vector<glm::dvec2>> loops;
    /// The last loop had to be closed (POV-Ray warns so).
    bool closedByUs = false;
};

/// False when the points span no plane (fewer than three, or all on a line).
bool polygonPlane(const Polygon& polygon, PolygonPlane& plane);

} // namespace osgPov::scene
