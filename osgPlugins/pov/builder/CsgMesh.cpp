// SPDX-License-Identifier: MIT
#include "CsgMesh.h"

#include "CsgClassify.h"

#include "PolynomialMesh.h"

#include "scene/Intersect.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh.h>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <tuple>

namespace osgPov::builder
{

namespace
{

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Face = Mesh::Face_index;
using Vertex = Mesh::Vertex_index;

/// Which leaf triangle a face of a boolean result lies in: it gives the face its normals and
/// its texture.
struct FaceOrigin
{
    std::uint32_t leaf = 0;
    std::uint32_t triangle = 0;
};

const std::string originProperty = "f:osgpov_origin";

Mesh::Property_map<Face, FaceOrigin> origins(Mesh& mesh)
{
    return mesh.add_property_map<Face, FaceOrigin>(originProperty).first;
}

/// Carries FaceOrigin through corefinement: split faces keep their parent's, copied faces
/// their source's. CGAL copies visitors, so the state they share lives behind a pointer.
struct OriginVisitor : PMP::Corefinement::Default_visitor<Mesh>
{
    std::shared_ptr<FaceOrigin> splitting = std::make_shared<FaceOrigin>();

    void before_subface_creations(Face f, Mesh& mesh) { *splitting = origins(mesh)[f]; }
    void after_subface_created(Face f, Mesh& mesh) { origins(mesh)[f] = *splitting; }
    void after_face_copy(Face source, const Mesh& from, Face target, Mesh& to)
    {
        origins(to)[target] = from.property_map<Face, FaceOrigin>(originProperty).first[source];
    }
};

struct Box3
{
    glm::dvec3 lo{std::numeric_limits<double>::max()};
    glm::dvec3 hi{-std::numeric_limits<double>::max()};

    bool empty() const { return lo.x > hi.x; }
    void add(const glm::dvec3& p)
    {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
};

/// A shape as closed meshes whose union it is, in the CSG's coordinates. Keeping the pieces of
/// a union apart (drawn together, they give the same image for opaque surfaces) means no mesh
/// union is ever computed: A ∩ (B ∪ C) = (A ∩ B) ∪ (A ∩ C) and (A ∪ B) − C = (A − C) ∪ (B − C),
/// and pieces whose boxes do not overlap need no boolean at all.
using Solids = std::vector<Mesh>;

/// More intersections than this between two unions of pieces are not computed.
constexpr std::size_t maxPiecePairs = 4096;

class CsgEvaluator
{
public:
    CsgEvaluator(const Tessellation& tessellation, CsgResult& result,
                 std::chrono::steady_clock::time_point deadline)
        : _tessellation(tessellation), _result(result), _deadline(deadline)
    {
    }

    /// `inheritedToRoot` maps the space of the object that wears `inherited` (the space its
    /// patterns are relative to) to the root CSG's.
    Solids evaluate(const scene::Object& object, const glm::dmat4& toRoot,
                    const scene::Texture& inherited, const glm::dmat4& inheritedToRoot,
                    const Box3& bounds)
    {
        const scene::Texture& texture = object.textured ? object.texture : inherited;
        const glm::dmat4 matrix = toRoot * object.transform.matrix;
        const glm::dmat4 textureToRoot = object.textured ? matrix : inheritedToRoot;
        if (const auto* csg = std::get_if<scene::Csg>(&object.shape))
        {
            return instanceCsg(object, *csg, matrix, texture, textureToRoot, bounds);
        }
        if (const auto* plane = std::get_if<scene::Plane>(&object.shape))
        {
            return leafSolid(object, halfSpaceBox(*plane, matrix, bounds), glm::dmat4(1.0), texture,
                             textureToRoot);
        }
        if (const auto* unrendered = std::get_if<scene::UnrenderedShape>(&object.shape))
        {
            problem(unrendered->item->keyword, object.loc); // a shape with no mesh yet
            return {};
        }
        if (object.clippedBy)
        {
            meshProblem(std::string("clipped_by on a ") + scene::shapeKeyword(object.shape) +
                            " inside CSG (drawn unclipped)",
                        object.loc);
        }
        if (const auto* polynomial = std::get_if<scene::Polynomial>(&object.shape))
        {
            return leafSolid(object, polynomialSolid(object, *polynomial, matrix, bounds), matrix,
                             texture, textureToRoot);
        }
        TriangleMesh mesh = tessellate(object.shape, _tessellation);
        if (!mesh.solid)
        {
            meshProblem(std::string(scene::shapeKeyword(object.shape)) +
                            " inside CSG (it has no inside)",
                        object.loc);
            return {};
        }
        return leafSolid(object, std::move(mesh), matrix, texture, textureToRoot);
    }

    /// The leaves' triangles, by origin, with the normals interpolated from the leaf triangle
    /// each face lies in.
    void collect(Mesh& mesh)
    {
        auto origin = origins(mesh);
        std::vector<std::map<std::tuple<std::uint32_t, long, long, long>, std::uint32_t>> welds(
            _leaves.size());
        _partOf.resize(_leaves.size(), std::numeric_limits<std::size_t>::max());
        std::vector<std::size_t>& partOf = _partOf;
        for (Face f : mesh.faces())
        {
            const FaceOrigin o = origin[f];
            const Leaf& leaf = _leaves[o.leaf];
            if (partOf[o.leaf] == std::numeric_limits<std::size_t>::max())
            {
                partOf[o.leaf] = _result.parts.size();
                _result.parts.push_back({leaf.object, leaf.texture, leaf.textureToRoot, {}});
            }
            TriangleMesh& out = _result.parts[partOf[o.leaf]].mesh;
            const auto& tri = leaf.mesh.triangles[o.triangle];
            const glm::dvec3 a = leaf.mesh.positions[tri[0]];
            const glm::dvec3 b = leaf.mesh.positions[tri[1]];
            const glm::dvec3 c = leaf.mesh.positions[tri[2]];
            const glm::dvec3 leafNormal = glm::cross(b - a, c - a);
            std::array<Vertex, 3> v{};
            std::array<glm::dvec3, 3> p{};
            int k = 0;
            for (Vertex vertex : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
            {
                if (k < 3)
                {
                    v[static_cast<std::size_t>(k)] = vertex;
                    const Kernel::Point_3& q = mesh.point(vertex);
                    p[static_cast<std::size_t>(k)] = {q.x(), q.y(), q.z()};
                }
                ++k;
            }
            if (k != 3)
            {
                continue;
            }
            // A face that kept its leaf's orientation faces the same way; one from a
            // subtracted solid faces the other way, and so do its normals.
            const bool flipped = glm::dot(glm::cross(p[1] - p[0], p[2] - p[0]), leafNormal) < 0.0;
            std::array<std::uint32_t, 3> index{};
            for (std::size_t i = 0; i < 3; ++i)
            {
                glm::dvec3 n = interpolateNormal(leaf.mesh, tri, p[i]);
                if (flipped)
                {
                    n = -n;
                }
                const auto key =
                    std::make_tuple(static_cast<std::uint32_t>(v[i]), std::lround(n.x * 1e6),
                                    std::lround(n.y * 1e6), std::lround(n.z * 1e6));
                auto [it, added] = welds[o.leaf].try_emplace(
                    key, static_cast<std::uint32_t>(out.positions.size()));
                if (added)
                {
                    out.positions.push_back(p[i]);
                    out.normals.push_back(n);
                }
                index[i] = it->second;
            }
            out.triangles.push_back(index);
        }
    }

    /// The finite children's bounds in root coordinates (`matrix` takes the CSG's own
    /// coordinates there); for a difference, the first child's. POV-Ray's boxes (the SDL's
    /// min_extent) serve: they hold each shape without tessellating it; an infinite one is
    /// left out.
    static Box3 childrenBounds(const scene::Csg& csg, const glm::dmat4& matrix)
    {
        Box3 box;
        const auto& children = *csg.children;
        for (std::size_t i = 0; i < children.size(); ++i)
        {
            if (csg.kind == scene::CsgKind::Difference && i > 0)
            {
                break;
            }
            const scene::Bounds b = scene::worldBounds(children[i]);
            if (!scene::isFinite(b))
            {
                continue;
            }
            const GridBox moved = movedBox(b.min, b.max, matrix);
            box.add(moved.lo);
            box.add(moved.hi);
        }
        return box;
    }

    void problem(const std::string& what, const scene::SourceLoc& loc)
    {
        _result.problems.emplace_back(what, loc);
    }

    /// A problem of the meshes, not of the shapes: classifying the surfaces has none of it.
    void meshProblem(const std::string& what, const scene::SourceLoc& loc)
    {
        _meshProblems.push_back(_result.problems.size());
        problem(what, loc);
    }

    /// The problems meshProblem() reported, by index into the result's, in order.
    const std::vector<std::size_t>& meshProblems() const { return _meshProblems; }

private:
    /// A CSG inside this one, evaluated once in its own coordinates and then copied under each
    /// instance's matrix: `object { Declared }` is as common inside CSG as outside.
    struct CachedCsg
    {
        const void* children;
        scene::Texture texture;
        Solids solids;
    };

    Solids instanceCsg(const scene::Object& object, const scene::Csg& csg, const glm::dmat4& matrix,
                       const scene::Texture& texture, const glm::dmat4& textureToRoot,
                       const Box3& bounds)
    {
        // Only infinite children: they are cut to the outer bounds, which differ each time.
        // An inherited pattern lies where its wearer is, which differs each time too.
        if (childrenBounds(csg, glm::dmat4(1.0)).empty() ||
            (!object.textured && texture.patterned()))
        {
            return evaluateCsg(object, csg, matrix, texture, textureToRoot, bounds);
        }
        const CachedCsg* cached = nullptr;
        for (const CachedCsg& c : _cache)
        {
            if (c.children == csg.children.get() && c.texture == texture)
            {
                cached = &c;
                break;
            }
        }
        if (!cached)
        {
            Solids local =
                evaluateCsg(object, csg, glm::dmat4(1.0), texture, glm::dmat4(1.0), Box3{});
            _cache.push_back({csg.children.get(), texture, std::move(local)});
            cached = &_cache.back();
        }
        // Copies of the leaves under `matrix`, and of the solids with their faces pointing at them.
        std::map<std::uint32_t, std::uint32_t> copyOf;
        const bool mirrored = glm::determinant(glm::dmat3(matrix)) < 0.0;
        Solids out;
        for (const Mesh& solid : cached->solids)
        {
            Mesh copy = solid;
            for (Vertex v : copy.vertices())
            {
                const Kernel::Point_3& p = copy.point(v);
                const glm::dvec3 q = glm::dvec3(matrix * glm::dvec4(p.x(), p.y(), p.z(), 1.0));
                copy.point(v) = Kernel::Point_3(q.x, q.y, q.z);
            }
            if (mirrored)
            {
                PMP::reverse_face_orientations(copy);
            }
            auto origin = origins(copy);
            for (Face f : copy.faces())
            {
                FaceOrigin& o = origin[f];
                auto [it, added] = copyOf.try_emplace(o.leaf, 0);
                if (added)
                {
                    Leaf leaf = _leaves[o.leaf];
                    transformMesh(leaf.mesh, matrix);
                    leaf.textureToRoot = matrix * leaf.textureToRoot;
                    it->second = static_cast<std::uint32_t>(_leaves.size());
                    _leaves.push_back(std::move(leaf));
                }
                o.leaf = it->second;
            }
            out.push_back(std::move(copy));
        }
        return out;
    }

    struct Leaf
    {
        const scene::Object* object;
        const scene::Texture* texture;
        glm::dmat4 textureToRoot; // the texture's wearer's space → the CSG's
        TriangleMesh mesh;        // in the CSG's coordinates
    };

    static glm::dvec3 interpolateNormal(const TriangleMesh& mesh,
                                        const std::array<std::uint32_t, 3>& tri,
                                        const glm::dvec3& q)
    {
        const glm::dvec3 a = mesh.positions[tri[0]];
        const glm::dvec3 b = mesh.positions[tri[1]];
        const glm::dvec3 c = mesh.positions[tri[2]];
        const glm::dvec3 n = glm::cross(b - a, c - a);
        const double area = glm::dot(n, n);
        if (!(area > 0.0))
        {
            return mesh.normals[tri[0]];
        }
        // Barycentric coordinates of q, clamped: q lies in the triangle up to rounding.
        double wa = glm::dot(glm::cross(c - b, q - b), n) / area;
        double wb = glm::dot(glm::cross(a - c, q - c), n) / area;
        double wc = 1.0 - wa - wb;
        wa = std::max(wa, 0.0);
        wb = std::max(wb, 0.0);
        wc = std::max(wc, 0.0);
        const glm::dvec3 blended =
            wa * mesh.normals[tri[0]] + wb * mesh.normals[tri[1]] + wc * mesh.normals[tri[2]];
        const double length = glm::length(blended);
        return length > 0.0 ? blended / length : mesh.normals[tri[0]];
    }

    /// A polynomial's inside as a closed mesh in its own coordinates: cut to its own region and
    /// to `bounds` (the CSG's finite children, in root coordinates, grown a little so that the
    /// cut lies outside them).
    TriangleMesh polynomialSolid(const scene::Object& object, const scene::Polynomial& polynomial,
                                 const glm::dmat4& matrix, const Box3& bounds)
    {
        SearchRegion region = regionOf(object);
        if (!bounds.empty())
        {
            const glm::dmat4 toObject = glm::inverse(matrix);
            const glm::dvec3 margin = 0.05 * (bounds.hi - bounds.lo) + glm::dvec3(1e-6);
            const glm::dvec3 lo = bounds.lo - margin;
            const glm::dvec3 hi = bounds.hi + margin;
            limitRegion(region, movedBox(lo, hi, toObject));
        }
        PolynomialMesh result =
            tessellatePolynomial(polynomial, region, _tessellation.implicitCells, true);
        if (result.cutAtLimit)
        {
            // The surface classification may find the finite part the CSG keeps.
            meshProblem(polynomial.keyword + " reaching infinity (cut " +
                            std::to_string(static_cast<int>(polynomialSearchLimit)) +
                            " units from its origin)",
                        object.loc);
        }
        return std::move(result.mesh);
    }

    /// The half-space inside `plane` (the side its normal points away from), as a box whose
    /// top face lies in the plane and which holds `bounds` with room to spare.
    TriangleMesh halfSpaceBox(const scene::Plane& plane, const glm::dmat4& matrix,
                              const Box3& bounds) const
    {
        glm::dvec3 centre(0.0);
        double size = 1e4;
        if (!bounds.empty())
        {
            centre = 0.5 * (bounds.lo + bounds.hi);
            size = std::max(glm::length(bounds.hi - bounds.lo), 1e-6) * 2.0;
        }
        // The plane in the CSG's coordinates.
        const glm::dvec3 pointOn =
            glm::dvec3(matrix * glm::dvec4(plane.normal * plane.distance, 1.0));
        const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(matrix)));
        const glm::dvec3 n = glm::normalize(normalMatrix * plane.normal);
        const glm::dvec3 helper =
            std::abs(n.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
        const glm::dvec3 u = glm::normalize(glm::cross(helper, n));
        const glm::dvec3 v = glm::cross(n, u);
        const glm::dvec3 origin = centre - glm::dot(centre - pointOn, n) * n;
        const double reach = size + glm::length(centre - origin);
        TriangleMesh box =
            tessellateBox(glm::dvec3(-reach, -reach, -2.0 * reach), glm::dvec3(reach, reach, 0.0));
        glm::dmat4 frame(1.0);
        frame[0] = glm::dvec4(u, 0.0);
        frame[1] = glm::dvec4(v, 0.0);
        frame[2] = glm::dvec4(n, 0.0);
        frame[3] = glm::dvec4(origin, 1.0);
        transformMesh(box, frame);
        return box;
    }

    Solids leafSolid(const scene::Object& object, TriangleMesh mesh, const glm::dmat4& matrix,
                     const scene::Texture& texture, const glm::dmat4& textureToRoot)
    {
        transformMesh(mesh, matrix);
        const auto leafIndex = static_cast<std::uint32_t>(_leaves.size());
        Mesh solid;
        auto origin = origins(solid);
        std::map<std::array<double, 3>, Vertex> welded;
        std::vector<Vertex> vertexOf;
        for (const glm::dvec3& p : mesh.positions)
        {
            auto [it, added] = welded.try_emplace({p.x, p.y, p.z});
            if (added)
            {
                it->second = solid.add_vertex(Kernel::Point_3(p.x, p.y, p.z));
            }
            vertexOf.push_back(it->second);
        }
        for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
        {
            const auto& t = mesh.triangles[i];
            const Face f = solid.add_face(vertexOf[t[0]], vertexOf[t[1]], vertexOf[t[2]]);
            if (f == Mesh::null_face())
            {
                meshProblem(std::string(scene::shapeKeyword(object.shape)) +
                                " inside CSG (its mesh does not close)",
                            object.loc);
                return {};
            }
            origin[f] = {leafIndex, static_cast<std::uint32_t>(i)};
        }
        _leaves.push_back({&object, &texture, textureToRoot, std::move(mesh)});
        // Past the deadline no boolean runs (combine() refuses), so the costly check of the
        // corefinement's preconditions has nothing left to protect (stackergold.pov: 319
        // differences of isosurfaces spent most of their time here).
        const bool pastDeadline = std::chrono::steady_clock::now() > _deadline;
        if (!pastDeadline && !isValidSolid(solid))
        {
            meshProblem(std::string(scene::shapeKeyword(object.shape)) +
                            " inside CSG (degenerate or self-intersecting)",
                        object.loc);
            return {};
        }
        Solids out;
        out.push_back(std::move(solid));
        return out;
    }

public:
    Solids evaluateCsg(const scene::Object& object, const scene::Csg& csg, const glm::dmat4& matrix,
                       const scene::Texture& texture, const glm::dmat4& textureToRoot,
                       const Box3& outerBounds)
    {
        const auto& children = *csg.children;
        // Infinite children are cut to what the finite ones can show.
        Box3 bounds = childrenBounds(csg, matrix);
        if (bounds.empty())
        {
            bounds = outerBounds;
        }
        const bool unite = csg.kind == scene::CsgKind::Union || csg.kind == scene::CsgKind::Merge;
        std::vector<Solids> positive;
        Solids negative;
        for (std::size_t i = 0; i < children.size(); ++i)
        {
            const scene::Object& child = children[i];
            const std::size_t problemsBefore = _result.problems.size();
            Solids solids = evaluate(child, matrix, texture, textureToRoot, bounds);
            if (solids.empty() && _result.problems.size() > problemsBefore)
            {
                // Said already; leaving it out is the nearest to what was meant, except for a
                // difference's first child, without which nothing is left.
                if (csg.kind == scene::CsgKind::Difference && i == 0)
                {
                    return {};
                }
                continue;
            }
            bool keep = csg.kind != scene::CsgKind::Difference || i == 0;
            if (child.inverse)
            {
                keep = !keep;
            }
            if (!keep && unite)
            {
                problem("inverse inside union", child.loc);
                keep = true;
            }
            if (keep)
            {
                positive.push_back(std::move(solids));
            }
            else
            {
                for (Mesh& m : solids)
                {
                    negative.push_back(std::move(m));
                }
            }
        }
        if (positive.empty())
        {
            if (!negative.empty())
            {
                problem(std::string(scene::shapeKeyword(object.shape)) + " of only inverse objects",
                        object.loc);
            }
            return {};
        }
        Solids result = std::move(positive.front());
        for (std::size_t i = 1; i < positive.size(); ++i)
        {
            if (unite)
            {
                for (Mesh& m : positive[i])
                {
                    result.push_back(std::move(m));
                }
                continue;
            }
            if (result.size() * positive[i].size() > maxPiecePairs)
            {
                meshProblem(std::string(scene::shapeKeyword(object.shape)) +
                                " of two unions with too many pieces (drawn approximately)",
                            object.loc);
                continue;
            }
            Solids next;
            for (const Mesh& a : result)
            {
                for (const Mesh& b : positive[i])
                {
                    if (!CGAL::do_overlap(PMP::bbox(a), PMP::bbox(b)))
                    {
                        continue; // nothing in common
                    }
                    Mesh piece = a;
                    if (combine(piece, b, Operation::Intersection, object) && !piece.is_empty())
                    {
                        next.push_back(std::move(piece));
                    }
                }
            }
            result = std::move(next);
        }
        for (Mesh& piece : result)
        {
            for (Mesh& cut : negative)
            {
                if (CGAL::do_overlap(PMP::bbox(piece), PMP::bbox(cut)))
                {
                    combine(piece, cut, Operation::Difference, object);
                }
            }
        }
        return result;
    }

private:
    enum class Operation
    {
        Intersection,
        Difference
    };

    /// Corefinement's preconditions (unchecked by CGAL in release builds, where breaking them
    /// crashes): closed, free of degenerate and self-intersecting faces, bounding a volume.
    static bool isValidSolid(const Mesh& mesh)
    {
        if (mesh.is_empty() || !CGAL::is_closed(mesh))
        {
            return false;
        }
        for (Face f : mesh.faces())
        {
            if (PMP::is_degenerate_triangle_face(f, mesh))
            {
                return false;
            }
        }
        return !PMP::does_self_intersect(mesh) && PMP::does_bound_a_volume(mesh);
    }

    /// a ∩ b or a − b into a; false when CGAL cannot (a child self-intersects, two surfaces
    /// only touch ...): it says so, and a is kept as it was, the closest it has.
    bool combine(Mesh& a, const Mesh& b, Operation operation, const scene::Object& object)
    {
        if (std::chrono::steady_clock::now() > _deadline)
        {
            problem("CSG beyond the build's time limit (csg_seconds; drawn approximately)",
                    object.loc);
            return false;
        }
        // Rounded intersection points can leave an earlier result with slivers that break
        // corefinement's preconditions (CGAL crashes on them rather than fail): check first.
        bool ok = isValidSolid(a) && isValidSolid(b);
        Mesh out;
        if (ok)
        {
            // Corefinement refines both inputs in place, also when it then fails: copies.
            Mesh first = a;
            Mesh second = b;
            origins(out);
            OriginVisitor visitor;
            try
            {
                const auto np = PMP::parameters::visitor(visitor);
                ok = operation == Operation::Intersection
                         ? PMP::corefine_and_compute_intersection(first, second, out, np)
                         : PMP::corefine_and_compute_difference(first, second, out, np);
                if (ok)
                {
                    PMP::remove_degenerate_faces(out); // the slivers, for the next boolean
                }
            }
            catch (const std::exception&)
            {
                ok = false;
            }
        }
        if (ok)
        {
            a = std::move(out);
            return true;
        }
        meshProblem(std::string(scene::shapeKeyword(object.shape)) +
                        " of shapes that self-intersect or only touch (drawn approximately)",
                    object.loc);
        return false;
    }

    const Tessellation& _tessellation;
    CsgResult& _result;
    std::chrono::steady_clock::time_point _deadline;
    std::vector<Leaf> _leaves;
    std::deque<CachedCsg> _cache;     // a deque: pointers to its elements stay valid
    std::vector<std::size_t> _partOf; // leaf → its part in the result
    std::vector<std::size_t> _meshProblems;
};

} // namespace

CsgResult evaluateCsg(const scene::Object& object, const scene::Texture& texture,
                      const Tessellation& tessellation,
                      std::chrono::steady_clock::time_point deadline)
{
    CsgResult result;
    CsgEvaluator evaluator(tessellation, result, deadline);
    // The object's own transform is left to the scene graph: evaluate in its coordinates.
    Solids solids = evaluator.evaluateCsg(object, std::get<scene::Csg>(object.shape),
                                          glm::dmat4(1.0), texture, glm::dmat4(1.0), {});
    for (Mesh& solid : solids)
    {
        evaluator.collect(solid);
    }
    // Where the meshes failed (a child that self-intersects or does not close, surfaces that
    // only touch, a clipped child), the surfaces classified by the shapes' own inside tests
    // give the exact image instead.
    const std::vector<std::size_t>& failed = evaluator.meshProblems();
    if (!failed.empty())
    {
        if (std::optional<std::vector<CsgPart>> parts = classifyCsg(object, texture, tessellation))
        {
            result.parts = std::move(*parts);
            for (auto i = failed.rbegin(); i != failed.rend(); ++i)
            {
                result.problems.erase(result.problems.begin() + static_cast<std::ptrdiff_t>(*i));
            }
        }
    }
    return result;
}

} // namespace osgPov::builder
