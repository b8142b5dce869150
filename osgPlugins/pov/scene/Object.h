// SPDX-License-Identifier: MIT
#pragma once

#include "Function.h"
#include "GenericItem.h"
#include "HeightGrid.h"
#include "Math.h"
#include "Mesh.h"
#include "SourceManager.h"
#include "Spline2.h"
#include "Texture.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace osgPov::scene
{

struct Object;

/// `sphere { <center>, radius }`
struct Sphere
{
    glm::dvec3 center{0.0};
    double radius = 1.0;
};

/// `box { <corner1>, <corner2> }`: corners in any order.
struct Box
{
    glm::dvec3 corner1{0.0};
    glm::dvec3 corner2{1.0};
};

/// `plane { <n>, d }`: the points p with p·n/|n| = d, i.e. d is measured along the unit normal
/// (POV-Ray renders `plane { <0, 2, 0>, 1 }` exactly as `plane { y, 1 }`). Stored with the
/// normal made unit length, so p·normal = distance.
struct Plane
{
    glm::dvec3 normal{0.0, 1.0, 0.0};
    double distance = 0.0;
};

/// `cylinder { <base>, <cap>, radius [open] }`: `open` drops the two end discs.
struct Cylinder
{
    glm::dvec3 base{0.0};
    glm::dvec3 cap{0.0, 1.0, 0.0};
    double radius = 1.0;
    bool open = false;
};

/// `cone { <base>, base_radius, <cap>, cap_radius [open] }`: either radius may be 0.
struct Cone
{
    glm::dvec3 base{0.0};
    double baseRadius = 1.0;
    glm::dvec3 cap{0.0, 1.0, 0.0};
    double capRadius = 0.0;
    bool open = false;
};

/// `torus { major, minor }`: around the y axis, its centre circle in the x-z plane.
struct Torus
{
    double major = 1.0;
    double minor = 0.25;
};

/// `ovus { bottom_radius, top_radius }`: an egg about y. The bottom sphere is centred at the
/// origin, the top one at <0, bottom_radius, 0>; a surface turned from a circle of twice the
/// larger radius joins them, touching both (scene/Ovus.h has its profile). The parser gives a
/// sphere for a top radius of twice the bottom one or more, as POV-Ray does.
struct Ovus
{
    double bottomRadius = 1.0;
    double topRadius = 0.5;
};

/// `disc { <center>, <normal>, radius [, hole_radius] }`: an infinitely thin annulus.
struct Disc
{
    glm::dvec3 center{0.0};
    glm::dvec3 normal{0.0, 1.0, 0.0}; // unit length
    double radius = 1.0;
    double holeRadius = 0.0;
};

/// `triangle { p0, p1, p2 }` and `smooth_triangle { p0, n0, p1, n1, p2, n2 }`: a triangle
/// has no normals of its own (`smooth` false), a smooth one interpolates the three given.
struct Triangle
{
    std::array<glm::dvec3, 3> points{};
    std::array<glm::dvec3, 3> normals{}; // unit length; meaningful only when `smooth`
    bool smooth = false;
};

/// `text { ttf "font.ttf" "string" thickness, <offset> }`: the glyphs' outlines in the x-y
/// plane, one unit to the font's em, the baseline on y = 0, extruded from z = 0 to z = thickness;
/// each glyph starts where the previous one's advance ends, moved by `offset`.
struct Text
{
    std::string font;     // as written
    std::string fontPath; // where the parser found it
    std::string string;
    double thickness = 1.0;
    glm::dvec3 offset{0.0};
};

/// `poly { N, <c...> }` and its other spellings: `quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }`
/// (order 2), `cubic { <20 c> }`, `quartic { <35 c> }` and `polynomial { N, xyz(i,j,k): c ... }`.
/// The surface where the sum of c·x^i·y^j·z^k is 0; the inside is where it is negative. It is
/// infinite unless the polynomial bounds it: `clipped_by` and `bounded_by` say where to draw it.
struct Polynomial
{
    int order = 2;
    /// One per term x^i·y^j·z^k with i + j + k <= order, in POV-Ray's order (PolynomialShape.h).
    std::vector<double> coefficients;
    /// The word that wrote it: "quadric", "cubic", "quartic", "poly" or "polynomial".
    std::string keyword = "poly";
};

/// `superellipsoid { <e, n> }`: (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1, inside the
/// box from −1 to 1; e shapes the x-y sections, n the profile along z.
struct Superellipsoid
{
    double e = 1.0;
    double n = 1.0;
};

/// `blob { threshold T  sphere {...} cylinder {...} component S, R, <C> ... }`: the surface
/// where the summed field of the components equals the threshold, inside where it is above.
/// A component of radius R and strength S adds S·(1 − (r/R)²)² at distance r < R from its
/// centre (a sphere) or from its segment (a cylinder, rounded at both ends).
struct Blob
{
    struct Component
    {
        bool cylinder = false;
        glm::dvec3 a{0.0}; // the centre, or the cylinder's first end
        glm::dvec3 b{0.0}; // the cylinder's other end
        double radius = 1.0;
        double strength = 1.0;
        /// The component's own transforms: its space → the blob's.
        Transform transform;
        /// It wears a texture of its own (POV-Ray blends those by the field; not drawn yet).
        bool textured = false;
    };
    double threshold = 1.0;
    std::vector<Component> components;
};

/// `lathe { [linear_spline | quadratic_spline | cubic_spline | bezier_spline] N, <r, y> ... }`:
/// the spline of (radius, height) points turned about the y axis, open at its ends.
struct Lathe
{
    SplineType spline = SplineType::Linear;
    std::vector<glm::dvec2> points;
};

/// `prism { [linear_sweep | conic_sweep] [SPLINE] h1, h2, N, <x, z> ... [open] }`: the closed
/// curves of the spline points in the x-z plane, filled by the even-odd rule, swept along y
/// from h1 to h2 (conic: scaled by y, from an apex at the origin). `open` drops the two faces.
struct Prism
{
    SplineType spline = SplineType::Linear;
    bool conic = false;
    double height1 = 0.0;
    double height2 = 1.0;
    std::vector<glm::dvec2> points;
    bool open = false;
};

/// `sor { N, <r, y> ... [open] }`: a surface of revolution about y whose squared radius is a
/// cubic of the height between each two points (scene/Spline2.h), closed by discs at its base
/// and cap unless `open`.
struct Sor
{
    std::vector<glm::dvec2> points;
    bool open = false;
};

/// `polygon { N, <p> ... }`: flat loops, each closed where a point repeats the loop's first
/// (POV-Ray closes an open last loop), filled by the even-odd rule in the plane of the points
/// (Newell's normal through their centroid). A surface with no inside.
struct Polygon
{
    std::vector<glm::dvec3> points;
};

/// The space a function-defined shape is kept in (`contained_by { box {...} | sphere {...} }`):
/// a box lo..hi or, when `sphere`, the ball of `center` and `radius`.
struct Container
{
    bool sphere = false;
    glm::dvec3 lo{-1.0};
    glm::dvec3 hi{1.0};
    glm::dvec3 center{0.0};
    double radius = 1.0;

    /// Inside or on its surface.
    bool contains(const glm::dvec3& p) const;
};

/// `isosurface { function { F } [contained_by { box | sphere }] [threshold T] [open] ... }`:
/// the surface where F(x, y, z) = T within its container, inside where F < T. Closed by the
/// container's surface where F < T meets it, unless `open`.
struct Isosurface
{
    std::shared_ptr<const FunctionCode> function;
    double threshold = 0.0;
    Container container;
    bool open = false;
    /// POV-Ray's ray search: what it expects of the function's slope, the distance it finds
    /// roots to, and how many surfaces a ray meets at most (`all_intersections`: every one).
    double maxGradient = 1.1;
    double accuracy = 0.001;
    int maxTrace = 1;
    bool allIntersections = false;
    /// Why `function` is null: what of it cannot be compiled yet (the builder warns).
    std::string unsupported;
};

/// `parametric { function { X }, function { Y }, function { Z } <u1, v1>, <u2, v2>
/// [contained_by {...}] [max_gradient G] [accuracy A] [precompute D x, y, z] }`: the surface
/// of the points (X, Y, Z)(u, v) for u in u1..u2 and v in v1..v2, as much of it as lies in
/// its container (a box from −1 to 1 unless given; povray clips to it).
struct Parametric
{
    std::array<std::shared_ptr<const FunctionCode>, 3> functions;
    glm::dvec2 uvMin{0.0};
    glm::dvec2 uvMax{1.0};
    Container container;
    /// POV-Ray's subdivision search (the mesh does not need them).
    double maxGradient = 1.0;
    double accuracy = 0.001;
    /// Why a function is null: what of it cannot be compiled yet (the builder warns).
    std::string unsupported;

    /// The point at (u, v); all three functions must be there.
    glm::dvec3 at(double u, double v) const;
};

/// The splines a sphere sweep follows.
enum class SweepSpline
{
    Linear,     ///< straight from each sphere to the next
    BSpline,    ///< a uniform cubic B-spline: near the spheres, through none of them
    CubicSpline ///< Catmull-Rom: through every sphere but the first and the last
};

/// `sphere_sweep { linear_spline | b_spline | cubic_spline N, <c>, r, ... [tolerance T] }`: the
/// union of all the spheres whose centre and radius follow the spline of the N given ones
/// (scene/SphereSweep.h has its segments).
struct SphereSweep
{
    SweepSpline spline = SweepSpline::Linear;
    std::vector<glm::dvec4> spheres; ///< each centre in x, y, z, its radius in w
    double tolerance = 1e-6;         ///< POV-Ray's depth tolerance for its rays
};

/// `height_field { png "file" | function W, H { F } [smooth] [water_level L] }`: a grid of
/// heights over the unit square of x and z, y the height (sample / 65536), each cell two
/// triangles as POV-Ray cuts it; below the water level nothing is drawn.
struct HeightField
{
    /// The samples, shared between copies (a declared height field drawn many times).
    std::shared_ptr<const HeightGrid> grid;
    bool smooth = false;
    double waterLevel = 0.0; ///< in y units (0 .. 1)
    /// Why `grid` is null: an image kind not read yet, a function not compiled yet.
    std::string unsupported;
};

/// The iterated map of a julia_fractal: z² or z³ (both algebras), 1/z or a complex function
/// applied in hypercomplex algebra (POV-Ray's order; pwr takes `exponent`).
enum class JuliaFunction
{
    Sqr,
    Cube,
    Reciprocal,
    Exp,
    Ln,
    Sin,
    Asin,
    Cos,
    Acos,
    Tan,
    Atan,
    Sinh,
    Asinh,
    Cosh,
    Acosh,
    Tanh,
    Atanh,
    Pwr
};

/// `julia_fractal { <c> [quaternion | hypercomplex] [FUNCTION] [max_iteration N] [precision P]
/// [slice <n>, d] }`: the 3D slice n·(x, y, z, w) = d of the 4D points whose orbit z → f(z) + c
/// stays within the bailout for N iterations (scene/JuliaFractal.h has the maths).
struct JuliaFractal
{
    glm::dvec4 parameter{1.0, 0.0, 0.0, 0.0};
    bool hypercomplex = false;
    JuliaFunction function = JuliaFunction::Sqr;
    glm::dvec2 exponent{0.0}; ///< pwr(X, Y)
    int maxIteration = 20;
    /// POV-Ray's ray-marching step, 1 / `precision` (at least 1).
    double step = 1.0 / 20.0;
    glm::dvec4 slice{0.0, 0.0, 0.0, 1.0}; ///< unit length, t component non-zero
    double sliceDistance = 0.0;
};

/// The four CSG operations. Union is a group; merge a union without the inner surfaces;
/// intersection keeps what lies inside every child; difference the first child less the rest.
enum class CsgKind
{
    Union,
    Merge,
    Intersection,
    Difference
};

/// `union | merge | intersection | difference { OBJECT... modifiers }`. The children are
/// immutable and shared: `object { Declared }` copies a pointer, and the builder draws shared
/// children from one geometry.
struct Csg
{
    CsgKind kind = CsgKind::Union;
    std::shared_ptr<const std::vector<Object>> children;
};

/// A shape without a typed form yet (text, isosurface, lathe, ...), kept as written so the
/// builder can say "not rendered yet" and the writer can still export it.
struct UnrenderedShape
{
    GenericItemRef item;
};

/// The closed set of shapes: std::visit makes every layer handle each one.
using Shape =
    std::variant<Sphere, Box, Plane, Cylinder, Cone, Torus, Disc, Triangle, Text, Csg, Mesh,
                 Polynomial, Superellipsoid, Blob, Lathe, Prism, Sor, Polygon, Isosurface,
                 HeightField, JuliaFractal, Parametric, SphereSweep, Ovus, UnrenderedShape>;

/// The objects of a `clipped_by {}` or `bounded_by {}`: shared, as CSG children are.
using ObjectList = std::shared_ptr<const std::vector<Object>>;

/// A finite or infinite object with its texture and transform, in POV-Ray's coordinates.
struct Object
{
    Shape shape;
    Texture texture;
    /// `interior_texture { ... }`: what the surface wears where a ray meets it from inside
    /// (its raw normal facing away from the ray); null: `texture` on both sides.
    std::shared_ptr<const Texture> interiorTexture;
    /// Object space → world space, in the order the modifiers were written.
    Transform transform;
    /// A pigment, finish or texture was written on this object: inside CSG, a child without one
    /// takes its parent's texture, as in POV-Ray.
    bool textured = false;
    /// `uv_mapping` (before any texture): the textures put on it read its uv coordinates.
    bool uvMapping = false;
    bool noShadow = false;
    bool noImage = false;
    bool noReflection = false;
    bool doubleIlluminate = false;
    /// `hollow`: a camera inside a solid that is not hollow sees no fog (POV-Ray's rule).
    bool hollow = false;
    /// `inverse`: inside and outside swap (it matters to CSG only).
    bool inverse = false;
    /// `clipped_by { A B ... }`: only the part of the surface inside all of them is kept, left
    /// open where they cut it. In this object's own coordinates: the transforms written before
    /// clipped_by do not move them, those after do (as in POV-Ray). Null when there is none.
    ObjectList clippedBy;
    /// `bounded_by { A B ... }`: POV-Ray's manual bounds, in the same coordinates. They only
    /// speed POV-Ray up, except that they say where to draw an infinite polynomial.
    ObjectList boundedBy;
    /// The modifiers with no typed form yet (interior, normal, photons ...), in order; null when
    /// there are none.
    GenericItemRef unrendered;
    SourceLoc loc;
};

/// The keyword that writes the shape: "sphere", "union", ... (the item's own for unrendered).
const char* shapeKeyword(const Shape& shape);

} // namespace osgPov::scene
