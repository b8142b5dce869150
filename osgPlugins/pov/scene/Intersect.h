// SPDX-License-Identifier: MIT
#pragma once

// Geometry queries on scene objects, as the SDL's trace(), inside(), min_extent() and
// max_extent() answer them in POV-Ray 3.7: its normals, its inside rules and its bounding boxes
// (tests/scene/IntersectTest.cpp holds the values POV-Ray printed).

#include "Ray.h"
#include "Object.h"

#include <glm/vec3.hpp>

#include <cmath>
#include <optional>

namespace osgPov::scene
{

/// Where a ray meets a surface.
struct Hit
{
    /// Distance from the ray's origin along its normalised direction.
    double distance = 0.0;
    glm::dvec3 point{0.0};
    /// Unit length, in world space, pointing as POV-Ray's: out of a solid, along a plane's,
    /// disc's or triangle's own normal whichever side is hit, reversed on an inverted solid
    /// and on the surface a difference cuts with a subtracted one (triangles never reverse).
    glm::dvec3 normal{0.0};
};

/// An axis-aligned box, min to max.
struct Bounds
{
    glm::dvec3 min{0.0};
    glm::dvec3 max{0.0};
};

/// POV-Ray's bounds of an infinite object: ±1e10 on every axis.
constexpr double infiniteBound = 1e10;

/// Whether an axis of a box is bounded: within half of infiniteBound (what a transformed
/// infinite box keeps is beyond it).
inline bool isFiniteAxis(const Bounds& b, int axis)
{
    const double limit = 0.5 * infiniteBound;
    return std::abs(b.min[axis]) < limit && std::abs(b.max[axis]) < limit;
}

inline bool isFinite(const Bounds& b)
{
    return isFiniteAxis(b, 0) && isFiniteAxis(b, 1) && isFiniteAxis(b, 2);
}

/// The first part of `object` (itself or a CSG descendant) the queries below cannot answer
/// for: an UnrenderedShape (a light_source aside: POV-Ray's queries pass through those), or
/// an object that keeps a `clipped_by` they do not apply. Null when there is none; the queries
/// treat such a part as empty, so check this first and report.
/// The query asked: worldBounds() answers for more shapes (text), inside() for more than
/// intersect() (lathe, prism and sor).
enum class Query
{
    Trace,
    Inside,
    Bounds,
};
const Object* unsupportedPart(const Object& object, Query query = Query::Trace);

/// The first part of `object` POV-Ray's inside() refuses ("solid object expected"): a
/// triangle, smooth_triangle or light_source, which has no inside. Null when there is none.
const Object* patchPart(const Object& object);

/// True for a triangle POV-Ray drops ("Degenerate triangle. Please remove."): one without
/// area, or a smooth_triangle whose normals do not all lie on the same side of it. Such a
/// triangle is never hit (nor is a smooth one whose transform turns its normals apart); it is
/// unbounded without area, else bounded by its points as written, untransformed.
bool isDegenerate(const Triangle& triangle);

/// The nearest surface along `ray` farther than a small tolerance from its origin; nullopt
/// when the ray misses (or its direction is zero).
std::optional<Hit> intersect(const Object& object, const Ray& ray);

/// What a CSG keeps of its children's surfaces once the inversions above it are pushed down
/// to its children, as POV-Ray does: an inverted union becomes an intersection of inverted
/// children, an inverted intersection a merge of them, and a difference is an intersection
/// with the subtracted children inverted. For solids these are the usual De Morgan rules; they
/// differ for triangles, which `inverse` leaves as they are.
struct CsgRule
{
    enum class Keep
    {
        All,           ///< union
        OutsideOthers, ///< merge: surfaces not inside any other child
        InsideOthers   ///< intersection: surfaces inside all other children
    };
    Keep keep = Keep::All;
    bool flipFirst = false; ///< child 0 is inverted
    bool flipRest = false;  ///< the other children are inverted
};

/// The rule for a CSG of `kind`, inverted `inverted` times over (once or not).
CsgRule csgRuleFor(CsgKind kind, bool inverted);

/// inside(), with `object` inverted once more when `flip` (by a CSG above it).
bool insideInverted(const Object& object, const glm::dvec3& point, bool flip);

/// POV-Ray's inside test: sphere, box, cylinder, cone (open ones too: POV-Ray counts them
/// solid) and torus are solids; a plane's or disc's inside is the side its normal points away
/// from; a triangle has none, inverted or not; CSG combines its children; `inverse` negates.
bool inside(const Object& object, const glm::dvec3& point);

/// Inside every one of `object`'s clipped_by objects (true when it has none), `p` in the
/// object's own coordinates: clipped_by's test.
bool insideClip(const Object& object, const glm::dvec3& p);

/// The box min_extent() and max_extent() report: POV-Ray's bounding box of the object, with
/// its rules (an oblique cylinder's box is the transformed box of its canonical form, a CSG
/// box is transformed as a box, a CSG intersection clips at axis-aligned planes, an infinite
/// or too large box becomes ±infiniteBound) and its single precision storage.
/// POV-Ray re-boxes a CSG after every transform step and keeps a sphere round until its first
/// non-uniform scale; with one matrix per object, a CSG rotated twice or a sphere rotated
/// before a non-uniform scale gets a tighter box here than POV-Ray reports.
Bounds worldBounds(const Object& object);

} // namespace osgPov::scene
