// SPDX-License-Identifier: MIT
// The parameters of each typed shape, up to its modifiers (ParserObjects.cpp reads those).
#include "Parser.h"

#include "scene/BezierPatch.h"
#include "scene/ImageFile.h"
#include "scene/Math.h"
#include "scene/PolynomialShape.h"
#include "scene/SphereSweep.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace osgPov::sdl
{

/// SHAPE '{' PARAMETERS   for sphere, box, plane, cylinder, cone, torus, disc, triangle and
/// smooth_triangle; the modifiers and the closing '}' are left to the caller.
scene::Object Parser::parseShapeParameters()
{
    const Token keyword = next();
    scene::Object object;
    object.loc = keyword.loc;
    object.texture = _defaultTexture;
    expect(TokenKind::LBrace, ("'{' after " + std::string(keyword.text)).c_str());
    switch (keyword.keyword)
    {
    case Keyword::Sphere:
        object.shape = parseSphere();
        break;
    case Keyword::Box:
        object.shape = parseBox();
        break;
    case Keyword::Plane:
        object.shape = parsePlane();
        break;
    case Keyword::Cylinder:
        object.shape = parseCylinder(keyword);
        break;
    case Keyword::Cone:
        object.shape = parseCone(keyword);
        break;
    case Keyword::Torus:
        object.shape = parseTorus();
        break;
    case Keyword::Disc:
        object.shape = parseDisc();
        break;
    case Keyword::Ovus:
        object.shape = parseOvus(keyword);
        break;
    case Keyword::Text:
        object.shape = parseText(keyword);
        break;
    case Keyword::Quadric:
    case Keyword::Cubic:
    case Keyword::Quartic:
    case Keyword::Poly:
    case Keyword::Polynomial:
        object.shape = parsePolynomial(keyword);
        break;
    case Keyword::Lathe:
        object.shape = parseLathe();
        break;
    case Keyword::Prism:
        object.shape = parsePrism(keyword);
        break;
    case Keyword::Sor:
        object.shape = parseSor();
        break;
    case Keyword::Polygon:
        object.shape = parsePolygon(keyword);
        break;
    case Keyword::Isosurface:
        object.shape = parseIsosurface();
        break;
    case Keyword::Parametric:
        object.shape = parseParametric();
        break;
    case Keyword::SphereSweep:
        object.shape = parseSphereSweep();
        break;
    case Keyword::HeightField:
        object.shape = parseHeightField();
        break;
    case Keyword::JuliaFractal:
        object.shape = parseJuliaFractal();
        break;
    case Keyword::BicubicPatch:
        object.shape = parseBicubicPatch();
        break;
    case Keyword::Superellipsoid:
    {
        // superellipsoid { <e, n>
        const scene::SourceLoc loc = peek().loc;
        const Vector v = toVector(parseAdditive(), 2, loc, "vector");
        if (!(v[0] > 0.0 && v[1] > 0.0))
        {
            fail(loc, "superellipsoid exponents must be positive");
        }
        object.shape = scene::Superellipsoid{v[0], v[1]};
        break;
    }
    default:
        object.shape = parseTriangle(keyword.is(Keyword::SmoothTriangle));
        break;
    }
    return object;
}

/// sphere { V [,] F
scene::Sphere Parser::parseSphere()
{
    scene::Sphere sphere;
    sphere.center = parseVector3();
    accept(TokenKind::Comma);
    sphere.radius = parseFloat();
    return sphere;
}

/// box { V [,] V
scene::Box Parser::parseBox()
{
    scene::Box box;
    // `<-2,-2,0><2,2,.1>`: the second '<' opens the other corner, as in POV-Ray.
    const scene::SourceLoc loc = peek().loc;
    const Vector corner1 = toVector(parseAdditive(), 3, loc, "vector");
    box.corner1 = {corner1[0], corner1[1], corner1[2]};
    accept(TokenKind::Comma);
    box.corner2 = parseVector3();
    return box;
}

/// plane { V [,] F   the points at distance F along the unit normal V/|V|
scene::Plane Parser::parsePlane()
{
    const scene::SourceLoc normalLoc = peek().loc;
    scene::Plane plane;
    const glm::dvec3 normal = parseVector3();
    accept(TokenKind::Comma);
    const double distance = parseFloat();
    const double length = glm::length(normal);
    if (!(length > 0.0))
    {
        fail(normalLoc, "plane normal must not be the zero vector");
    }
    plane.normal = normal / length;
    plane.distance = distance; // along the unit normal: <0, 2, 0>, 1 is y = 1 (checked with povray)
    return plane;
}

/// cylinder { V, V, F    (`open` is read with the modifiers)
scene::Cylinder Parser::parseCylinder(const Token& keyword)
{
    scene::Cylinder cylinder;
    cylinder.base = parseVector3();
    accept(TokenKind::Comma);
    cylinder.cap = parseVector3();
    accept(TokenKind::Comma);
    cylinder.radius = parseFloat();
    if (cylinder.base == cylinder.cap)
    {
        fail(keyword.loc, "degenerate cylinder: its base point equals its cap point");
    }
    return cylinder;
}

/// cone { V, F, V, F    (`open` is read with the modifiers)
scene::Cone Parser::parseCone(const Token& keyword)
{
    scene::Cone cone;
    cone.base = parseVector3();
    accept(TokenKind::Comma);
    cone.baseRadius = parseFloat();
    accept(TokenKind::Comma);
    cone.cap = parseVector3();
    accept(TokenKind::Comma);
    cone.capRadius = parseFloat();
    if (cone.base == cone.cap)
    {
        fail(keyword.loc, "degenerate cone: its base point equals its cap point");
    }
    return cone;
}

/// torus { F, F    (`sturm` is read with the modifiers)
scene::Torus Parser::parseTorus()
{
    scene::Torus torus;
    torus.major = parseFloat();
    accept(TokenKind::Comma);
    torus.minor = parseFloat();
    return torus;
}

/// ovus { F, F
scene::Shape Parser::parseOvus(const Token& keyword)
{
    scene::Ovus ovus;
    ovus.bottomRadius = parseFloat();
    accept(TokenKind::Comma);
    ovus.topRadius = parseFloat();
    if (!(ovus.bottomRadius >= 0.0 && ovus.topRadius >= 0.0))
    {
        fail(keyword.loc, "ovus radii must not be negative");
    }
    if (ovus.topRadius >= 2.0 * ovus.bottomRadius)
    {
        // POV-Ray's substitution: the top sphere alone is the whole shape.
        warn(keyword.loc, "ovus top radius is not below twice its bottom radius: drawn as the "
                          "sphere it then is");
        return scene::Sphere{glm::dvec3(0.0, ovus.bottomRadius, 0.0), ovus.topRadius};
    }
    return ovus;
}

/// disc { V, V, F [, F]
scene::Disc Parser::parseDisc()
{
    scene::Disc disc;
    disc.center = parseVector3();
    accept(TokenKind::Comma);
    const scene::SourceLoc normalLoc = peek().loc;
    const glm::dvec3 normal = parseVector3();
    accept(TokenKind::Comma);
    disc.radius = parseFloat();
    if (accept(TokenKind::Comma))
    {
        disc.holeRadius = parseFloat();
    }
    const double length = glm::length(normal);
    if (!(length > 0.0))
    {
        fail(normalLoc, "disc normal must not be the zero vector");
    }
    disc.normal = normal / length;
    return disc;
}

/// quadric { V, V, V, F   |   cubic { <F x 20>   |   quartic { <F x 35>   |   poly { N, <F...>
/// |   polynomial { N, [xyz(I, J, K): F [,]]...     (`sturm` is read with the modifiers)
scene::Polynomial Parser::parsePolynomial(const Token& keyword)
{
    scene::Polynomial polynomial;
    polynomial.keyword = std::string(keyword.text);
    if (keyword.is(Keyword::Quadric))
    {
        // A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J, as poly 2's terms.
        const glm::dvec3 squares = parseVector3();
        accept(TokenKind::Comma);
        const glm::dvec3 mixed = parseVector3();
        accept(TokenKind::Comma);
        const glm::dvec3 linear = parseVector3();
        accept(TokenKind::Comma);
        const double constant = parseFloat();
        polynomial.coefficients = {squares.x, mixed.x,  mixed.y,   linear.x, squares.y,
                                   mixed.z,   linear.y, squares.z, linear.z, constant};
        return polynomial;
    }
    if (keyword.is(Keyword::Cubic) || keyword.is(Keyword::Quartic))
    {
        polynomial.order = keyword.is(Keyword::Cubic) ? 3 : 4;
        polynomial.coefficients =
            parseCoefficients(keyword, scene::polynomialTermCount(polynomial.order));
        return polynomial;
    }
    // A sum but no comparison: the coefficients may follow without a comma (`poly { 4 <1, ...`,
    // as objects/primitiv.pov writes it and POV-Ray reads it).
    const scene::SourceLoc orderLoc = peek().loc;
    const double order = toFloat(parseAdditive(), orderLoc, "order");
    accept(TokenKind::Comma);
    if (!(order >= 2.0 && order <= scene::maxPolynomialOrder) || order != std::floor(order))
    {
        fail(orderLoc, std::string(keyword.text) + " order must be a whole number from 2 to " +
                           std::to_string(scene::maxPolynomialOrder));
    }
    polynomial.order = static_cast<int>(order);
    const int count = scene::polynomialTermCount(polynomial.order);
    if (keyword.is(Keyword::Poly))
    {
        polynomial.coefficients = parseCoefficients(keyword, count);
        return polynomial;
    }
    // polynomial: only the terms written, the rest are 0.
    polynomial.coefficients.assign(static_cast<std::size_t>(count), 0.0);
    while (peek().is(Keyword::Xyz))
    {
        const Token xyz = next();
        expect(TokenKind::LParen, "'(' after xyz");
        int powers[3] = {0, 0, 0};
        for (int axis = 0; axis < 3; ++axis)
        {
            if (axis > 0)
            {
                expect(TokenKind::Comma, "',' between the three powers of xyz()");
            }
            const scene::SourceLoc loc = peek().loc;
            const double power = parseFloat();
            if (!(power >= 0.0) || power != std::floor(power))
            {
                fail(loc, "xyz() powers must be whole numbers from 0");
            }
            powers[axis] = static_cast<int>(std::min(power, 1e6));
        }
        expect(TokenKind::RParen, "')' to close xyz(");
        expect(TokenKind::Colon, "':' after xyz(...)");
        const int slot =
            scene::polynomialTermIndex(polynomial.order, powers[0], powers[1], powers[2]);
        if (slot < 0)
        {
            fail(xyz.loc, "xyz(" + std::to_string(powers[0]) + ", " + std::to_string(powers[1]) +
                              ", " + std::to_string(powers[2]) +
                              ") is above the polynomial's order " +
                              std::to_string(polynomial.order));
        }
        polynomial.coefficients[static_cast<std::size_t>(slot)] = parseFloat();
        accept(TokenKind::Comma);
    }
    return polynomial;
}

/// '<' F [,] F [,] ... '>'   exactly `count` coefficients (commas may be left out, as in
/// POV-Ray; a line that starts with a minus sign then subtracts, also as in POV-Ray).
std::vector<double> Parser::parseCoefficients(const Token& keyword, int count)
{
    const Token open = expect(
        TokenKind::Less, ("'<' before the coefficients of " + std::string(keyword.text)).c_str());
    std::vector<double> coefficients;
    coefficients.reserve(static_cast<std::size_t>(count));
    while (!peek().is(TokenKind::Greater))
    {
        if (peek().is(TokenKind::End) || static_cast<int>(coefficients.size()) == count)
        {
            fail(peek().loc, std::string(keyword.text) + " takes " + std::to_string(count) +
                                 " coefficients; '>' expected after them");
        }
        coefficients.push_back(toFloat(parseTernary(false), peek().loc, "coefficient"));
        accept(TokenKind::Comma);
    }
    if (static_cast<int>(coefficients.size()) != count)
    {
        fail(open.loc, std::string(keyword.text) + " takes " + std::to_string(count) +
                           " coefficients, " + std::to_string(coefficients.size()) + " given");
    }
    next(); // '>'
    return coefficients;
}

/// The number of points of a lathe, prism, sor or polygon: a sum of terms but no comparison,
/// since the first point may follow without a comma (`4 <-1, 0>`, as atten2.pov writes it and
/// POV-Ray reads it).
double Parser::parseCount()
{
    const scene::SourceLoc loc = peek().loc;
    return toFloat(parseAdditive(), loc, "number of points");
}

/// [linear_spline | quadratic_spline | cubic_spline | bezier_spline]
scene::SplineType Parser::parseSplineType(scene::SplineType fallback)
{
    if (accept(Keyword::LinearSpline))
    {
        return scene::SplineType::Linear;
    }
    if (accept(Keyword::QuadraticSpline))
    {
        return scene::SplineType::Quadratic;
    }
    if (accept(Keyword::CubicSpline))
    {
        return scene::SplineType::Cubic;
    }
    if (accept(Keyword::BezierSpline))
    {
        return scene::SplineType::Bezier;
    }
    return fallback;
}

/// lathe { [SPLINE_TYPE] N, V2, V2 ...   (too few points for the spline type are an error, as
/// in POV-Ray)
scene::Lathe Parser::parseLathe()
{
    scene::Lathe lathe;
    lathe.spline = parseSplineType(scene::SplineType::Linear);
    const scene::SourceLoc countLoc = peek().loc;
    const double count = parseCount();
    const int needed = scene::latheMinimumPoints(lathe.spline);
    if (!(count >= needed && count <= 1e6))
    {
        fail(countLoc, "lathe with " +
                           std::string(lathe.spline == scene::SplineType::Linear      ? "linear"
                                       : lathe.spline == scene::SplineType::Quadratic ? "quadratic"
                                       : lathe.spline == scene::SplineType::Cubic     ? "cubic"
                                                                                      : "Bezier") +
                           " splines must have at least " + std::to_string(needed) + " points");
    }
    const auto n = static_cast<std::size_t>(count);
    if (lathe.spline == scene::SplineType::Bezier && n % 4 != 0)
    {
        fail(countLoc, "lathe with Bezier splines must have four points per segment");
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        accept(TokenKind::Comma);
        const scene::SourceLoc loc = peek().loc;
        const Vector v = toVector(parseAdditive(), 2, loc, "lathe point");
        if (v[0] < 0.0)
        {
            fail(loc, "incorrect point in lathe: its radius (x) is negative");
        }
        lathe.points.emplace_back(v[0], v[1]);
    }
    return lathe;
}

/// prism { [linear_sweep | conic_sweep | SPLINE_TYPE]... F, F, N, V2 ...   (`open` is read with
/// the modifiers). A curve that does not close is closed (linear) or dropped, with POV-Ray's
/// warnings.
scene::Prism Parser::parsePrism(const Token& keyword)
{
    scene::Prism prism;
    for (;;)
    {
        const Token& t = peek();
        if (t.is(Keyword::LinearSweep) || t.is(Keyword::ConicSweep))
        {
            prism.conic = next().is(Keyword::ConicSweep);
        }
        else if (t.is(Keyword::LinearSpline) || t.is(Keyword::QuadraticSpline) ||
                 t.is(Keyword::CubicSpline) || t.is(Keyword::BezierSpline))
        {
            prism.spline = parseSplineType(prism.spline);
        }
        else
        {
            break;
        }
    }
    prism.height1 = parseFloat();
    accept(TokenKind::Comma);
    prism.height2 = parseFloat();
    accept(TokenKind::Comma);
    if (prism.height1 > prism.height2)
    {
        std::swap(prism.height1, prism.height2);
    }
    const scene::SourceLoc countLoc = peek().loc;
    const double count = parseCount();
    const int needed = scene::prismMinimumPoints(prism.spline);
    if (!(count >= needed && count <= 1e6))
    {
        fail(countLoc, "prism needs at least " + std::to_string(needed) + " points for its spline");
    }
    const auto n = static_cast<std::size_t>(count);
    if (prism.spline == scene::SplineType::Bezier && n % 4 != 0)
    {
        fail(countLoc, "prism with Bezier splines must have four points per segment");
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        accept(TokenKind::Comma);
        const scene::SourceLoc loc = peek().loc;
        const Vector v = toVector(parseAdditive(), 2, loc, "prism point");
        prism.points.emplace_back(v[0], v[1]);
    }
    bool closed = false;
    scene::prismCurves(prism.spline, prism.points, closed);
    if (!closed)
    {
        warn(keyword.loc, prism.spline == scene::SplineType::Linear
                              ? "linear prism not closed: closing it"
                              : "prism not closed: ignoring its last curve");
    }
    return prism;
}

/// sor { N, V2 ...   (`open` is read with the modifiers). As POV-Ray: at least four points,
/// no negative radius, heights rising from the second point to the one before last.
scene::Sor Parser::parseSor()
{
    scene::Sor sor;
    const scene::SourceLoc countLoc = peek().loc;
    const double count = parseCount();
    if (!(count >= 4.0 && count <= 1e6))
    {
        fail(countLoc, "surface of revolution must have at least four points");
    }
    const auto n = static_cast<std::size_t>(count);
    for (std::size_t i = 0; i < n; ++i)
    {
        accept(TokenKind::Comma);
        const scene::SourceLoc loc = peek().loc;
        const Vector v = toVector(parseAdditive(), 2, loc, "sor point");
        if (v[0] < 0.0 || (i > 1 && i < n - 1 && v[1] <= sor.points.back().y))
        {
            fail(loc, "incorrect point in surface of revolution (a negative radius, or a height "
                      "not above the point before)");
        }
        sor.points.emplace_back(v[0], v[1]);
    }
    if (scene::sorSegments(sor.points).empty())
    {
        fail(countLoc, "incorrect point in surface of revolution (two heights equal)");
    }
    return sor;
}

/// isosurface { function { BODY } [contained_by { box { V, V } | sphere { V, F } }]
///   [threshold F] [accuracy F] [max_gradient F] [evaluate F, F, F] [open]
///   [max_trace N | all_intersections]
/// A function that cannot be compiled yet leaves the isosurface unrendered, with the reason.
/// (after contained_by) { box { V, V } | sphere { V, F } }
scene::Container Parser::parseContainer()
{
    scene::Container container;
    expect(TokenKind::LBrace, "'{' after contained_by");
    const Token shape = next();
    expect(TokenKind::LBrace, "'{' after the container's shape");
    if (shape.is(Keyword::Box))
    {
        const scene::Box box = parseBox();
        container.lo = glm::min(box.corner1, box.corner2);
        container.hi = glm::max(box.corner1, box.corner2);
    }
    else if (shape.is(Keyword::Sphere))
    {
        const scene::Sphere sphere = parseSphere();
        container.sphere = true;
        container.center = sphere.center;
        container.radius = std::abs(sphere.radius);
    }
    else
    {
        fail(shape.loc, "contained_by takes a box or a sphere, not " + describeToken(shape));
    }
    expect(TokenKind::RBrace, "'}' to close the container's shape");
    expect(TokenKind::RBrace, "'}' to close contained_by");
    return container;
}

/// parametric { function {...}, function {...}, function {...} V2, V2
///   [contained_by {...}] [max_gradient F] [accuracy F] [precompute N x, y, z]
scene::Parametric Parser::parseParametric()
{
    scene::Parametric parametric;
    for (int i = 0; i < 3; ++i)
    {
        const Token word = next();
        if (!word.is(Keyword::Function))
        {
            fail(word.loc, "'function' expected for the parametric's " +
                               std::string(i == 0   ? "x"
                                           : i == 1 ? "y"
                                                    : "z") +
                               ", found " + describeToken(word));
        }
        scene::GenericItem item;
        item.keyword = "function";
        item.loc = word.loc;
        parseFunctionBody(item);
        std::string why;
        std::shared_ptr<const scene::FunctionCode> code = compileFunction(item, why);
        if (code && code->parameterCount() > 3)
        {
            why = "its function takes " + std::to_string(code->parameterCount()) +
                  " parameters, not u, v";
            code = nullptr;
        }
        if (!code && parametric.unsupported.empty())
        {
            parametric.unsupported = why;
        }
        parametric.functions[static_cast<std::size_t>(i)] = std::move(code);
        if (i < 2)
        {
            accept(TokenKind::Comma);
        }
    }
    accept(TokenKind::Comma);
    const scene::SourceLoc loc = peek().loc;
    const Vector uv1 = toVector(parseAdditive(), 2, loc, "parametric's first u, v corner");
    accept(TokenKind::Comma);
    const scene::SourceLoc loc2 = peek().loc;
    const Vector uv2 = toVector(parseAdditive(), 2, loc2, "parametric's second u, v corner");
    parametric.uvMin = {uv1[0], uv1[1]};
    parametric.uvMax = {uv2[0], uv2[1]};
    for (;;)
    {
        const Token& t = peek();
        if (accept(Keyword::ContainedBy))
        {
            parametric.container = parseContainer();
        }
        else if (accept(Keyword::MaxGradient))
        {
            parametric.maxGradient = parseFloat();
        }
        else if (accept(Keyword::Accuracy))
        {
            parametric.accuracy = parseFloat();
            if (!(parametric.accuracy > 0.0))
            {
                fail(t.loc, "parametric accuracy must be positive");
            }
        }
        else if (accept(Keyword::Precompute))
        {
            // POV-Ray's cache of the functions' ranges: `precompute DEPTH x, y, z` (any of
            // the three), which changes nothing in the mesh.
            parseFloat();
            while (peek().text == "x" || peek().text == "y" || peek().text == "z")
            {
                next();
                accept(TokenKind::Comma);
            }
        }
        else
        {
            break;
        }
    }
    return parametric;
}

/// sphere_sweep { (linear_spline | b_spline | cubic_spline) N, V, F, V, F ... [tolerance F]
scene::SphereSweep Parser::parseSphereSweep()
{
    scene::SphereSweep sweep;
    const Token kind = next();
    if (kind.is(Keyword::LinearSpline))
    {
        sweep.spline = scene::SweepSpline::Linear;
    }
    else if (kind.is(Keyword::BSpline))
    {
        sweep.spline = scene::SweepSpline::BSpline;
    }
    else if (kind.is(Keyword::CubicSpline))
    {
        sweep.spline = scene::SweepSpline::CubicSpline;
    }
    else
    {
        fail(kind.loc, "sphere_sweep needs linear_spline, b_spline or cubic_spline, found " +
                           describeToken(kind));
    }
    const scene::SourceLoc countLoc = peek().loc;
    const double count = parseCount();
    const int needed = scene::sphereSweepMinimumSpheres(sweep.spline);
    if (!(count >= needed && count <= 1e6))
    {
        fail(countLoc, "sphere_sweep with " + std::string(kind.text) + " needs at least " +
                           std::to_string(needed) + " spheres");
    }
    const auto n = static_cast<std::size_t>(count);
    for (std::size_t i = 0; i < n; ++i)
    {
        accept(TokenKind::Comma);
        const glm::dvec3 centre = parseVector3();
        accept(TokenKind::Comma);
        // No comparison: the next centre may follow without a comma (`0.25 <2, 1, 0>`), as
        // POV-Ray reads it.
        const scene::SourceLoc radiusLoc = peek().loc;
        const double radius = toFloat(parseAdditive(), radiusLoc, "sphere radius");
        sweep.spheres.emplace_back(centre, radius);
    }
    if (accept(Keyword::Tolerance))
    {
        sweep.tolerance = parseFloat();
    }
    return sweep;
}

scene::Isosurface Parser::parseIsosurface()
{
    scene::Isosurface iso;
    const Token word = next();
    if (!word.is(Keyword::Function))
    {
        fail(word.loc, "'function' expected to open the isosurface, found " + describeToken(word));
    }
    scene::GenericItem item;
    item.keyword = "function";
    item.loc = word.loc;
    parseFunctionBody(item);
    std::string why;
    iso.function = compileFunction(item, why);
    if (!iso.function)
    {
        iso.unsupported = why;
    }
    else if (iso.function->parameterCount() != 3)
    {
        iso.unsupported = "its function takes " + std::to_string(iso.function->parameterCount()) +
                          " parameters, not x, y, z";
        iso.function = nullptr;
    }
    for (;;)
    {
        const Token& t = peek();
        if (accept(Keyword::ContainedBy))
        {
            iso.container = parseContainer();
        }
        else if (accept(Keyword::Threshold))
        {
            iso.threshold = parseFloat();
        }
        else if (accept(Keyword::Accuracy))
        {
            iso.accuracy = parseFloat();
            if (!(iso.accuracy > 0.0))
            {
                fail(t.loc, "isosurface accuracy must be positive");
            }
        }
        else if (accept(Keyword::MaxGradient))
        {
            iso.maxGradient = parseFloat();
        }
        else if (accept(Keyword::Evaluate))
        {
            // POV-Ray's estimate of max_gradient as it renders: nothing to do for a mesh.
            parseFloat();
            accept(TokenKind::Comma);
            parseFloat();
            accept(TokenKind::Comma);
            parseFloat();
        }
        else if (accept(Keyword::Open))
        {
            iso.open = true;
        }
        else if (accept(Keyword::MaxTrace))
        {
            iso.maxTrace = std::clamp(scene::x86Int(parseFloat()), 1, 1000);
        }
        else if (accept(Keyword::AllIntersections))
        {
            iso.allIntersections = true;
        }
        else
        {
            break;
        }
    }
    return iso;
}

/// julia_fractal { V4 [quaternion | hypercomplex] [sqr | cube | reciprocal | exp | ln | sin
///   | asin | cos | acos | tan | atan | sinh | asinh | cosh | acosh | tanh | atanh | pwr(F, F)]
///   [max_iteration N] [precision F] [slice V4, F]   (any order, before the modifiers)
scene::JuliaFractal Parser::parseJuliaFractal()
{
    using scene::JuliaFunction;
    static const std::pair<Keyword, JuliaFunction> functions[] = {
        {Keyword::Sqr, JuliaFunction::Sqr},
        {Keyword::Cube, JuliaFunction::Cube},
        {Keyword::Reciprocal, JuliaFunction::Reciprocal},
        {Keyword::Exp, JuliaFunction::Exp},
        {Keyword::Ln, JuliaFunction::Ln},
        {Keyword::Sin, JuliaFunction::Sin},
        {Keyword::Asin, JuliaFunction::Asin},
        {Keyword::Cos, JuliaFunction::Cos},
        {Keyword::Acos, JuliaFunction::Acos},
        {Keyword::Tan, JuliaFunction::Tan},
        {Keyword::Atan, JuliaFunction::Atan},
        {Keyword::Sinh, JuliaFunction::Sinh},
        {Keyword::Asinh, JuliaFunction::Asinh},
        {Keyword::Cosh, JuliaFunction::Cosh},
        {Keyword::Acosh, JuliaFunction::Acosh},
        {Keyword::Tanh, JuliaFunction::Tanh},
        {Keyword::Atanh, JuliaFunction::Atanh}};
    scene::JuliaFractal julia;
    const scene::SourceLoc start = peek().loc;
    const Vector c = toVector(parseAdditive(), 4, start, "4D vector");
    julia.parameter = {c[0], c[1], c[2], c[3]};
    for (;;)
    {
        const Token& t = peek();
        const auto function = std::find_if(std::begin(functions), std::end(functions),
                                           [&](const auto& f) { return t.is(f.first); });
        if (function != std::end(functions))
        {
            next();
            julia.function = function->second;
        }
        else if (accept(Keyword::Pwr))
        {
            expect(TokenKind::LParen, "'(' after pwr");
            julia.exponent.x = parseFloat();
            expect(TokenKind::Comma, "',' between pwr's exponents");
            julia.exponent.y = parseFloat();
            expect(TokenKind::RParen, "')' to close pwr");
            julia.function = JuliaFunction::Pwr;
        }
        else if (accept(Keyword::Quaternion))
        {
            julia.hypercomplex = false;
        }
        else if (accept(Keyword::Hypercomplex))
        {
            julia.hypercomplex = true;
        }
        else if (accept(Keyword::MaxIteration))
        {
            const scene::SourceLoc loc = peek().loc;
            const double n = std::floor(parseFloat());
            // Each sample of the mesh's grid runs the whole orbit: a bound keeps the build
            // finite (the sample scenes use 5 to 20).
            constexpr int mostIterations = 1000;
            if (n > mostIterations)
            {
                warn(loc, "julia_fractal max_iteration " +
                              std::to_string(static_cast<long long>(std::min(n, 9e18))) +
                              " is drawn as " + std::to_string(mostIterations));
            }
            julia.maxIteration =
                n >= 1.0 ? static_cast<int>(std::min<double>(n, mostIterations)) : 1;
        }
        else if (accept(Keyword::Precision))
        {
            julia.step = 1.0 / std::max(1.0, parseFloat());
        }
        else if (accept(Keyword::Slice))
        {
            const scene::SourceLoc loc = peek().loc;
            const Vector n = toVector(parseAdditive(), 4, loc, "4D vector");
            accept(TokenKind::Comma);
            julia.sliceDistance = parseFloat();
            const glm::dvec4 s(n[0], n[1], n[2], n[3]);
            // POV-Ray's checks, then the unit normal.
            if (std::abs(glm::dot(s, s)) < 1e-10)
            {
                fail(loc, "Slice vector is zero.");
            }
            if (std::abs(s.w) < 1e-10)
            {
                fail(loc, "Slice t component is zero.");
            }
            julia.slice = s / std::sqrt(glm::dot(s, s));
        }
        else
        {
            break;
        }
    }
    if (!julia.hypercomplex && julia.function != JuliaFunction::Sqr &&
        julia.function != JuliaFunction::Cube)
    {
        fail(start, "Illegal function: quaternion only supports sqr and cube");
    }
    return julia;
}

/// height_field { [png | gif | tga | ...] "FILE" [gamma F] [premultiplied B]
///                | function W, H { BODY }   [water_level F] [smooth [B]] [hierarchy [B]]
/// PNG and JPEG images and functions are read here; another image kind or a function not compiled
/// yet leaves it unrendered with the reason.
scene::HeightField Parser::parseHeightField()
{
    scene::HeightField field;
    const Token& first = peek();
    if (accept(Keyword::Function))
    {
        const scene::SourceLoc sizeLoc = peek().loc;
        const double width = std::floor(parseFloat() + 0.5);
        accept(TokenKind::Comma);
        const double height = std::floor(parseFloat() + 0.5);
        if (!(width >= 2.0 && height >= 2.0 && width * height <= 64e6))
        {
            fail(sizeLoc, "a height field function's size must be 2 × 2 to 8000 × 8000 samples");
        }
        scene::GenericItem item;
        item.keyword = "function";
        item.loc = first.loc;
        parseFunctionBody(item);
        std::string why;
        const std::shared_ptr<const scene::FunctionCode> f = compileFunction(item, why);
        if (!f)
        {
            field.unsupported = why;
        }
        else if (f->parameterCount() != 3)
        {
            field.unsupported = "its function takes " + std::to_string(f->parameterCount()) +
                                " parameters, not x, y, z";
        }
        else
        {
            field.grid = std::make_shared<const scene::HeightGrid>(
                scene::heightsFromFunction(*f, static_cast<int>(width), static_cast<int>(height)));
        }
    }
    else
    {
        std::string kind = parseImageKind();
        const scene::SourceLoc nameLoc = peek().loc;
        const Value name = parseAdditive();
        if (!std::holds_alternative<std::string>(name))
        {
            fail(nameLoc, "height_field: the image file name must be a string");
        }
        const std::string file = std::get<std::string>(name);
        if (kind.empty())
        {
            kind = imageKindOf(file);
        }
        for (;;)
        {
            // The image's decoding gamma and alpha change nothing in its heights.
            if (accept(Keyword::Gamma))
            {
                if (!accept(Keyword::Srgb))
                {
                    parseFloat();
                }
            }
            else if (accept(Keyword::Premultiplied))
            {
                parseOptionalBool();
            }
            else
            {
                break;
            }
        }
        const std::string path = findIncludeFile(file, nameLoc.fileId);
        if (path.empty())
        {
            fail(nameLoc, "cannot find height field image \"" + file + "\"");
        }
        const bool jpeg = kind == "jpeg" || kind == "jpg";
        if (!scene::readsImageKind(kind) && !jpeg && kind != "pot")
        {
            field.unsupported =
                (kind.empty() ? std::string("an image of no known kind") : kind + " images") +
                " (PNG, GIF, POT, TGA, PPM, PGM, JPEG and functions are read)";
        }
        else
        {
            auto grid = std::make_shared<scene::HeightGrid>();
            std::string error;
            if (!(jpeg            ? scene::readJpegHeights(path, *grid, error)
                  : kind == "pot" ? scene::readPotHeights(path, *grid, error)
                                  : scene::readImageHeights(path, kind, *grid, error)))
            {
                fail(nameLoc, "height_field: " + error);
            }
            field.grid = std::move(grid);
        }
    }
    for (;;)
    {
        if (accept(Keyword::WaterLevel))
        {
            field.waterLevel = parseFloat();
        }
        else if (accept(Keyword::Smooth))
        {
            field.smooth = parseOptionalBool();
        }
        else if (accept(Keyword::Hierarchy))
        {
            parseOptionalBool(); // POV-Ray's bounding blocks: nothing to do for a mesh
        }
        else
        {
            break;
        }
    }
    return field;
}

/// bicubic_patch { type 0|1 [flatness F] [u_steps N] [v_steps N] V [,] V ... (16 points)
/// Read into the mesh of triangles POV-Ray renders it as (scene/BezierPatch.h).
scene::Mesh Parser::parseBicubicPatch()
{
    // Values are additive expressions: in `u_steps 3 <0, 0, 2>` the '<' opens the first point.
    const auto number = [this](const char* what)
    {
        const scene::SourceLoc loc = peek().loc;
        return toFloat(parseAdditive(), loc, what);
    };
    int type = -1;
    double flatness = 0.0;
    int steps[2] = {0, 0};
    for (;;)
    {
        const Token& t = peek();
        if (accept(Keyword::Type))
        {
            const double v = number("type");
            if (v != 0.0 && v != 1.0)
            {
                fail(t.loc, "bicubic_patch type must be 0 or 1");
            }
            type = static_cast<int>(v);
        }
        else if (accept(Keyword::Flatness))
        {
            flatness = number("flatness");
        }
        else if (t.is(Keyword::USteps) || t.is(Keyword::VSteps))
        {
            next();
            const double v = number("steps");
            // 2^10 halvings each way are a million pieces: plenty, and a bound on the work.
            if (!(v >= 0.0 && v <= 10.0))
            {
                fail(t.loc, std::string(t.text) + " must be 0 to 10");
            }
            steps[t.is(Keyword::USteps) ? 0 : 1] = static_cast<int>(v);
        }
        else
        {
            break;
        }
        accept(TokenKind::Comma);
    }
    if (type < 0)
    {
        fail(peek().loc, "bicubic_patch needs its type (0 or 1) first");
    }
    scene::BezierControlPoints points;
    for (glm::dvec3& p : points)
    {
        const scene::SourceLoc loc = peek().loc;
        const Vector v = toVector(parseAdditive(), 3, loc, "control point");
        p = {v[0], v[1], v[2]};
        accept(TokenKind::Comma);
    }
    scene::Mesh mesh;
    mesh.data = scene::bicubicPatchMesh(points, steps[0], steps[1], flatness);
    return mesh;
}

/// polygon { N, V ...   (a 2D point lies in z = 0)
scene::Polygon Parser::parsePolygon(const Token& keyword)
{
    scene::Polygon polygon;
    const scene::SourceLoc countLoc = peek().loc;
    const double count = parseCount();
    if (!(count >= 3.0 && count <= 1e7))
    {
        fail(countLoc, "polygon must have at least three points");
    }
    const auto n = static_cast<std::size_t>(count);
    for (std::size_t i = 0; i < n; ++i)
    {
        accept(TokenKind::Comma);
        polygon.points.push_back(parseVector3());
    }
    scene::PolygonPlane plane;
    if (!scene::polygonPlane(polygon, plane))
    {
        warn(keyword.loc, "degenerate polygon: its points span no plane");
    }
    else if (plane.closedByUs)
    {
        warn(keyword.loc, "polygon not closed: closing it");
    }
    return polygon;
}

/// blob '{' { threshold F | sphere {...} | cylinder {...} | component F, F, V |
///            hierarchy [BOOL] | OBJECT_MODIFIER } '}'
/// A component written after a transform of the blob is not moved by it (as in POV-Ray, which
/// transforms the components read so far): it is kept in the blob's own coordinates.
Value Parser::parseBlob()
{
    const Token keyword = next();
    scene::Object object;
    object.loc = keyword.loc;
    object.texture = _defaultTexture;
    const Token open = expect(TokenKind::LBrace, "'{' after blob");
    scene::Blob blob;
    scene::GenericItem untyped;
    for (;;)
    {
        const Token& t = peek();
        if (accept(TokenKind::RBrace))
        {
            break;
        }
        if (t.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'blob {'");
        }
        if (accept(Keyword::Threshold))
        {
            blob.threshold = parseFloat();
            continue;
        }
        scene::Blob::Component component;
        if (t.is(Keyword::Sphere) || t.is(Keyword::Cylinder))
        {
            component = parseBlobComponent();
        }
        else if (accept(Keyword::Component))
        {
            // component STRENGTH, RADIUS, <CENTRE>   (the old syntax)
            component.strength = parseFloat();
            accept(TokenKind::Comma);
            const scene::SourceLoc radiusLoc = peek().loc;
            component.radius = parseFloat();
            if (!(component.radius > 0.0))
            {
                fail(radiusLoc, "blob component radius must be positive");
            }
            accept(TokenKind::Comma);
            component.a = parseVector3();
        }
        else if (accept(Keyword::Hierarchy))
        {
            parseOptionalBool(); // POV-Ray's bounding hierarchy: nothing to draw
            continue;
        }
        else if (parseObjectModifier(object, untyped))
        {
            continue;
        }
        else
        {
            unexpected(t, "blob");
        }
        component.transform.append(object.transform.inverted());
        blob.components.push_back(component);
    }
    if (blob.components.empty())
    {
        warn(keyword.loc, "blob has no components");
    }
    object.shape = std::move(blob);
    addUntypedModifiers(object, std::move(untyped));
    return object;
}

/// sphere '{' V, F, [strength] F COMPONENT_MODIFIERS '}'
/// cylinder '{' V, V, F, [strength] F COMPONENT_MODIFIERS '}'
scene::Blob::Component Parser::parseBlobComponent()
{
    const Token keyword = next();
    expect(TokenKind::LBrace, ("'{' after " + std::string(keyword.text)).c_str());
    scene::Blob::Component component;
    component.cylinder = keyword.is(Keyword::Cylinder);
    component.a = parseVector3();
    accept(TokenKind::Comma);
    if (component.cylinder)
    {
        component.b = parseVector3();
        accept(TokenKind::Comma);
    }
    const scene::SourceLoc radiusLoc = peek().loc;
    component.radius = parseFloat();
    if (!(component.radius > 0.0))
    {
        fail(radiusLoc, "blob component radius must be positive");
    }
    accept(TokenKind::Comma);
    accept(Keyword::Strength);
    component.strength = parseFloat();
    // Its transforms and texture, read as an object's.
    scene::Object modifiers;
    modifiers.loc = keyword.loc;
    parseObjectModifiers(modifiers);
    component.transform = modifiers.transform;
    component.textured = modifiers.textured;
    return component;
}

/// triangle { V, V, V   |   smooth_triangle { V, V, V, V, V, V   (point, normal, ...)
scene::Triangle Parser::parseTriangle(bool smooth)
{
    scene::Triangle triangle;
    triangle.smooth = smooth;
    for (std::size_t i = 0; i < 3; ++i)
    {
        if (i > 0)
        {
            accept(TokenKind::Comma);
        }
        triangle.points[i] = parseVector3();
        if (smooth)
        {
            accept(TokenKind::Comma);
            const scene::SourceLoc loc = peek().loc;
            const glm::dvec3 n = parseVector3();
            const double length = glm::length(n);
            if (!(length > 0.0))
            {
                fail(loc, "smooth_triangle normal must not be the zero vector");
            }
            triangle.normals[i] = n / length;
        }
    }
    return triangle;
}

/// TRANSFORM_BLOCK := IDENTIFIER | '{' { TRANSFORM | IDENTIFIER | MACRO_CALL | inverse } '}'
/// (after `transform`). A declared transform is a generic `transform { ... }` item.
scene::Transform Parser::parseTransformBlock()
{
    const Token& t = peek();
    if (t.is(TokenKind::Identifier) && !isMacroCall())
    {
        return declaredTransform(next());
    }
    const Token open = expect(TokenKind::LBrace, "'{' or a transform identifier after transform");
    scene::Transform result;
    bool inverse = false;
    for (;;)
    {
        const Token& u = peek();
        if (accept(TokenKind::RBrace))
        {
            break;
        }
        if (u.is(TokenKind::End))
        {
            fail(open.loc, "'}' expected to close 'transform {'");
        }
        if (accept(Keyword::Inverse))
        {
            inverse = !inverse;
        }
        else if (u.is(TokenKind::Identifier) && isMacroCall())
        {
            invokeMacro(); // transforms.inc: its body is `transform { ... }`
        }
        else if (u.is(TokenKind::Identifier))
        {
            result.append(declaredTransform(next()));
        }
        else if (!parseTransform(result))
        {
            unexpected(u, "transform (translate, rotate, scale, matrix or transform expected)");
        }
    }
    return inverse ? result.inverted() : result;
}

scene::Transform Parser::declaredTransform(const Token& name)
{
    const Value value = parseIdentifierValue(name);
    const ItemRef* item = std::get_if<ItemRef>(&value);
    if (!item || (*item)->keyword != "transform")
    {
        fail(name.loc,
             "transform identifier expected, found a " + std::string(valueKindName(value)));
    }
    scene::Transform transform;
    std::string error;
    if (!transformFromGeneric(**item, transform, error))
    {
        fail(name.loc, "transform " + std::string(name.text) + ": " + error);
    }
    return transform;
}

/// A `transform { ... }` kept generically, made into one transform: its entries in order.
bool Parser::transformFromGeneric(const scene::GenericItem& item, scene::Transform& out,
                                  std::string& error)
{
    scene::Transform result;
    bool inverse = false;
    auto vectorOf = [](const scene::GenericValue& v, glm::dvec3& to)
    {
        if (const double* f = std::get_if<double>(&v))
        {
            to = glm::dvec3(*f);
            return true;
        }
        if (const scene::GenericVector* g = std::get_if<scene::GenericVector>(&v))
        {
            to = {(*g)[0], (*g)[1], g->size > 2 ? (*g)[2] : 0.0};
            return true;
        }
        return false;
    };
    for (const scene::GenericEntry& e : item.entries)
    {
        glm::dvec3 v(0.0);
        const bool oneVector = e.values.size() == 1 && vectorOf(e.values[0], v);
        if (e.keyword == "inverse" && e.values.empty())
        {
            inverse = !inverse;
        }
        else if (e.keyword == "translate" && oneVector)
        {
            result.append(scene::translation(v));
        }
        else if (e.keyword == "rotate" && oneVector)
        {
            result.append(scene::rotation(v));
        }
        else if (e.keyword == "scale" && oneVector)
        {
            result.append(scene::scaling(v));
        }
        else if (e.keyword == "matrix" && e.values.size() == 12)
        {
            std::array<double, 12> m{};
            for (std::size_t i = 0; i < 12; ++i)
            {
                m[i] = std::get<double>(e.values[i]);
            }
            bool invertible = true;
            result.append(scene::povMatrix(m, &invertible));
            if (!invertible)
            {
                error = "matrix is singular (it has no inverse)";
                return false;
            }
        }
        else if (e.values.size() == 1 &&
                 std::holds_alternative<scene::GenericItemRef>(e.values[0]) &&
                 std::get<scene::GenericItemRef>(e.values[0])->keyword == "transform")
        {
            scene::Transform inner;
            if (!transformFromGeneric(*std::get<scene::GenericItemRef>(e.values[0]), inner, error))
            {
                return false;
            }
            result.append(inner);
        }
        else
        {
            error = "'" + e.keyword + "' is not a transform";
            return false;
        }
    }
    out = inverse ? result.inverted() : result;
    return true;
}

} // namespace osgPov::sdl
