// SPDX-License-Identifier: MIT
#include "CsgClassify.h"

#include "ClipMesh.h"
#include "CsgExtent.h"
#include "PolynomialMesh.h"

#include "scene/Intersect.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <functional>

namespace osgPov::builder
{

namespace
{

/// Farther than this from the origin a CSG's region is taken to reach infinity: POV-Ray sees
/// nothing past 10^7 along a camera ray.
constexpr double extentLimit = 1e7;

/// Where a surface point (in the root CSG's coordinates) survives the CSGs above its leaf.
using Keep = std::function<bool(const glm::dvec3&)>;

struct Leaf
{
    const scene::Object* object = nullptr;
    const scene::Texture* texture = nullptr;
    glm::dmat4 textureToRoot{1.0};
    glm::dmat4 toRoot{1.0};
    bool inverted = false; // its inside is outside: the surface is seen from its other side
    Keep keep;
};

class Classifier
{
public:
    Classifier(const Tessellation& tessellation, std::optional<GridBox> extent, bool finiteCut)
        : _tessellation(tessellation), _extent(extent), _finiteCut(finiteCut)
    {
    }

    /// Collects the leaves under `object`, whose parent's coordinates map to the root's by
    /// `parentToRoot`, each with the test its surface must pass.
    void collect(const scene::Object& object, const glm::dmat4& parentToRoot, bool flip,
                 const scene::Texture& inherited, const glm::dmat4& inheritedToRoot,
                 const Keep& keepAbove)
    {
        const scene::Texture& texture = object.textured ? object.texture : inherited;
        const glm::dmat4 toRoot = parentToRoot * object.transform.matrix;
        const glm::dmat4 textureToRoot = object.textured ? toRoot : inheritedToRoot;
        const bool inverted = object.inverse != flip;
        // Its own clipped_by: only what lies inside it, in its own coordinates.
        const glm::dmat4 rootToOwn = glm::inverse(toRoot);
        Keep keep = keepAbove;
        if (object.clippedBy)
        {
            keep = [keepAbove, rootToOwn, &object](const glm::dvec3& p) {
                return keepAbove(p) &&
                       scene::insideClip(object, glm::dvec3(rootToOwn * glm::dvec4(p, 1.0)));
            };
        }
        const auto* csg = std::get_if<scene::Csg>(&object.shape);
        if (!csg)
        {
            _leaves.push_back({&object, &texture, textureToRoot, toRoot, inverted, keep});
            return;
        }
        if (!csg->children)
        {
            return;
        }
        const std::vector<scene::Object>& children = *csg->children;
        const scene::CsgRule rule = scene::csgRuleFor(csg->kind, inverted);
        const auto flipOf = [rule](std::size_t i)
        { return i == 0 ? rule.flipFirst : rule.flipRest; };
        for (std::size_t i = 0; i < children.size(); ++i)
        {
            Keep childKeep = keep;
            if (rule.keep != scene::CsgRule::Keep::All)
            {
                const bool insideOthers = rule.keep == scene::CsgRule::Keep::InsideOthers;
                childKeep =
                    [keep, rootToOwn, &children, i, insideOthers, flipOf](const glm::dvec3& p)
                {
                    if (!keep(p))
                    {
                        return false;
                    }
                    const glm::dvec3 own(rootToOwn * glm::dvec4(p, 1.0));
                    for (std::size_t j = 0; j < children.size(); ++j)
                    {
                        if (j != i &&
                            scene::insideInverted(children[j], own, flipOf(j)) != insideOthers)
                        {
                            return false;
                        }
                    }
                    return true;
                };
            }
            collect(children[i], toRoot, flipOf(i), texture, textureToRoot, childKeep);
        }
    }

    std::optional<std::vector<CsgPart>> parts()
    {
        // The finite leaves' meshes first: where the CSG has no finite extent of its own,
        // their box is where the planes' patches and the polynomials' surfaces must reach.
        std::vector<TriangleMesh> meshes(_leaves.size());
        glm::dvec3 lo(HUGE_VAL);
        glm::dvec3 hi(-HUGE_VAL);
        for (std::size_t i = 0; i < _leaves.size(); ++i)
        {
            const scene::Object& object = *_leaves[i].object;
            if (reachesInfinity(object))
            {
                if (!_extent && !_finiteCut)
                {
                    return std::nullopt; // a plane of a union reaches past its finite parts
                }
                continue;
            }
            meshes[i] = tessellate(object.shape, _tessellation);
            if (meshes[i].triangles.empty())
            {
                return std::nullopt;
            }
            transformMesh(meshes[i], _leaves[i].toRoot);
            for (const auto& t : meshes[i].triangles)
            {
                for (const std::uint32_t v : t)
                {
                    lo = glm::min(lo, meshes[i].positions[v]);
                    hi = glm::max(hi, meshes[i].positions[v]);
                }
            }
        }
        if (_extent)
        {
            lo = _extent->lo;
            hi = _extent->hi;
        }
        if (!(lo.x <= hi.x))
        {
            return std::nullopt; // nothing finite to cut
        }
        const glm::dvec3 margin = 0.01 * (hi - lo) + 1e-9;
        lo -= margin;
        hi += margin;
        std::vector<CsgPart> parts;
        for (std::size_t i = 0; i < _leaves.size(); ++i)
        {
            const Leaf& leaf = _leaves[i];
            if (const auto* plane = std::get_if<scene::Plane>(&leaf.object->shape))
            {
                meshes[i] = planePatch(*plane, boxInOwn(lo, hi, leaf.toRoot));
                transformMesh(meshes[i], leaf.toRoot);
            }
            else if (const auto* polynomial = std::get_if<scene::Polynomial>(&leaf.object->shape))
            {
                // Its surface alone (the classification cuts it), within its own bounds.
                SearchRegion region = regionOf(*leaf.object);
                limitRegion(region, boxInOwn(lo, hi, leaf.toRoot));
                meshes[i] =
                    tessellatePolynomial(*polynomial, region, _tessellation.implicitCells, false)
                        .mesh;
                transformMesh(meshes[i], leaf.toRoot);
            }
            TriangleMesh& mesh = meshes[i];
            if (leaf.inverted)
            {
                for (auto& t : mesh.triangles)
                {
                    std::swap(t[1], t[2]);
                }
                for (glm::dvec3& n : mesh.normals)
                {
                    n = -n;
                }
            }
            // Cut finely enough that a curved sibling's edge is followed closely.
            clipMesh(mesh, leaf.keep, glm::length(hi - lo) / 48.0);
            if (!mesh.triangles.empty())
            {
                parts.push_back({leaf.object, leaf.texture, leaf.textureToRoot, std::move(mesh)});
            }
        }
        return parts;
    }

private:
    /// Planes and polynomials: meshed only within the box the CSG gives them.
    static bool reachesInfinity(const scene::Object& object)
    {
        return std::holds_alternative<scene::Plane>(object.shape) ||
               std::holds_alternative<scene::Polynomial>(object.shape);
    }

    /// The root box lo..hi in a leaf's own coordinates (the box of its corners there).
    static GridBox boxInOwn(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dmat4& toRoot)
    {
        return movedBox(lo, hi, glm::inverse(toRoot));
    }

    const Tessellation& _tessellation;
    std::optional<GridBox> _extent;
    /// Without an extent, planes and polynomials may be cut to the finite leaves' box: an
    /// intersection or a difference keeps nothing of them past its finite parts.
    bool _finiteCut = false;
    std::vector<Leaf> _leaves;
};

} // namespace

std::optional<std::vector<CsgPart>> classifyCsg(const scene::Object& object,
                                                const scene::Texture& texture,
                                                const Tessellation& tessellation)
{
    // The extent the CSG's own planes, boxes and bounds close, if they do (an intersection
    // of planes has nothing else to cut them to).
    const scene::CsgKind kind = std::get<scene::Csg>(object.shape).kind;
    Classifier classifier(tessellation, csgExtent(object, object.transform.inverse, extentLimit),
                          kind == scene::CsgKind::Intersection ||
                              kind == scene::CsgKind::Difference);
    // The root's own transform is the scene graph's: its coordinates are the root's.
    classifier.collect(object, object.transform.inverse, false, texture, glm::dmat4(1.0),
                       [](const glm::dvec3&) { return true; });
    return classifier.parts();
}

} // namespace osgPov::builder
