// SPDX-License-Identifier: MIT
#include "SceneBuilder.h"

#include "ClipMesh.h"
#include "CsgExtent.h"
#include "CsgClassify.h"
#include "Convert.h"
#include "CsgMesh.h"
#include "FunctionShader.h"
#include "PolynomialMesh.h"
#include "ProjectionRays.h"
#include "scene/ImageMap.h"
#include "scene/Intersect.h"
#include "scene/OutputEncoding.h"
#include "scene/Overloaded.h"

#include <osg/Geode>
#include <osg/MatrixTransform>
#include <osg/ValueObject>
#include <osgShadow/ShadowedScene>
#include <osgShadowExt/ShadowAtlas>

#include <glm/trigonometric.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <variant>

namespace osgPov::builder
{

namespace
{

/// Whether anything behind can show through the pigment (a filter or transmit anywhere in it).
bool pigmentSeeThrough(const scene::Pigment& pigment)
{
    const auto clear = [](const scene::Color& c) { return c.filter != 0.0 || c.transmit != 0.0; };
    if (!pigment.pattern)
    {
        return clear(pigment.color);
    }
    return std::any_of(pigment.pattern->colorMap.begin(), pigment.pattern->colorMap.end(),
                       [&](const scene::ColorMapEntry& e) { return clear(e.color); }) ||
           std::any_of(pigment.pattern->list.begin(), pigment.pattern->list.end(), clear);
}

/// Whether some leaf under `object` is seen through (its own texture or the one it inherits);
/// counts the leaves in `leaves`.
bool leafSeenThrough(const scene::Object& object, const scene::Texture& inherited, int& leaves)
{
    const scene::Texture& texture = object.textured ? object.texture : inherited;
    if (const auto* csg = std::get_if<scene::Csg>(&object.shape))
    {
        bool any = false;
        if (csg->children)
        {
            for (const scene::Object& child : *csg->children)
            {
                any = leafSeenThrough(child, texture, leaves) || any;
            }
        }
        return any;
    }
    ++leaves;
    return pigmentSeeThrough(texture.pigment);
}

/// A see-through merge with more leaves than this is drawn as a union (its inner surfaces
/// shown): every leaf's surface is tested against all the others.
constexpr int maxClassifiedMergeLeaves = 64;

/// Whether the texture, a layer of it or an entry of its checker or map reflects.
bool textureReflects(const scene::Texture& texture)
{
    const auto any = [](const std::vector<scene::TextureRef>& textures)
    {
        return std::any_of(textures.begin(), textures.end(),
                           [](const scene::TextureRef& t) { return textureReflects(*t); });
    };
    return texture.finish.reflects() || any(texture.layers) ||
           (texture.list && any(texture.list->entries));
}

/// Whether the object, or a CSG child that wears its own texture or the object's, reflects.
bool reflectsAnywhere(const scene::Object& object, const scene::Texture* inherited = nullptr)
{
    const scene::Texture* texture = object.textured || !inherited ? &object.texture : inherited;
    if (const auto* csg = std::get_if<scene::Csg>(&object.shape))
    {
        return std::any_of(csg->children->begin(), csg->children->end(),
                           [&](const scene::Object& child)
                           { return reflectsAnywhere(child, texture); });
    }
    // A mesh's triangles may wear textures of their own (mesh2's texture_list).
    const auto* mesh = std::get_if<scene::Mesh>(&object.shape);
    if (mesh && mesh->data &&
        std::any_of(mesh->data->textures.begin(), mesh->data->textures.end(),
                    [](const scene::Texture& t) { return textureReflects(t); }))
    {
        return true;
    }
    return textureReflects(*texture);
}

/// The atmospheric media: the `media {}` statements, in order, and the items they came from.
std::vector<scene::Media> atmosphereOf(const scene::Scene& scene,
                                       std::set<const scene::GenericItem*>& items)
{
    std::vector<scene::Media> atmosphere;
    for (const scene::GenericItemRef& item : scene.unrendered)
    {
        if (item->keyword == "media" && !item->supplementsTyped)
        {
            scene::addMedia(*item, atmosphere);
            items.insert(item.get());
        }
    }
    return atmosphere;
}

/// Gives `object` and its CSG children `value` in `map`.
template <typename T>
void registerTree(const scene::Object& object, const T& value,
                  std::map<const scene::Object*, T>& map)
{
    map[&object] = value;
    if (const auto* csg = std::get_if<scene::Csg>(&object.shape))
    {
        for (const scene::Object& child : *csg->children)
        {
            registerTree(child, value, map);
        }
    }
}

/// Gives `object`'s interior to it and its CSG children, whose own interiors replace it in
/// their trees.
void registerInteriors(const scene::Object& object,
                       std::map<const scene::Object*, scene::Interior>& interiors)
{
    if (const std::optional<scene::Interior> interior = scene::interiorOf(object))
    {
        registerTree(object, *interior, interiors);
    }
    if (const auto* csg = std::get_if<scene::Csg>(&object.shape))
    {
        for (const scene::Object& child : *csg->children)
        {
            registerInteriors(child, interiors);
        }
    }
}

/// An object that gets cube mirrors of its own: a top-level one, or a refracting child of a
/// top-level union, placed in world space.
struct CubeUnit
{
    const scene::Object* object = nullptr;
    scene::Object placed; ///< with its world transform
    const scene::Texture* texture = nullptr;
    bool child = false;
    scene::Transform parent; ///< a child's parent's world transform
};

/// The objects that get mirrors of their own (CubeUnit), in the scene's order.
std::vector<CubeUnit>
mirrorUnits(const scene::Scene& scene,
            const std::function<bool(const scene::Object&, const scene::Texture&)>& refracting)
{
    // Each top-level object, then the refracting children of its unions: a glass inside a
    // union bends through its own cubes. A union without bounds (a floor among its children)
    // gets no cube: each of its children is one then. Only through unions whose children no
    // other instance shares, placed in world space.
    std::vector<CubeUnit> units;
    // How many placed objects share each list of children (`object { Declared }` copies do).
    std::map<const std::vector<scene::Object>*, int> instances;
    const std::function<void(const scene::Object&)> countInstances =
        [&](const scene::Object& object)
    {
        if (const auto* csg = std::get_if<scene::Csg>(&object.shape))
        {
            if (++instances[csg->children.get()] == 1)
            {
                for (const scene::Object& child : *csg->children)
                {
                    countInstances(child);
                }
            }
        }
    };
    for (const scene::Object& object : scene.objects)
    {
        countInstances(object);
    }
    const auto openUnion = [&](const scene::Object& object)
    {
        const auto* csg = std::get_if<scene::Csg>(&object.shape);
        return csg && csg->kind == scene::CsgKind::Union && instances[csg->children.get()] == 1;
    };
    const auto unbounded = [](const scene::Object& placed)
    {
        const scene::Bounds b = scene::worldBounds(placed);
        return !(glm::length(0.5 * (b.max - b.min)) < scene::infiniteBound);
    };
    const std::function<void(const scene::Object&, const scene::Transform&, const scene::Texture&,
                             bool)>
        addChildren = [&](const scene::Object& parent, const scene::Transform& placed,
                          const scene::Texture& texture, bool every)
    {
        for (const scene::Object& child : *std::get<scene::Csg>(parent.shape).children)
        {
            const scene::Texture& worn = child.textured ? child.texture : texture;
            scene::Transform world = child.transform;
            world.append(placed);
            CubeUnit unit{&child, child, &worn, true, placed};
            unit.placed.transform = world;
            const bool refracts = refracting(child, worn);
            const bool open = openUnion(child);
            if (!child.noImage && (refracts || (every && !(open && unbounded(unit.placed)))))
            {
                units.push_back(std::move(unit));
                if (!refracts && open)
                {
                    addChildren(child, world, worn, false);
                }
            }
            else if (open)
            {
                addChildren(child, world, worn, every);
            }
        }
    };
    // Each child's cubes render the whole scene again: past a few of them (a stack of glass
    // blocks, advanced/blocks/stackertransp, took more than 120 s to build) the unions stay
    // whole, as top-level objects.
    constexpr std::size_t maxChildUnits = 8;
    for (const bool split : {true, false})
    {
        units.clear();
        for (const scene::Object& object : scene.objects)
        {
            const bool open = split && openUnion(object);
            if (open && unbounded(object))
            {
                addChildren(object, object.transform, object.texture, true);
                continue;
            }
            units.push_back({&object, scene::Object{}, &object.texture, false, {}});
            if (open && !refracting(object, object.texture))
            {
                addChildren(object, object.transform, object.texture, false);
            }
        }
        const auto children =
            std::count_if(units.begin(), units.end(),
                          [&](const CubeUnit& u)
                          {
                              // the children that get mirrors of their own
                              return u.child && (reflectsAnywhere(*u.object, u.texture) ||
                                                 refracting(*u.object, *u.texture));
                          });
        if (static_cast<std::size_t>(children) <= maxChildUnits)
        {
            break;
        }
    }
    return units;
}

} // namespace

using scene::Overloaded;

namespace
{

/// POV-Ray's keyword of a projection that no matrix draws.
std::string projectionKeyword(scene::Camera::Type type)
{
    using Type = scene::Camera::Type;
    switch (type)
    {
    case Type::Fisheye:
        return "fisheye";
    case Type::UltraWideAngle:
        return "ultra_wide_angle";
    case Type::Omnimax:
        return "omnimax";
    case Type::Panoramic:
        return "panoramic";
    case Type::Cylinder1:
        return "cylinder 1";
    case Type::Cylinder2:
        return "cylinder 2";
    case Type::Cylinder3:
        return "cylinder 3";
    case Type::Cylinder4:
        return "cylinder 4";
    case Type::Spherical:
        return "spherical";
    case Type::Mesh:
        return "mesh_camera";
    case Type::Perspective:
        return "perspective";
    case Type::Orthographic:
        break;
    }
    return "orthographic";
}

/// Node mask bits: the camera draws what has receivesShadowMask, shadow maps what has
/// castsShadowMask (osgShadow's convention). Nodes default to every bit.
constexpr unsigned receivesShadowMask = 0x1;
constexpr unsigned castsShadowMask = 0x2;
/// Transparent casters: they filter the light instead of blocking it (ShadowAtlas).
constexpr unsigned transmitsShadowMask = 0x4;

} // namespace

SceneBuilder::SceneBuilder(const BuildOptions& options, scene::DiagnosticSink& diagnostics)
    : _options(options), _diagnostics(diagnostics), _materials(new osgPovMaterial::MaterialLibrary)
{
}

namespace
{

/// A plane of the scene in world space: its unit normal n (xyz) and w = d with n·p = d.
glm::dvec4 worldPlane(const scene::Object& object, const scene::Plane& plane)
{
    const glm::dvec3 n = glm::normalize(object.transform.normal(plane.normal));
    const glm::dvec3 onPlane = object.transform.point(plane.normal * plane.distance /
                                                      glm::dot(plane.normal, plane.normal));
    return glm::dvec4(n, glm::dot(n, onPlane));
}

/// The world box of what `object` draws, nullopt where it reaches infinity. POV-Ray bounds an
/// intersection of planes (objectmods/thingy.inc's pyramid) by an infinite box, and a scale
/// of 0.4 leaves that box "finite" at 4·10^9: a CSG's box that large is the one its planes
/// and children close, or infinite. A box POV-Ray calls infinite stays so (the unbounded
/// casters' path): closing it by tessellating its polynomials lost objects/quartic/helix's
/// shadows (43.63 → 29.06 dB).
std::optional<scene::Bounds> drawnBox(const scene::Object& object)
{
    constexpr double farthest = 1e7; // POV-Ray's rays end there
    const scene::Bounds b = scene::worldBounds(object);
    double reach = 0.0;
    for (int a = 0; a < 3; ++a)
    {
        reach = std::max({reach, std::abs(b.min[a]), std::abs(b.max[a])});
    }
    if (scene::isFinite(b) &&
        (reach < farthest || !std::holds_alternative<scene::Csg>(object.shape)))
    {
        return b;
    }
    if (!scene::isFinite(b) || !std::holds_alternative<scene::Csg>(object.shape))
    {
        return std::nullopt;
    }
    const std::optional<GridBox> closed = csgExtent(object, glm::dmat4(1.0), farthest);
    if (!closed)
    {
        return std::nullopt;
    }
    return scene::Bounds{closed->lo, closed->hi};
}

/// How far `light` is from an unbounded caster: from a plane, from the nearest part of a union
/// or merge (a finite part: its box); 0 where it is not known.
double unboundedCasterDistance(const scene::Object& object, const glm::dvec3& light)
{
    if (const auto* plane = std::get_if<scene::Plane>(&object.shape))
    {
        const glm::dvec4 p = worldPlane(object, *plane);
        return std::abs(glm::dot(glm::dvec3(p), light) - p.w);
    }
    const auto* csg = std::get_if<scene::Csg>(&object.shape);
    if (!csg || !csg->children ||
        (csg->kind != scene::CsgKind::Union && csg->kind != scene::CsgKind::Merge))
    {
        return 0.0;
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (const scene::Object& child : *csg->children)
    {
        scene::Object placed = child;
        placed.transform.append(object.transform);
        const std::optional<scene::Bounds> b = drawnBox(placed);
        nearest = std::min(nearest, b ? glm::length(light - glm::clamp(light, b->min, b->max))
                                      : unboundedCasterDistance(placed, light));
    }
    return nearest;
}

/// The distance from `eye` to the nearest finite object's box that does not hold the eye, or
/// to the nearest plane, infinity when there is none.
double nearestObject(const scene::Scene& scene, const glm::dvec3& eye)
{
    double nearest = std::numeric_limits<double>::infinity();
    for (const scene::Object& object : scene.objects)
    {
        if (const auto* plane = std::get_if<scene::Plane>(&object.shape))
        {
            // Its box is a small one at its centre point, but every point of it may be in
            // view: the eye's own distance to it bounds how near it comes (a plane through
            // the eye is seen edge-on: nothing of it to keep).
            const glm::dvec4 p = worldPlane(object, *plane);
            const double height = std::abs(glm::dot(glm::dvec3(p), eye) - p.w);
            if (height > 0.0)
            {
                nearest = std::min(nearest, height);
            }
            continue;
        }
        const scene::Bounds b = scene::worldBounds(object);
        const glm::dvec3 size = b.max - b.min;
        if (!(glm::max(size.x, glm::max(size.y, size.z)) < scene::infiniteBound))
        {
            continue; // planes and other infinite objects: the scene's sphere holds them
        }
        const glm::dvec3 outside = glm::max(glm::max(b.min - eye, eye - b.max), glm::dvec3(0.0));
        if (outside != glm::dvec3(0.0))
        {
            nearest = std::min(nearest, glm::length(outside));
            continue;
        }
        // An object around the eye reaches its bounds, so some of it lies as near as their
        // nearest face (advanced/bwstripe.pov wraps the camera in a sphere of radius 0.001;
        // objects/csg/hfclip.pov's sky sphere of radius 10^5 leaves the others to decide).
        const glm::dvec3 inside = glm::min(eye - b.min, b.max - eye);
        const double face = std::min({inside.x, inside.y, inside.z});
        if (face > 0.0)
        {
            nearest = std::min(nearest, face);
        }
    }
    return nearest;
}

/// The first hits of a grid of 16 × 12 rays through the view (as a perspective camera casts
/// them), each normal turned to its ray.
std::vector<scene::Hit> viewHits(const scene::Scene& scene, const scene::CameraRays& rays)
{
    std::vector<const scene::Object*> traced;
    for (const scene::Object& object : scene.objects)
    {
        if (!scene::unsupportedPart(object, scene::Query::Trace))
        {
            traced.push_back(&object);
        }
    }
    std::vector<scene::Hit> hits;
    constexpr int columns = 16;
    constexpr int rows = 12;
    for (int row = 0; row < rows; ++row)
    {
        for (int column = 0; column < columns; ++column)
        {
            scene::Ray ray;
            ray.origin = rays.location;
            ray.direction = rays.direction + ((column + 0.5) / columns - 0.5) * rays.right +
                            (0.5 - (row + 0.5) / rows) * rays.up;
            std::optional<scene::Hit> first;
            for (const scene::Object* object : traced)
            {
                std::optional<scene::Hit> hit = scene::intersect(*object, ray);
                if (hit && (!first || hit->distance < first->distance))
                {
                    first = hit;
                }
            }
            if (first)
            {
                if (glm::dot(first->normal, ray.direction) > 0.0)
                {
                    first->normal = -first->normal;
                }
                hits.push_back(*first);
            }
        }
    }
    return hits;
}

/// The value at `share` of the way through `values` (reordered).
double quantileOf(std::vector<double>& values, double share)
{
    const auto at = values.begin() + static_cast<std::ptrdiff_t>(share * (values.size() - 1));
    std::nth_element(values.begin(), at, values.end());
    return *at;
}

/// How far a probe sits off the surfaces of `hits`: a quarter of the middle of their three
/// sizes (10th to 90th percentile, axis by axis).
double liftOf(const std::vector<const scene::Hit*>& hits)
{
    std::vector<double> values(hits.size());
    glm::dvec3 size{0.0};
    for (int axis = 0; axis < 3; ++axis)
    {
        for (std::size_t i = 0; i < hits.size(); ++i)
        {
            values[i] = hits[i]->point[axis];
        }
        size[axis] = quantileOf(values, 0.9) - quantileOf(values, 0.1);
    }
    return 0.25 * std::max(std::min(size.x, size.y), std::min(std::max(size.x, size.y), size.z));
}

/// The point of `hits` a probe gathers from: each point lifted off its surface, along its
/// normal, by `lift`; the median, axis by axis, of the lifted points (a sky sphere's far hits
/// are left out while fewer than half the rays reach it).
glm::dvec3 liftedMedian(const std::vector<const scene::Hit*>& hits, double lift)
{
    std::vector<double> values(hits.size());
    glm::dvec3 centre(0.0);
    for (int axis = 0; axis < 3; ++axis)
    {
        for (std::size_t i = 0; i < hits.size(); ++i)
        {
            values[i] = hits[i]->point[axis] + lift * hits[i]->normal[axis];
        }
        centre[axis] = quantileOf(values, 0.5);
    }
    return centre;
}

/// The hits split into up to `count` groups of nearby points (k-means from the farthest-point
/// seeds, ten rounds); every group but the first holds at least 16 hits.
std::vector<std::vector<const scene::Hit*>> hitGroups(const std::vector<scene::Hit>& hits,
                                                      int count)
{
    const int k = std::clamp(static_cast<int>(hits.size() / 16), 1, std::max(count, 1));
    std::vector<glm::dvec3> seeds{hits[hits.size() / 2].point};
    while (static_cast<int>(seeds.size()) < k)
    {
        double farthest = -1.0;
        glm::dvec3 next = seeds.front();
        for (const scene::Hit& h : hits)
        {
            double nearest = HUGE_VAL;
            for (const glm::dvec3& s : seeds)
            {
                nearest = std::min(nearest, glm::length(h.point - s));
            }
            if (nearest > farthest)
            {
                farthest = nearest;
                next = h.point;
            }
        }
        seeds.push_back(next);
    }
    std::vector<std::vector<const scene::Hit*>> groups;
    for (int round = 0; round < 10; ++round)
    {
        groups.assign(seeds.size(), {});
        for (const scene::Hit& h : hits)
        {
            std::size_t best = 0;
            for (std::size_t s = 1; s < seeds.size(); ++s)
            {
                if (glm::length(h.point - seeds[s]) < glm::length(h.point - seeds[best]))
                {
                    best = s;
                }
            }
            groups[best].push_back(&h);
        }
        for (std::size_t s = 0; s < seeds.size(); ++s)
        {
            if (!groups[s].empty())
            {
                glm::dvec3 mean(0.0);
                for (const scene::Hit* h : groups[s])
                {
                    mean += h->point / static_cast<double>(groups[s].size());
                }
                seeds[s] = mean;
            }
        }
    }
    // A group of fewer than 16 hits joins the first group kept (which is kept whatever its
    // size): a probe needs surroundings to gather over.
    std::vector<std::vector<const scene::Hit*>> kept;
    for (std::vector<const scene::Hit*>& g : groups)
    {
        if (g.size() >= 16 || kept.empty())
        {
            kept.push_back(std::move(g));
        }
        else
        {
            kept.front().insert(kept.front().end(), g.begin(), g.end());
        }
    }
    return kept;
}

/// Where a scene's radiosity is gathered (osgPovMaterial::RadiosityGather): up to `count`
/// probes off the surfaces the camera sees, one for each group of nearby hits of a grid of
/// rays through the view (viewHits, hitGroups, liftOf, liftedMedian). Each then moves towards the
/// eye while it lies inside a solid object that does not hold the eye. Also the distance to the
/// nearest object's box from the probes (infinity when none).
std::vector<glm::dvec3> radiosityCentres(const scene::Scene& scene, const scene::CameraRays& rays,
                                         int count, double& nearest)
{
    const glm::dvec3 eye = rays.location;
    const std::vector<scene::Hit> hits = viewHits(scene, rays);
    std::vector<glm::dvec3> centres;
    if (hits.empty())
    {
        centres.push_back(eye + rays.direction);
    }
    else
    {
        std::vector<const scene::Hit*> all;
        for (const scene::Hit& h : hits)
        {
            all.push_back(&h);
        }
        // A group's probe sits at least half the whole view's lift off its surfaces: nearer,
        // the surface it rose from fills half its sky (radiosity/rad_def_test_37: 31.88 dB at
        // the group's own lift, 33.80 at this, 35.57 at one probe; cornell 30.11, 30.10).
        const double viewLift = liftOf(all);
        for (const std::vector<const scene::Hit*>& group : hitGroups(hits, count))
        {
            centres.push_back(liftedMedian(group, std::max(liftOf(group), 0.5 * viewLift)));
        }
    }
    // The solids that could hold a probe: those with an inside to ask, not around the eye.
    std::vector<const scene::Object*> solids;
    for (const scene::Object& object : scene.objects)
    {
        if (!scene::unsupportedPart(object, scene::Query::Inside) && !scene::patchPart(object) &&
            !scene::inside(object, eye))
        {
            solids.push_back(&object);
        }
    }
    const auto insideSolid = [&](const glm::dvec3& p)
    {
        return std::any_of(solids.begin(), solids.end(),
                           [&](const scene::Object* object) { return scene::inside(*object, p); });
    };
    nearest = std::numeric_limits<double>::infinity();
    for (glm::dvec3& centre : centres)
    {
        const glm::dvec3 start = centre;
        for (int k = 1; k < 16 && insideSolid(centre); ++k)
        {
            centre = glm::mix(start, eye, k / 16.0);
        }
        nearest = std::min(nearest, nearestObject(scene, centre));
    }
    return centres;
}

/// Whether some object other than a plane has a point farther than POV-Ray's maximum ray
/// length (10^7) from the camera; planes test it in their own program variant.
bool reachesMaxRayLength(const scene::Scene& scene, const glm::dvec3& eye)
{
    constexpr double maxRayLength = 1e7;
    for (const scene::Object& object : scene.objects)
    {
        if (std::holds_alternative<scene::Plane>(object.shape))
        {
            continue;
        }
        const scene::Bounds b = scene::worldBounds(object);
        const glm::dvec3 far = glm::max(glm::abs(b.min - eye), glm::abs(b.max - eye));
        if (!(glm::length(far) < maxRayLength))
        {
            return true;
        }
    }
    return false;
}

} // namespace

BuildResult SceneBuilder::build(const scene::Scene& scene)
{
    BuildResult result;
    _rays = scene::resolveCamera(scene.camera.value_or(scene::Camera{}));
    _rays.noiseGenerator = scene.globals.noiseGenerator;
    _rays.waveCount = scene.globals.numberOfWaves;
    resolveMeshCamera(scene);
    _shadowSettings = nullptr;
    _cameraInSolid = cameraInsideSolid(scene);
    _noiseGenerator = static_cast<scene::NoiseGenerator>(scene.globals.noiseGenerator);
    _iridWavelength = scene.globals.iridWavelength;
    _waveCount = scene.globals.numberOfWaves;
    _csgDeadline = std::chrono::steady_clock::now() +
                   std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(_options.csgSeconds));
    const scene::OutputEncoding encoding = scene::outputEncodingFor(scene);

    osgPovMaterial::SceneShading shading;
    std::set<const scene::GenericItem*> atmosphereItems;
    const std::vector<scene::Media> atmosphere = atmosphereOf(scene, atmosphereItems);
    const glm::dvec3 atmosphereExtinction = constantAtmosphereExtinction(scene, atmosphere);
    for (const scene::LightSource& light : scene.lights)
    {
        shading.lights.push_back(createLight(light));
        if (light.mediaAttenuation)
        {
            // media_attenuation: the atmosphere and the fogs on the light's way dim it (§4.8).
            shading.lights.back().extinction = toOsg(atmosphereExtinction);
            shading.lights.back().fogAttenuation = !scene.fogs.empty();
        }
    }
    shading.ambientLight = toOsg(scene.globals.ambientLight);
    shading.gammaHandling = encoding.gammaHandling;
    shading.workingGamma = static_cast<float>(encoding.powerBeforeSrgb());
    shading.workingIsSrgb = encoding.workingIsSrgb;
    shading.legacyTransparency = encoding.legacyTransparency;
    shading.rawOutput = _options.rawOutput;
    shading.farGeometry = reachesMaxRayLength(scene, _rays.location);
    shading.fogs = createFogs(scene);
    shading.noiseGenerator = static_cast<int>(_noiseGenerator);

    result.root = new osg::ClearNode;
    result.root->setName("povScene");
    result.root->setStateSet(_materials->createSceneStateSet(shading).get());
    // A missed ray sees the background, composed over black without alpha output (§8).
    const double keep = scene.version.value >= 370 ? 1.0 - scene.background.transmit : 1.0;
    const glm::dvec3 bg = scene.background.rgb * keep;
    result.root->setClearColor(osg::Vec4(encoding.encode8(bg.r) / 255.0f,
                                         encoding.encode8(bg.g) / 255.0f,
                                         encoding.encode8(bg.b) / 255.0f, 1.0f));
    result.root->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    osg::ref_ptr<osg::Node> sky;
    if (scene.skySphere)
    {
        sky = createSky(*scene.skySphere, bg, scene.version.value);
    }
    if (!sky && !shading.fogs.empty())
    {
        // The fog lies over the background too, per pixel (a ground fog's depends on the ray):
        // the background becomes a solid sky that the fog code draws over.
        osgPovMaterial::SkyParams solid;
        solid.layers.front().pigment = toOsg(bg);
        sky = _materials->createSky(solid);
    }
    if (sky)
    {
        result.root->addChild(sky.get());
    }

    // With shadows the objects sit under an osgShadow::ShadowedScene, else under the root.
    osg::ref_ptr<osg::Group> objects = createShadowedScene(scene);
    if (objects)
    {
        result.root->addChild(objects.get());
    }
    else
    {
        objects = result.root;
    }
    result.objects = objects.get();
    _anyTransparent = false;
    _maxTraceLevel = scene.globals.maxTraceLevel;
    // POV-Ray 3.7 drops ambient where radiosity gathers light; older scenes keep both (§1.3).
    _radiosityReplacesAmbient = scene.globals.radiosity && scene.version.value >= 370;
    _objectInteriors.clear();
    for (const scene::Object& object : scene.objects)
    {
        registerInteriors(object, _objectInteriors);
    }
    // Media inside the top-level spheres and boxes, drawn after the opaque surfaces. Like fog,
    // POV-Ray's media act only on rays that start outside every solid that is not hollow.
    _mediaDrawn.clear();
    _mediaShadows.clear();
    std::vector<osg::ref_ptr<osg::Node>> mediaNodes;
    if (!_cameraInSolid)
    {
        for (const scene::Object& object : scene.objects)
        {
            const std::size_t before = mediaNodes.size();
            collectMedia(object, glm::dmat4(1.0), std::nullopt, scene.lights,
                         objects != result.root, mediaNodes);
            for (std::size_t i = before; i < mediaNodes.size(); ++i)
            {
                mediaNodes[i]->setNodeMask(~(castsShadowMask | transmitsShadowMask));
            }
        }
    }
    if (!_mediaShadows.empty())
    {
        std::vector<osgPovMaterial::MediaShadowParams> shadows;
        for (const auto& [params, loc] : _mediaShadows)
        {
            shadows.push_back(params);
        }
        const unsigned kept = osgPovMaterial::MaterialLibrary::addMediaShadows(
            *result.root->getOrCreateStateSet(), shadows);
        for (std::size_t i = kept; i < _mediaShadows.size(); ++i)
        {
            warnNotRendered("light dimmed by the media of more than " +
                                std::to_string(osgPovMaterial::MaterialLibrary::maxMediaShadows) +
                                " containers (shadow rays through the first)",
                            _mediaShadows[i].second);
        }
    }
    std::vector<osg::ref_ptr<osgPovMaterial::PlanarMirror>> mirrors = createMirrors(scene);
    std::vector<osg::ref_ptr<osgPovMaterial::CubeMirror>> cubes = createCubeMirrors(scene);
    std::vector<osg::ref_ptr<osg::Node>> objectNodes;
    std::map<const scene::Object*, osg::ref_ptr<osg::Node>> topNodes;
    for (const scene::Object& object : scene.objects)
    {
        if (osg::ref_ptr<osg::Node> node = createObject(object, nullptr))
        {
            if ((!mirrors.empty() || !cubes.empty()) && object.noReflection)
            {
                osgPovMaterial::PlanarMirror::hideInMirrors(*node); // POV-Ray's rule
            }
            if (const auto own = _mirrors.find(&object); own != _mirrors.end())
            {
                own->second->hideInThisMirror(*node); // its reflected rays leave its surface
            }
            if (const auto own = _cubeMirrors.find(&object); own != _cubeMirrors.end())
            {
                own->second->hideInThisMirror(*node);
            }
            objectNodes.push_back(node);
            topNodes[&object] = node;
            objects->addChild(node.get());
        }
    }
    for (const auto& [child, node] : _cubeChildNodes)
    {
        if (const auto own = _cubeMirrors.find(child); own != _cubeMirrors.end())
        {
            own->second->hideInThisMirror(*node);
        }
        if (const auto own = _mirrors.find(child); own != _mirrors.end())
        {
            own->second->hideInThisMirror(*node);
        }
        // What its inside cube shows: the child where its parents place it.
        osg::ref_ptr<osg::MatrixTransform> placed =
            new osg::MatrixTransform(toOsg(_cubeChildren[child].matrix));
        placed->addChild(node.get());
        topNodes[child] = placed;
    }
    // Atmospheric media: the `media {}` statements, summed as one.
    if (!atmosphere.empty() && !_cameraInSolid)
    {
        const scene::SourceLoc loc = (*atmosphereItems.begin())->loc;
        if (osg::ref_ptr<osg::Node> node =
                createAtmosphere(atmosphere, scene.lights, objects != result.root, loc))
        {
            node->setNodeMask(~(castsShadowMask | transmitsShadowMask));
            mediaNodes.push_back(node);
        }
        else
        {
            atmosphereItems.clear(); // nothing drawn: warned below
        }
    }
    for (const osg::ref_ptr<osg::Node>& node : mediaNodes)
    {
        objectNodes.push_back(node);
        objects->addChild(node.get());
    }
    // What the main camera draws: the sky and every object, shadows included.
    std::vector<osg::ref_ptr<osg::Node>> viewed;
    if (sky)
    {
        viewed.push_back(sky);
    }
    if (objects != result.root)
    {
        viewed.push_back(objects);
    }
    else
    {
        viewed.insert(viewed.end(), objectNodes.begin(), objectNodes.end());
    }
    // The reflected rays see the same (the shadowed scene keeps its maps: they are rendered
    // once per frame at most).
    const auto showReflectedScene = [&](osg::Camera& pass)
    {
        pass.setClearColor(osg::Vec4(toOsg(bg), 1.0f));
        for (const osg::ref_ptr<osg::Node>& node : viewed)
        {
            pass.addChild(node.get());
        }
    };
    if (scene.globals.radiosity)
    {
        // Before the mirrors: what they show is lit by it too.
        addRadiosity(scene, result, showReflectedScene);
    }
    for (const osg::ref_ptr<osgPovMaterial::PlanarMirror>& mirror : mirrors)
    {
        showReflectedScene(*mirror->camera());
        result.root->addChild(mirror->camera());
    }
    for (const osg::ref_ptr<osgPovMaterial::CubeMirror>& cube : cubes)
    {
        cube->setDynamic(_options.shadowsEveryFrame); // as the shadow maps
        const auto owner = std::find_if(_insideCubeOwners.begin(), _insideCubeOwners.end(),
                                        [&](const auto& o) { return o.second == cube; });
        for (const osg::ref_ptr<osg::Camera>& face : cube->cameras())
        {
            if (owner == _insideCubeOwners.end())
            {
                showReflectedScene(*face); // the cube's own object hides itself
            }
            else if (const auto node = topNodes.find(owner->first); node != topNodes.end())
            {
                face->addChild(node->second.get()); // a refracting object's own surface
            }
        }
        result.root->addChild(cube->passes());
    }
    _mirrors.clear();
    _cubeMirrors.clear();
    _insideCubes.clear();
    _insideCubeOwners.clear();
    _cubeChildren.clear();
    _cubeChildNodes.clear();
    if (_anyTransparent)
    {
        auto* shadowed = static_cast<osgShadow::ShadowedScene*>(objects.get());
        static_cast<osgShadowExt::ShadowAtlas*>(shadowed->getShadowTechnique())
            ->setTransmitsShadowTraversalMask(transmitsShadowMask);
    }
    // One warning per keyword the scene model has no typed form for yet (sdl #3).
    for (const scene::GenericItemRef& item : scene.unrendered)
    {
        if (!item->supplementsTyped)
        {
            if (atmosphereItems.count(item.get()) == 0)
            {
                warnNotRendered(item->keyword, item->loc);
            }
            continue;
        }
        for (const scene::GenericEntry& entry : item->entries)
        {
            if (item->keyword == "global_settings" && entry.keyword == "radiosity")
            {
                continue; // gathered at one point (addRadiosity)
            }
            warnNotRendered(item->keyword + " " + entry.keyword, entry.loc);
        }
    }
    result.camera = createCamera(scene, *result.root);
    if (_rays.normal && (_rays.type == scene::Camera::Type::Orthographic ||
                         _rays.type == scene::Camera::Type::Mesh))
    {
        warnNotRendered("camera normal on a camera whose rays leave different points (drawn "
                        "without it)",
                        scene.camera ? scene.camera->loc : scene::SourceLoc{});
    }
    else if (_rays.normal && _rays.normal->pattern.pattern.kind == scene::PatternKind::ImageMap)
    {
        warnNotRendered("camera normal bump_map (drawn without it)",
                        scene.camera ? scene.camera->loc : scene::SourceLoc{});
    }
    if (!drawsPlaneImage())
    {
        // What the main camera would draw is drawn around the eye instead.
        projectThroughCube(result, viewed, scene.camera ? scene.camera->loc : scene::SourceLoc{});
    }
    result.triangles = _triangles;
    result.lights = static_cast<unsigned>(scene.lights.size());

    // Any OSG application can pick the exact POV-Ray camera up from the graph.
    result.root->setUserValue("povViewMatrix", result.camera.view);
    result.root->setUserValue("povProjectionMatrix", result.camera.projection);
    {
        // The camera itself, as POV-Ray resolved it, for applications (and the writer) that
        // need more than the view drawn: no matrix says a fisheye or a panorama, and the
        // matrices' inverse is not the location to the last bit.
        result.root->setUserValue("povCameraProjection", projectionKeyword(_rays.type));
        result.root->setUserValue("povCameraLocation", toOsgd(_rays.location));
        result.root->setUserValue("povCameraDirection", toOsgd(_rays.direction));
        result.root->setUserValue("povCameraRight", toOsgd(_rays.right));
        result.root->setUserValue("povCameraUp", toOsgd(_rays.up));
        result.root->setUserValue("povCameraAngle", _rays.angle);
        result.root->setUserValue("povCameraVerticalAngle", _rays.verticalAngle);
    }
    return result;
}

double SceneBuilder::nearestObjectFrom(const scene::Scene& scene, const glm::dvec3& eye)
{
    return nearestObject(scene, eye);
}

void SceneBuilder::addRadiosity(const scene::Scene& scene, BuildResult& result,
                                const std::function<void(osg::Camera&)>& showScene)
{
    const scene::RadiositySettings& r = *scene.globals.radiosity;
    // Probes as the triangles allow: each renders the scene six times a bounce.
    const double renders = std::max(1.0, double(_triangles)) * std::clamp(r.recursionLimit, 1, 20);
    const int probes = std::clamp(
        static_cast<int>(4e6 / renders), 1,
        std::clamp(_options.radiosityProbes, 1, osgPovMaterial::RadiosityGather::maxProbes));
    double nearest = 0.0;
    const std::vector<glm::dvec3> centres = radiosityCentres(scene, _rays, probes, nearest);
    // Near enough for the nearest object, far enough for POV-Ray's longest ray.
    const osg::BoundingSphere& bound = result.root->getBound();
    double nearDistance = bound.valid() ? 1e-3 * bound.radius() : 1e-3;
    if (nearest > 0.0 && nearest < std::numeric_limits<double>::infinity())
    {
        nearDistance = std::min(nearDistance, 0.5 * nearest);
    }
    osgPovMaterial::RadiosityGather::Settings settings;
    settings.brightness = static_cast<float>(r.brightness);
    settings.bounces = r.recursionLimit;
    settings.grayThreshold = static_cast<float>(r.grayThreshold);
    std::vector<osg::Vec3d> places;
    for (const glm::dvec3& c : centres)
    {
        places.push_back(toOsgd(c));
    }
    osg::ref_ptr<osgPovMaterial::RadiosityGather> gather =
        new osgPovMaterial::RadiosityGather(places, std::max(nearDistance, 1e-6), 2e7, settings);
    gather->setDynamic(_options.shadowsEveryFrame); // as the shadow maps and cube mirrors
    for (const osg::ref_ptr<osg::Camera>& face : gather->sceneCameras())
    {
        showScene(*face);
    }
    result.root->addChild(gather->passes());
    gather->applyTo(*result.root->getOrCreateStateSet());
}

CameraMatrices SceneBuilder::createCamera(const scene::Scene& scene, const osg::Node& root)
{
    const scene::CameraRays& rays = _rays;
    // What was built is what the near and far planes must hold (planes count with the small
    // box at their centre point).
    const osg::BoundingSphere& bound = root.getBound();
    const glm::dvec3 center =
        bound.valid() ? glm::dvec3(bound.center().x(), bound.center().y(), bound.center().z())
                      : glm::dvec3(0.0);
    const double radius = bound.valid() ? std::max(double(bound.radius()), 1e-6) : 1.0;
    double nearDistance = chooseNearDistance(rays, center, radius);
    // One object far off (advanced/float5.pov puts a sphere at 6e14) makes the scene's sphere
    // huge and that choice far too deep: the near plane must stay in front of every object.
    const double nearest = nearestObject(scene, rays.location);
    if (nearest > 0.0 && nearest < std::numeric_limits<double>::infinity())
    {
        nearDistance = std::min(nearDistance, 0.5 * nearest);
    }
    const double farDistance = glm::length(center - rays.location) + radius * 1e3;
    return cameraMatrices(rays, nearDistance, farDistance);
}

void SceneBuilder::projectThroughCube(BuildResult& result,
                                      const std::vector<osg::ref_ptr<osg::Node>>& viewed,
                                      const scene::SourceLoc& loc)
{
    if (_rays.type == scene::Camera::Type::Cylinder3 ||
        _rays.type == scene::Camera::Type::Cylinder4)
    {
        const bool three = _rays.type == scene::Camera::Type::Cylinder3;
        warnNotRendered(std::string("camera cylinder ") +
                            (three ? "3 (drawn as cylinder 1" : "4 (drawn as cylinder 2") +
                            ": every ray from the location)",
                        loc);
    }
    if (_rays.type == scene::Camera::Type::Mesh)
    {
        projectMeshCamera(result, viewed, loc);
    }
    else
    {
        addProjectionCube(result, viewed, _rays.location,
                          projectionRays(_rays, _options.imageWidth, _options.imageHeight,
                                         _options.projectionTexelsPerPixel));
    }
    for (const osg::ref_ptr<osg::Node>& node : viewed)
    {
        result.root->removeChild(node.get());
    }
}

void SceneBuilder::addProjectionCube(BuildResult& result,
                                     const std::vector<osg::ref_ptr<osg::Node>>& viewed,
                                     const glm::dvec3& eye, const ProjectionRays& rays)
{
    // Anything drawn lies within 10^7 of the eye (POV-Ray's longest ray; planes end there).
    osg::ref_ptr<osgPovMaterial::ProjectionCube> cube = new osgPovMaterial::ProjectionCube(
        toOsgd(eye), rays.image.get(), rays.faceSize, result.camera.nearDistance, 2e7,
        result.root->getClearColor(), _options.rawOutput, rays.raysPerPixel);
    if (_shadowSettings)
    {
        // The maps serve the faces: sized for a whole one from the first view culled.
        _shadowSettings->setViewEdge(
            std::max(_shadowSettings->getViewEdge(), static_cast<unsigned>(rays.faceSize)));
    }
    for (const osg::ref_ptr<osg::Camera>& face : cube->cameras())
    {
        for (const osg::ref_ptr<osg::Node>& node : viewed)
        {
            face->addChild(node.get());
        }
    }
    result.root->addChild(cube->passes());
    result.root->addChild(cube->screen());
}

void SceneBuilder::warnInterior(const scene::Object& object)
{
    const std::optional<scene::Interior> interior = scene::interiorOf(object);
    if (!interior)
    {
        return;
    }
    if (interior->mediaAct() && !object.noImage && !_cameraInSolid &&
        _mediaDrawn.count(&object) == 0)
    {
        warnNotRendered("interior media in a " + std::string(scene::shapeKeyword(object.shape)) +
                            " here (drawn in spheres, boxes, and CSG of up to 4 of them)",
                        object.loc);
    }
    if (interior->dispersion)
    {
        warnNotRendered("interior dispersion", object.loc);
    }
    if (interior->caustics)
    {
        warnNotRendered("interior caustics", object.loc);
    }
    const bool refracted = _insideCubes.count(&object) != 0;
    // An opaque object's ior only matters to fresnel reflection.
    const bool seeThrough = pigmentSeeThrough(object.texture.pigment);
    if (interior->refracts() && seeThrough && !refracted && _maxTraceLevel >= 2)
    {
        warnNotRendered(std::holds_alternative<scene::Torus>(object.shape)
                            ? "refraction through a torus (drawn straight through: cubes in its "
                              "hole see neither side of its tube)"
                            : "refraction here (drawn straight through: infinite, or past the "
                              "mirrors drawn)",
                        object.loc);
    }
    if (interior->fadeDistance > 0.0 && interior->fadePower > 0.0 && seeThrough && !refracted)
    {
        warnNotRendered("interior fade without refraction", object.loc);
    }
}

void SceneBuilder::warnUntyped(const scene::GenericItemRef& untyped, bool modifiersOnly)
{
    if (!untyped)
    {
        return;
    }
    for (const scene::GenericEntry& entry : untyped->entries)
    {
        if (entry.keyword == "interior")
        {
            continue; // read as scene::Interior (warnInterior says what is not drawn)
        }
        if (const scene::GenericItem* material = entry.block();
            material && entry.keyword == "material" && untyped->supplementsTyped)
        {
            // A typed object's material: its texture is typed, its interior read as above.
            for (const scene::GenericEntry& part : material->entries)
            {
                if (!part.keyword.empty() && part.keyword != "interior")
                {
                    warnNotRendered(untyped->keyword + " material " + part.keyword, part.loc);
                }
            }
            continue;
        }
        // The modifiers of an unrendered shape: only those it would share with typed shapes.
        const bool modifier = entry.keyword == "interior" || entry.keyword == "normal" ||
                              entry.keyword == "photons" || entry.keyword == "material";
        if (!entry.keyword.empty() && (!modifiersOnly || modifier))
        {
            warnNotRendered(untyped->keyword + " " + entry.keyword, entry.loc);
        }
    }
}

void SceneBuilder::warnUntypedPattern(const char* block, bool typed,
                                      const scene::GenericItemRef& unrendered)
{
    if (typed || !unrendered || unrendered->entries.empty())
    {
        warnUntyped(unrendered); // a typed pattern's own untyped modifiers (warp {})
        return;
    }
    // An untyped pattern is kept from its word on: the word says what is missing, the rest are
    // its colours and modifiers.
    const scene::GenericEntry& first = unrendered->entries.front();
    warnNotRendered(std::string(block) + " " + first.keyword, first.loc);
}

osg::ref_ptr<osg::Node> SceneBuilder::createObject(const scene::Object& object,
                                                   const scene::Texture* inherited)
{
    const bool reflected = !object.noReflection && !(_mirrors.empty() && _cubeMirrors.empty());
    if (object.noImage && (object.noShadow || !_shadows) && !reflected)
    {
        return nullptr; // neither seen, reflected nor casting
    }
    if (object.interiorTexture && _drawSide == 0.0f)
    {
        // Drawn twice: its texture where rays meet the outside, the interior texture where
        // they meet the inside. Both cast: a shadow ray that crosses the outside's clear parts
        // meets the inside's surface (povray: the opened sphere's inside lies in its shadow).
        _insideCopies.push_back(object);
        scene::Object& inside = _insideCopies.back();
        inside.texture = *object.interiorTexture;
        inside.textured = true;
        inside.interiorTexture.reset();
        _drawSide = 1.0f;
        osg::ref_ptr<osg::Node> outer = createObject(object, inherited);
        _drawSide = -1.0f;
        osg::ref_ptr<osg::Node> inner = createObject(inside, inherited);
        _drawSide = 0.0f;
        osg::ref_ptr<osg::Group> both = new osg::Group;
        for (const osg::ref_ptr<osg::Node>& node : {inner, outer})
        {
            if (node)
            {
                both->addChild(node.get());
            }
        }
        return both->getNumChildren() > 0 ? both : nullptr;
    }
    warnUntyped(object.unrendered);
    warnInterior(object);
    // Inside CSG, a child without a texture of its own wears its parent's, whose pattern is
    // relative to the parent: rebased into the child's space, where its geometry is.
    scene::Texture rebased;
    if (!object.textured && inherited && inherited->patterned())
    {
        rebased = *inherited;
        scene::transformTexture(rebased, object.transform.inverted(),
                                scene::TextureMove::OntoSurface);
    }
    const scene::Texture& texture = object.textured || !inherited ? object.texture
                                    : inherited->patterned()      ? rebased
                                                                  : *inherited;
    osg::ref_ptr<osg::Node> node;
    if (const auto* csg = std::get_if<scene::Csg>(&object.shape))
    {
        // `object { Declared }` instances of one CSG share its children: build them once per
        // texture they inherit, in the CSG's own coordinates, and share the node (unless one
        // is clipped: its clipped_by objects are its own).
        bool cached = false;
        for (const SharedCsg& shared : _csgs)
        {
            if (!object.clippedBy && shared.children == csg->children.get() &&
                shared.texture == texture)
            {
                node = shared.node;
                cached = true;
                break;
            }
        }
        if (!cached)
        {
            // A merge has no inner surfaces, which show where it is seen through.
            int leaves = 0;
            const bool seenThroughMerge = csg->kind == scene::CsgKind::Merge &&
                                          leafSeenThrough(object, texture, leaves) &&
                                          leaves <= maxClassifiedMergeLeaves;
            if (object.clippedBy || seenThroughMerge)
            {
                node = createClassifiedCsg(object, *csg, texture);
            }
            else
            {
                node = csg->kind == scene::CsgKind::Union || csg->kind == scene::CsgKind::Merge
                           ? createGroup(object, *csg, texture)
                           : createSolidCsg(object, texture);
            }
            if (!object.clippedBy)
            {
                _csgs.push_back({csg->children.get(), texture, node});
            }
        }
    }
    else if (const auto* unrendered = std::get_if<scene::UnrenderedShape>(&object.shape))
    {
        warnNotRendered(unrendered->item->keyword, object.loc);
        warnUntyped(unrendered->item, true);
        return nullptr;
    }
    else if (const auto* mesh = std::get_if<scene::Mesh>(&object.shape))
    {
        node = createMesh(object, *mesh, texture);
    }
    else if (const auto* polynomial = std::get_if<scene::Polynomial>(&object.shape))
    {
        node = createPolynomial(object, *polynomial, texture);
    }
    else
    {
        node = createLeaf(object, texture);
    }
    if (!node)
    {
        return nullptr;
    }
    osg::ref_ptr<osg::Group> parent;
    if (!object.transform.isIdentity())
    {
        parent = new osg::MatrixTransform(toOsg(object.transform.matrix));
    }
    else if (object.noImage || (object.noShadow && _shadows))
    {
        parent = new osg::Group; // the mask must not reach other users of a shared node
    }
    if (!parent)
    {
        return rememberCubeChild(object, node);
    }
    parent->addChild(node.get());
    if (!node->getCullingActive())
    {
        parent->setCullingActive(false);
    }
    // no_image: only shadow cameras and mirrors see it; no_shadow: no shadow camera (§5).
    if (object.noImage)
    {
        const bool casts = _shadows && !object.noShadow;
        parent->setNodeMask(reflected ? (casts ? ~0u : receivesShadowMask)
                                      : castsShadowMask | transmitsShadowMask);
        if (reflected)
        {
            osgPovMaterial::PlanarMirror::showOnlyInMirrors(*parent,
                                                            _shadows ? receivesShadowMask : ~0u);
        }
    }
    else if (object.noShadow && _shadows)
    {
        parent->setNodeMask(receivesShadowMask);
    }
    return rememberCubeChild(object, parent);
}

osg::ref_ptr<osg::Node> SceneBuilder::rememberCubeChild(const scene::Object& object,
                                                        osg::ref_ptr<osg::Node> node)
{
    if (_cubeChildren.count(&object) != 0)
    {
        _cubeChildNodes[&object] = node;
    }
    return node;
}

osg::ref_ptr<osg::Node> SceneBuilder::createGroup(const scene::Object& object,
                                                  const scene::Csg& csg,
                                                  const scene::Texture& texture)
{
    osg::ref_ptr<osg::Group> group = new osg::Group;
    group->setName(scene::shapeKeyword(object.shape));
    for (const scene::Object& child : *csg.children)
    {
        if (osg::ref_ptr<osg::Node> node = createObject(child, &texture))
        {
            group->addChild(node.get());
            if (!node->getCullingActive())
            {
                group->setCullingActive(false);
            }
        }
    }
    return group;
}

osg::ref_ptr<osg::Node> SceneBuilder::createSolidCsg(const scene::Object& object,
                                                     const scene::Texture& texture)
{
    Tessellation tessellation = _options.tessellation;
    tessellation.implicitCells = tessellationFor(object).implicitCells;
    const CsgResult csg = evaluateCsg(object, texture, tessellation, _csgDeadline);
    for (const auto& [feature, loc] : csg.problems)
    {
        warnNotRendered(feature, loc);
    }
    return createCsgParts(object, csg.parts);
}

osg::ref_ptr<osg::Node> SceneBuilder::createClassifiedCsg(const scene::Object& object,
                                                          const scene::Csg& csg,
                                                          const scene::Texture& texture)
{
    // The leaves' surfaces kept where the CSG's rules and the clipping objects keep them.
    Tessellation tessellation = _options.tessellation;
    tessellation.implicitCells = tessellationFor(object).implicitCells;
    if (std::optional<std::vector<CsgPart>> parts = classifyCsg(object, texture, tessellation))
    {
        return createCsgParts(object, *parts);
    }
    warnNotRendered(object.clippedBy
                        ? "clipped_by on a " + std::string(scene::shapeKeyword(object.shape)) +
                              " with a shape that has no mesh here (drawn unclipped)"
                        : std::string("merge of a shape that has no mesh here (its inner "
                                      "surfaces drawn)"),
                    object.loc);
    return csg.kind == scene::CsgKind::Union || csg.kind == scene::CsgKind::Merge
               ? createGroup(object, csg, texture)
               : createSolidCsg(object, texture);
}

osg::ref_ptr<osg::Node> SceneBuilder::createCsgParts(const scene::Object& object,
                                                     const std::vector<CsgPart>& parts)
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName(scene::shapeKeyword(object.shape));
    for (const CsgPart& part : parts)
    {
        if (part.mesh.triangles.empty())
        {
            continue;
        }
        osg::ref_ptr<osg::Geometry> geometry = createMeshGeometry(part.mesh);
        _triangles += countTriangles(*geometry);
        addSurface(*geode, *geometry, *part.object, *part.texture, part.textureToCsg);
    }
    return geode->getNumDrawables() > 0 ? geode : nullptr;
}

void SceneBuilder::addSurface(osg::Geode& geode, osg::Geometry& geometry,
                              const scene::Object& object, const scene::Texture& texture,
                              const glm::dmat4& textureToGeometry, const SelectedCell* cell)
{
    if (texture.list && texture.list->materialMap)
    {
        addMaterialMap(geode, geometry, object, texture, textureToGeometry, cell);
        return;
    }
    if (texture.list && texture.list->pattern)
    {
        addTextureMap(geode, geometry, object, texture, textureToGeometry, cell);
        return;
    }
    if (texture.list)
    {
        // A checker of textures: each entry is the same vertices drawn in its own cells.
        if (!texture.layers.empty())
        {
            warnNotRendered("layers over a checker of textures", object.loc);
        }
        if (cell)
        {
            warnNotRendered("a checker of textures inside another", object.loc);
        }
        const osg::Matrixf toPattern =
            toOsg(texture.list->transform.inverse * glm::inverse(textureToGeometry));
        for (int k = 0; k < 2; ++k)
        {
            osg::ref_ptr<osg::Geometry> copy =
                k == 0 ? &geometry : new osg::Geometry(geometry, osg::CopyOp::SHALLOW_COPY);
            SelectedCell entryCell;
            entryCell.toPattern = toPattern;
            entryCell.cell = k;
            addSurface(geode, *copy, object, *texture.list->entries[std::size_t(k)],
                       textureToGeometry, &entryCell);
        }
        return;
    }
    // The texture's layers from the bottom up (pov-model.md §1.11); below an opaque layer
    // nothing shows, so the stack drawn starts at the topmost opaque one.
    std::vector<const scene::Texture*> stack{&texture};
    for (const scene::TextureRef& layer : texture.layers)
    {
        stack.push_back(layer.get());
    }
    std::vector<osgPovMaterial::MaterialParams> params;
    for (const scene::Texture* layer : stack)
    {
        params.push_back(createMaterial(object, *layer, textureToGeometry));
        if (cell)
        {
            params.back().selectCell = cell->cell;
            params.back().selectMatrix = cell->toPattern;
            params.back().selectMap = cell->map;
            params.back().selectGate = cell->gate;
            params.back().selectWeight = cell->weight;
        }
    }
    std::size_t base = params.size() - 1;
    while (base > 0 && params[base].seeThrough())
    {
        --base;
    }
    const bool baseSeeThrough = params[base].seeThrough();
    // A texture map's entry that blends with those before it is drawn over them.
    const int firstLayer = cell ? cell->layer : 0;
    params[base].layer = firstLayer;
    _materials->applyMaterial(geometry, params[base]);
    geode.addDrawable(&geometry);
    for (std::size_t k = base + 1; k < params.size(); ++k)
    {
        // The same vertices again, drawn over the layers below.
        osg::ref_ptr<osg::Geometry> layer = new osg::Geometry(geometry, osg::CopyOp::SHALLOW_COPY);
        params[k].layer = firstLayer + static_cast<int>(k - base);
        params[k].belowSeeThrough = baseSeeThrough;
        _materials->applyMaterial(*layer, params[k]);
        if (_shadows)
        {
            layer->setNodeMask(~(castsShadowMask | transmitsShadowMask)); // the base casts
        }
        geode.addDrawable(layer.get());
    }
    if (!_shadows)
    {
        return;
    }
    if (baseSeeThrough)
    {
        // It filters the light rather than blocking it (pov-model.md §5).
        geometry.setNodeMask(~castsShadowMask);
        _anyTransparent = true;
    }
    else
    {
        geometry.setNodeMask(~transmitsShadowMask);
    }
}

void SceneBuilder::addMaterialMap(osg::Geode& geode, osg::Geometry& geometry,
                                  const scene::Object& object, const scene::Texture& texture,
                                  const glm::dmat4& textureToGeometry, const SelectedCell* cell)
{
    const scene::TextureList& list = *texture.list;
    const scene::ImageMap& map = *list.materialMap;
    if (!map.image || !list.materialEntries || cell)
    {
        warnNotRendered(cell
                            ? std::string("a material_map inside a map of textures (its first "
                                          "texture drawn)")
                            : "texture material_map (" + map.problem + "; its first texture drawn)",
                        object.loc);
        addSurface(geode, geometry, object, *list.entries.front(), textureToGeometry, cell);
        return;
    }
    if (!texture.layers.empty())
    {
        warnNotRendered("layers over a material_map", object.loc);
    }
    if (map.once)
    {
        warnNotRendered("material_map once (drawn repeated: off the picture POV-Ray draws the "
                        "first texture)",
                        object.loc);
    }
    if (map.interpolate != 0)
    {
        warnNotRendered("material_map interpolate (each pixel picks one texture)", object.loc);
    }
    const std::vector<std::uint16_t>& entries = *list.materialEntries;
    bool firstDrawn = false;
    for (std::size_t k = 0; k < list.entries.size(); ++k)
    {
        if (std::find(entries.begin(), entries.end(), k) == entries.end())
        {
            continue; // no pixel picks it
        }
        // The picture of where entry k lies (red 1), laid as the map lays its picture: the
        // same vertices drawn again for each entry, as a texture_map's (addTextureMap).
        auto weights = std::make_shared<scene::RasterImage>();
        weights->width = map.image->width;
        weights->height = map.image->height;
        weights->rgba.assign(entries.size() * 4, 0.0f);
        for (std::size_t i = 0; i < entries.size(); ++i)
        {
            weights->rgba[4 * i] = entries[i] == k ? 1.0f : 0.0f;
            weights->rgba[4 * i + 3] = 1.0f;
        }
        _madePictures.push_back(weights); // imageTexture's cache knows it by its address
        auto weightsMap = std::make_shared<scene::ImageMap>();
        weightsMap->image = weights;
        weightsMap->mapping = map.mapping;
        scene::PigmentPattern pattern;
        pattern.pattern.kind = scene::PatternKind::ImageMap;
        pattern.pattern.imageMap = weightsMap;
        pattern.transform = list.transform;
        SelectedCell entry;
        entry.map = createPattern(pattern, textureToGeometry, object.loc);
        entry.toPattern = entry.map.toPattern;
        entry.map.toPattern = osg::Matrixf();
        addEntrySurface(geode, geometry, !firstDrawn, object, *list.entries[k], textureToGeometry,
                        entry);
        firstDrawn = true;
    }
}

void SceneBuilder::addEntrySurface(osg::Geode& geode, osg::Geometry& geometry, bool first,
                                   const scene::Object& object, const scene::Texture& texture,
                                   const glm::dmat4& textureToGeometry, const SelectedCell& entry)
{
    osg::ref_ptr<osg::Geometry> copy =
        first ? &geometry : new osg::Geometry(geometry, osg::CopyOp::SHALLOW_COPY);
    addSurface(geode, *copy, object, texture, textureToGeometry, &entry);
    if (!first && _shadows)
    {
        copy->setNodeMask(copy->getNodeMask() & ~(castsShadowMask | transmitsShadowMask));
    }
}

void SceneBuilder::addTextureMap(osg::Geode& geode, osg::Geometry& geometry,
                                 const scene::Object& object, const scene::Texture& texture,
                                 const glm::dmat4& textureToGeometry, const SelectedCell* cell)
{
    const scene::TextureList& map = *texture.list;
    if (!texture.layers.empty())
    {
        warnNotRendered("layers over a texture_map", object.loc);
    }
    // A map inside an entry of another is drawn where that entry is the first drawn (a run
    // that does not blend with the one before it): its entries are gated by the outer weight.
    const bool gated = cell && cell->cell < 0 && cell->layer == 0 &&
                       cell->map.kind != osgPovMaterial::PatternParams::Kind::None &&
                       cell->gate.kind == osgPovMaterial::PatternParams::Kind::None;
    if (cell && !gated)
    {
        // One weight per pixel is all a pass reads: the inner map draws its first entry.
        warnNotRendered("a texture_map inside a blended texture_map entry, a checker of "
                        "textures or a third map (its first entry drawn)",
                        object.loc);
        addSurface(geode, geometry, object, *map.entries.front(), textureToGeometry, cell);
        return;
    }
    const std::size_t n = map.entries.size();
    const scene::PigmentPattern& pattern = *map.pattern;
    if ((!pattern.warps.empty() || pattern.pattern.turbulence != glm::dvec3(0.0)) &&
        std::any_of(map.entries.begin(), map.entries.end(),
                    [](const scene::TextureRef& e) { return e->patterned(); }))
    {
        warnNotRendered("texture_map entries' patterns under its warps or turbulence (drawn "
                        "unwarped)",
                        object.loc);
    }
    const bool average = pattern.pattern.kind == scene::PatternKind::Average;
    const bool list = scene::listSize(pattern.pattern.kind) > 0;
    const auto same = [&](std::size_t a, std::size_t b)
    { return map.entries[a] == map.entries[b] || *map.entries[a] == *map.entries[b]; };
    double weightSoFar = 0.0;
    bool firstDrawn = false;
    for (std::size_t first = 0; first < n;)
    {
        // A run of equal entries weighs as one (list patterns: each cell is its own).
        std::size_t last = first;
        while (!list && !average && last + 1 < n && same(last + 1, first))
        {
            ++last;
        }
        SelectedCell entry;
        if (average)
        {
            // The running mean: each entry over the mean of those before, by its share.
            weightSoFar += map.values[first];
            if (map.values[first] <= 0.0 || weightSoFar <= 0.0)
            {
                first = last + 1;
                continue;
            }
            entry.weight = static_cast<float>(map.values[first] / weightSoFar);
            entry.layer = firstDrawn ? static_cast<int>(first) : 0;
        }
        else
        {
            // The map's pattern with a colour map of weights: red this run's, green the
            // entries' before it, blended as POV-Ray blends the entries' colours.
            scene::PigmentPattern weights = pattern;
            weights.pigmentMap.clear();
            weights.colorMap.clear();
            for (std::size_t i = 0; i < n; ++i)
            {
                scene::Color c;
                c.rgb = glm::dvec3(i >= first && i <= last ? 1.0 : 0.0, i < first ? 1.0 : 0.0, 0.0);
                if (list)
                {
                    if (i < weights.list.size())
                    {
                        weights.list[i] = c;
                    }
                }
                else
                {
                    weights.colorMap.push_back({map.values[i], c});
                }
            }
            entry.map = createPattern(readableOn(object, weights, "texture_map"), textureToGeometry,
                                      object.loc);
            entry.toPattern = entry.map.toPattern;
            entry.map.toPattern = osg::Matrixf();

            // It blends with the entry before it where their values differ.
            const bool blends = !list && first > 0 && map.values[first - 1] < map.values[first];
            entry.layer = blends ? static_cast<int>(first) : 0;
        }
        if (gated)
        {
            // From this map's pattern space to the outer's (OSG's row vectors: the first
            // applied first).
            entry.gate = cell->map;
            entry.gate.toPattern = osg::Matrixf::inverse(entry.toPattern) * cell->toPattern;
        }
        addEntrySurface(geode, geometry, !firstDrawn, object, *map.entries[first],
                        textureToGeometry, entry);
        firstDrawn = true;
        first = last + 1;
    }
}

osg::ref_ptr<osg::Node> SceneBuilder::createLeaf(const scene::Object& object,
                                                 const scene::Texture& texture)
{
    if (const auto* iso = std::get_if<scene::Isosurface>(&object.shape); iso && !iso->function)
    {
        warnNotRendered("isosurface: " + iso->unsupported, object.loc);
        return nullptr;
    }
    if (const auto* par = std::get_if<scene::Parametric>(&object.shape);
        par && !par->unsupported.empty())
    {
        warnNotRendered("parametric: " + par->unsupported, object.loc);
        return nullptr;
    }
    if (const auto* field = std::get_if<scene::HeightField>(&object.shape); field && !field->grid)
    {
        warnNotRendered("height_field: " + field->unsupported, object.loc);
        return nullptr;
    }
    if (const auto* blob = std::get_if<scene::Blob>(&object.shape))
    {
        if (std::any_of(blob->components.begin(), blob->components.end(),
                        [](const scene::Blob::Component& c) { return c.textured; }))
        {
            warnNotRendered("blob component textures (drawn with the blob's)", object.loc);
        }
    }
    osg::ref_ptr<osg::Geometry> geometry;
    const auto* plane = std::get_if<scene::Plane>(&object.shape);
    const SearchRegion region = object.clippedBy ? regionOf(object) : SearchRegion{};
    const bool boundedClip = region.bounded[0] && region.bounded[1] && region.bounded[2];
    if (object.clippedBy && (!plane || boundedClip))
    {
        // A clipped plane is the part of it over its clipping objects' box, then cut.
        TriangleMesh mesh = plane ? planePatch(*plane, region.box)
                                  : tessellate(object.shape, tessellationFor(object));
        applyClip(object, mesh);
        if (!mesh.triangles.empty())
        {
            geometry = createMeshGeometry(mesh);
        }
    }
    else
    {
        if (object.clippedBy)
        {
            warnNotRendered("clipped_by on a plane by infinite objects (drawn whole)", object.loc);
        }
        geometry = impostorFor(object, texture);
        if (!geometry)
        {
            geometry = createShape(object.shape, tessellationFor(object));
        }
    }
    if (!geometry)
    {
        // A level set's grid may miss a surface thinner than its cells: that is no mistake
        // of the scene's.
        const bool levelSet = std::holds_alternative<scene::Blob>(object.shape) ||
                              std::holds_alternative<scene::Isosurface>(object.shape) ||
                              std::holds_alternative<scene::JuliaFractal>(object.shape);
        const std::string keyword = scene::shapeKeyword(object.shape);
        warnNotRendered(levelSet
                            ? keyword + " with no surface found on its grid (thinner than a cell)"
                            : "degenerate " + keyword,
                        object.loc);
        return nullptr;
    }
    return createSurfaceNode(object, geometry, texture);
}

osg::ref_ptr<osg::Geometry> SceneBuilder::impostorFor(const scene::Object& object,
                                                      const scene::Texture& texture) const
{
    const auto* sphere = std::get_if<scene::Sphere>(&object.shape);
    // Layers and texture maps draw the same surface again at its own depth, which a second
    // program's ray might miss by a rounding: those stay meshes. So does an interior texture's
    // copy, which shows the far side a ray-cast sphere does not give.
    if (!sphere || !_options.sphereImpostors || object.clippedBy || texture.list ||
        !texture.layers.empty() || _drawSide != 0.0f)
    {
        return nullptr;
    }
    return createSphereImpostorGeometry(*sphere);
}

void SceneBuilder::applyClip(const scene::Object& object, TriangleMesh& mesh)
{
    if (!object.clippedBy || mesh.triangles.empty())
    {
        return;
    }
    // Triangles are split to a 48th of the clipped region's size, so that the cut follows a
    // curved clipping object closely.
    glm::dvec3 lo(HUGE_VAL);
    glm::dvec3 hi(-HUGE_VAL);
    for (const glm::dvec3& p : mesh.positions)
    {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const SearchRegion region = regionOf(object);
    for (int a = 0; a < 3; ++a)
    {
        if (region.bounded[a])
        {
            lo[a] = std::max(lo[a], region.box.lo[a]);
            hi[a] = std::min(hi[a], region.box.hi[a]);
        }
    }
    const double size = glm::length(glm::max(hi - lo, glm::dvec3(0.0)));
    clipMesh(mesh, clipTest(object), size > 0.0 ? size / 48.0 : HUGE_VAL);
}

osg::ref_ptr<osg::Node> SceneBuilder::createPolynomial(const scene::Object& object,
                                                       const scene::Polynomial& polynomial,
                                                       const scene::Texture& texture)
{
    // bounded_by only says where to look: its box in the object's coordinates cuts an infinite
    // surface (objects/quartic/hyptorus.pov: POV-Ray's own cut lies elsewhere, 27.7 dB).
    PolynomialMesh result =
        tessellatePolynomial(polynomial, regionOf(object), tessellationFor(object).implicitCells,
                             false, clipTest(object));
    if (result.cutAtLimit)
    {
        warnNotRendered(polynomial.keyword + " reaching infinity (drawn within " +
                            std::to_string(static_cast<int>(polynomialSearchLimit)) +
                            " units of its origin)",
                        object.loc);
    }
    applyClip(object, result.mesh);
    if (result.mesh.triangles.empty())
    {
        warnNotRendered(polynomial.keyword + " with no surface where it is drawn", object.loc);
        return nullptr;
    }
    osg::ref_ptr<osg::Geometry> geometry = createMeshGeometry(result.mesh);
    return createSurfaceNode(object, geometry, texture);
}

osg::ref_ptr<osg::Node> SceneBuilder::createSurfaceNode(const scene::Object& object,
                                                        osg::ref_ptr<osg::Geometry> geometry,
                                                        const scene::Texture& texture)
{
    _triangles += countTriangles(*geometry);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    addSurface(*geode, *geometry, object, texture);
    if (hasVertexW(*geometry))
    {
        geode->setStateSet(_materials->vertexWStateSet(needsRayLengthCut(object)));
    }
    else if (isSphereImpostor(*geometry))
    {
        geode->setStateSet(_materials->impostorStateSet());
    }
    if (!geometry->getCullingActive())
    {
        geode->setCullingActive(false);
    }
    return geode;
}

osg::ref_ptr<osg::Node> SceneBuilder::createMesh(const scene::Object& object,
                                                 const scene::Mesh& mesh,
                                                 const scene::Texture& texture)
{
    for (const SharedCsg& shared : _meshes)
    {
        if (!object.clippedBy && shared.children == mesh.data.get() && shared.texture == texture)
        {
            return shared.node;
        }
    }
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName(scene::shapeKeyword(object.shape));
    bool perCorner = false;
    const std::vector<MeshPart> parts =
        mesh.data ? tessellateMeshParts(*mesh.data, &perCorner) : std::vector<MeshPart>{};
    if (perCorner)
    {
        warnNotRendered("mesh2 per-vertex textures (drawn with the first)", object.loc);
    }
    for (const MeshPart& part : parts)
    {
        TriangleMesh faces = part.mesh;
        applyClip(object, faces);
        if (faces.triangles.empty())
        {
            continue;
        }
        const scene::Texture& faceTexture =
            part.texture < 0 ? texture : mesh.data->textures[std::size_t(part.texture)];
        osg::ref_ptr<osg::Geometry> geometry = createMeshGeometry(faces);
        _triangles += countTriangles(*geometry);
        addSurface(*geode, *geometry, object, faceTexture);
    }
    osg::ref_ptr<osg::Node> node;
    if (geode->getNumDrawables() > 0)
    {
        node = geode;
    }
    if (!object.clippedBy)
    {
        _meshes.push_back({mesh.data.get(), texture, node});
    }
    return node;
}

bool SceneBuilder::needsRayLengthCut(const scene::Object& object) const
{
    const auto* plane = std::get_if<scene::Plane>(&object.shape);
    const double rightLength = glm::length(_rays.right);
    const double directionLength = glm::length(_rays.direction);
    if (!plane || _rays.type != scene::Camera::Type::Perspective || !(rightLength > 0.0) ||
        !(directionLength > 0.0))
    {
        return true;
    }
    // A plane's points beyond 10^7 from the eye are seen within asin(h / 10^7) of its horizon
    // (h: the eye's height over it). When that band is a hundredth of a pixel's angle (half
    // the view's width over the image width, at the edge, the smallest), no pixel centre falls
    // in it in practice and the per-pixel test can go.
    const glm::dvec3 unit = glm::normalize(plane->normal);
    const glm::dvec3 point = object.transform.point(unit * plane->distance);
    const glm::dvec3 normal = glm::normalize(object.transform.normal(unit));
    const double height = std::abs(glm::dot(normal, _rays.location - point));
    const double halfWidth = std::atan(0.5 * rightLength / directionLength);
    const double pixelAngle = 2.0 * halfWidth / std::max(_options.imageWidth, 1) *
                              std::cos(halfWidth) * std::cos(halfWidth);
    return !(height / 1e7 < 0.01 * pixelAngle);
}

bool SceneBuilder::drawsPlaneImage() const
{
    // A tilted lens bends each ray its own way: drawn through a cube when they share an origin.
    return scene::isPlanarProjection(_rays.type) &&
           !(_rays.normal && scene::raysShareOneOrigin(_rays.type));
}

std::optional<double> SceneBuilder::pixelsPerUnitAt(const glm::dvec3& centre, double radius) const
{
    const double rightLength = glm::length(_rays.right);
    const double directionLength = glm::length(_rays.direction);
    if (!drawsPlaneImage() || !(radius < scene::infiniteBound) || !(rightLength > 0.0) ||
        !(directionLength > 0.0))
    {
        return std::nullopt;
    }
    // The image width over the width of the view there.
    double pixelsPerUnit = _options.imageWidth / rightLength;
    if (_rays.type == scene::Camera::Type::Perspective)
    {
        const double depth = glm::dot(centre - _rays.location, _rays.direction / directionLength);
        if (depth <= radius)
        {
            return std::nullopt;
        }
        pixelsPerUnit *= directionLength / depth;
    }
    return pixelsPerUnit;
}

Tessellation SceneBuilder::tessellationFor(const scene::Object& object) const
{
    Tessellation t = _options.tessellation;
    const bool curved = std::holds_alternative<scene::Sphere>(object.shape) ||
                        std::holds_alternative<scene::Cylinder>(object.shape) ||
                        std::holds_alternative<scene::Cone>(object.shape) ||
                        std::holds_alternative<scene::Torus>(object.shape) ||
                        std::holds_alternative<scene::Disc>(object.shape) ||
                        std::holds_alternative<scene::Superellipsoid>(object.shape) ||
                        std::holds_alternative<scene::Lathe>(object.shape) ||
                        std::holds_alternative<scene::Prism>(object.shape) ||
                        std::holds_alternative<scene::Sor>(object.shape) ||
                        std::holds_alternative<scene::SphereSweep>(object.shape) ||
                        std::holds_alternative<scene::Ovus>(object.shape);
    const bool implicit = std::holds_alternative<scene::Polynomial>(object.shape) ||
                          std::holds_alternative<scene::Blob>(object.shape) ||
                          std::holds_alternative<scene::Isosurface>(object.shape) ||
                          std::holds_alternative<scene::JuliaFractal>(object.shape) ||
                          std::holds_alternative<scene::Parametric>(object.shape) ||
                          std::holds_alternative<scene::Csg>(object.shape);
    if (!_options.screenSizedTessellation || !(curved || implicit))
    {
        return t;
    }
    const scene::Bounds b = scene::worldBounds(object);
    const glm::dvec3 centre = 0.5 * (b.min + b.max);
    const double radius = 0.5 * glm::length(b.max - b.min);
    const std::optional<double> pixelsPerUnit = pixelsPerUnitAt(centre, radius);
    if (!pixelsPerUnit)
    {
        return t; // around or behind the eye, or a wide projection: keep every segment
    }
    const double r = radius * *pixelsPerUnit;
    // An implicit surface's grid: a cell per two pixels of the box's diagonal.
    t.implicitCells =
        std::clamp(static_cast<int>(std::ceil(r)), std::min(16, t.implicitCells), t.implicitCells);
    if (!curved)
    {
        return t;
    }
    // A chord of a circle of r pixels cut into n lies r·(1 − cos(π/n)) inside it.
    const double tolerancePixels = _options.tessellationTolerancePixels;
    constexpr int fewest = 16;
    int n = fewest;
    if (r > tolerancePixels)
    {
        n = static_cast<int>(std::ceil(3.141592653589793 / std::acos(1.0 - tolerancePixels / r)));
    }
    n += n % 2; // even: the rings of a sphere are half the segments
    t.sphereSegments = std::clamp(n, std::min(fewest, t.sphereSegments), t.sphereSegments);
    return t;
}

osg::ref_ptr<osg::Geometry> SceneBuilder::createShape(const scene::Shape& shape,
                                                      const Tessellation& tessellation)
{
    if (const auto* plane = std::get_if<scene::Plane>(&shape))
    {
        return createPlaneGeometry(*plane);
    }
    const TriangleMesh mesh = tessellate(shape, tessellation);
    if (mesh.triangles.empty())
    {
        return nullptr;
    }
    return createMeshGeometry(mesh);
}

namespace
{

/// What PatternParams::vector holds for a pattern (see there).
glm::dvec3 shapeVector(const scene::Pattern& shape)
{
    switch (shape.kind)
    {
    case scene::PatternKind::Brick:
        return shape.brickSize;
    case scene::PatternKind::Crackle:
        return shape.crackleForm;
    case scene::PatternKind::Spiral1:
    case scene::PatternKind::Spiral2:
        return glm::dvec3(shape.arms, 0, 0);
    case scene::PatternKind::Quilted:
        return glm::dvec3(shape.control0, shape.control1, 0);
    case scene::PatternKind::Julia:
        return glm::dvec3(shape.fractal.juliaPoint, 0);
    case scene::PatternKind::Slope:
        return shape.slope.vector;
    default:
        return shape.gradient;
    }
}

} // namespace

osgPovMaterial::NormalParams SceneBuilder::createNormal(const scene::NormalPattern& normal,
                                                        const scene::PigmentPattern& pattern,
                                                        const glm::dmat4& textureToGeometry,
                                                        const scene::SourceLoc& loc)
{
    osgPovMaterial::NormalParams n;
    n.pattern = createPattern(pattern, textureToGeometry, loc, false);
    n.amount = static_cast<float>(normal.amount);
    n.accuracy = static_cast<float>(normal.accuracy);
    for (const scene::SlopeMapEntry& e : normal.slopeMap)
    {
        n.slopeMap.emplace_back(static_cast<float>(e.value), static_cast<float>(e.height),
                                static_cast<float>(e.slope));
    }
    if (normal.normalMap.size() > osgPovMaterial::NormalParams::maxMapEntries)
    {
        warnNotRendered("a normal map of more than " +
                            std::to_string(osgPovMaterial::NormalParams::maxMapEntries) +
                            " entries (the rest are left out)",
                        loc);
    }
    for (const scene::NormalMapEntry& entry : normal.normalMap)
    {
        if (n.map.size() == osgPovMaterial::NormalParams::maxMapEntries)
        {
            break;
        }
        osgPovMaterial::NormalParams e;
        if (entry.normal && !entry.normal->normalMap.empty())
        {
            warnNotRendered("a normal map in a normal map's entry (the entry is left flat)", loc);
        }
        else if (entry.normal)
        {
            scene::PigmentPattern points = entry.normal->pattern;
            points.uvMapping = false; // the entry reads the map's point
            e = createNormal(*entry.normal, points, textureToGeometry, loc);
            // The entry lies in this pattern's space, at the point it reads.
            e.pattern.toPattern = toOsg(entry.normal->pattern.transform.inverse);
        }
        n.map.push_back(e);
        n.mapValues.push_back(static_cast<float>(entry.value));
    }
    return n;
}

osgPovMaterial::PatternParams SceneBuilder::createPattern(const scene::PigmentPattern& pattern,
                                                          const glm::dmat4& textureToGeometry,
                                                          const scene::SourceLoc& loc,
                                                          bool withColours)
{
    using Kind = osgPovMaterial::PatternParams::Kind;
    osgPovMaterial::PatternParams p;
    // In the same order as scene::PatternKind, after None.
    p.kind = static_cast<Kind>(static_cast<int>(pattern.pattern.kind) + 1);
    // geometry → wearer's space → pattern space; uv space → pattern space
    p.uvMapping = pattern.uvMapping;
    p.toPattern =
        toOsg(pattern.uvMapping ? pattern.transform.inverse
                                : pattern.transform.inverse * glm::inverse(textureToGeometry));
    const scene::Pattern& shape = pattern.pattern;
    p.vector = toOsg(shapeVector(shape));
    p.crackleMetric = static_cast<float>(shape.crackleMetric);
    p.crackleOffset = static_cast<float>(shape.crackleOffset);
    p.crackleSolid = shape.crackleSolid;
    p.fractalIterations = shape.fractal.iterations;
    p.fractalExponent = shape.fractal.exponent;
    p.fractalMagnet = shape.fractal.magnet;
    p.interiorType = shape.fractal.interiorType;
    p.interiorFactor = static_cast<float>(shape.fractal.interiorFactor);
    p.exteriorType = shape.fractal.exteriorType;
    p.exteriorFactor = static_cast<float>(shape.fractal.exteriorFactor);
    p.slopeLow = static_cast<float>(shape.slope.low);
    p.slopeRange = static_cast<float>(shape.slope.range);
    p.slopeWeight = static_cast<float>(shape.slope.slopeWeight);
    p.slopePointAt = shape.slope.pointAt;
    p.altitude = toOsg(shape.slope.altitude);
    p.altitudeLow = static_cast<float>(shape.slope.altitudeLow);
    p.altitudeRange = static_cast<float>(shape.slope.altitudeRange);
    p.altitudeWeight = static_cast<float>(shape.slope.altitudeWeight);
    p.waveCount = _waveCount;
    p.mortar = static_cast<float>(shape.mortar);
    p.wave = static_cast<osgPovMaterial::PatternParams::Wave>(static_cast<int>(shape.wave));
    p.waveExponent = static_cast<float>(shape.waveExponent);
    p.frequency = static_cast<float>(shape.frequency);
    p.phase = static_cast<float>(shape.phase);
    p.turbulence = toOsg(shape.turbulence);
    p.octaves = shape.turbulenceParams.octaves;
    p.lambda = static_cast<float>(shape.turbulenceParams.lambda);
    p.omega = static_cast<float>(shape.turbulenceParams.omega);
    p.agateTurb = static_cast<float>(shape.agateTurb);
    const scene::NoiseGenerator generator = shape.generator(_noiseGenerator);
    p.noiseGenerator = static_cast<int>(generator);
    for (const scene::Warp& w : pattern.warps)
    {
        if (p.warps.size() == osgPovMaterial::PatternParams::maxWarps)
        {
            warnNotRendered("more than " + std::to_string(osgPovMaterial::PatternParams::maxWarps) +
                                " warps on a pattern (the last are left out)",
                            loc);
            break;
        }
        p.warps.push_back(createWarp(w));
    }
    if ((shape.kind == scene::PatternKind::Function ||
         shape.kind == scene::PatternKind::PigmentPattern) &&
        !functionPattern(p, shape, withColours, loc))
    {
        return {}; // drawn as the pigment's one colour
    }
    if (shape.kind == scene::PatternKind::ImageMap)
    {
        const scene::ImageMap* map = shape.imageMap.get();
        if (!map || !map->image)
        {
            warnNotRendered(std::string(withColours ? "pigment image_map" : "normal bump_map") +
                                (map && !map->problem.empty() ? " (" + map->problem + ")" : ""),
                            loc);
            return {};
        }
        // A bump map told `use_index` reads a palette picture's indices.
        p.imageIndexHeights = !withColours && map->useIndex && !map->image->indices.empty();
        p.image = imageTexture(*map, p.imageIndexHeights, withColours);
        p.imageFilterRows = withColours && map->filtersEntries();
        p.imageMapping = static_cast<int>(map->mapping);
        p.imageOnce = map->once;
        p.imageInterpolate = map->interpolate;
        p.imageFilter = static_cast<float>(map->filterAll);
        p.imageTransmit = static_cast<float>(map->transmitAll);
        p.imageSeeThrough = map->seeThrough();
        return p;
    }
    if (!withColours)
    {
        return p;
    }
    auto add = [&](const scene::Color& c, double value)
    {
        p.colors.emplace_back(toOsg(c.rgb), static_cast<float>(c.filter));
        p.transmits.push_back(static_cast<float>(c.transmit));
        p.values.push_back(static_cast<float>(value));
    };
    // A pigment map, or a list pattern with patterned pigments (values: the indices).
    if (!pattern.pigmentMap.empty())
    {
        for (const scene::PigmentMapEntry& entry : pattern.pigmentMap)
        {
            const scene::Pigment& pigment = *entry.pigment;
            warnUntypedPattern("pigment", pigment.pattern != nullptr, pigment.unrendered);
            add(pigment.color, entry.value);
            osgPovMaterial::PatternParams entryPattern;
            if (pigment.pattern)
            {
                entryPattern = createPattern(*pigment.pattern, textureToGeometry, loc);
                // The entry lies in this pattern's space, at the point it reads.
                entryPattern.toPattern = toOsg(pigment.pattern->transform.inverse);
            }
            p.pigmentMap.push_back(entryPattern);
        }
        return p;
    }
    if (p.isList())
    {
        for (const scene::Color& c : pattern.list)
        {
            add(c, 0.0);
        }
        return p;
    }
    const std::vector<scene::ColorMapEntry>& map =
        pattern.colorMap.empty() ? scene::defaultColorMap(shape.kind) : pattern.colorMap;
    // The parser holds a map to POV-Ray's 256 entries, which the node kit's arrays hold too.
    for (std::size_t i = 0; i < map.size() && i < osgPovMaterial::PatternParams::maxEntries; ++i)
    {
        add(map[i].color, map[i].value);
    }
    return p;
}

osgPovMaterial::WarpParams SceneBuilder::createWarp(const scene::Warp& w)
{
    using Kind = scene::Warp::Kind;
    osgPovMaterial::WarpParams warp;
    // The same kinds in the same order.
    warp.kind = static_cast<osgPovMaterial::WarpParams::Kind>(static_cast<int>(w.kind));
    warp.toBefore = toOsg(w.before.inverse);
    switch (w.kind)
    {
    case Kind::Turbulence:
    {
        warp.vector = toOsg(w.turbulence);
        const scene::TurbulenceParams t = scene::storedTurbulence(w.turbulenceParams);
        warp.octaves = t.octaves;
        warp.lambda = static_cast<float>(t.lambda);
        warp.omega = static_cast<float>(t.omega);
        break;
    }
    case Kind::Repeat:
        warp.vector = toOsg(w.offset);
        warp.axis = w.axis;
        warp.width = static_cast<float>(w.width);
        warp.flip = toOsg(w.flip);
        break;
    case Kind::BlackHole:
        warp.vector = toOsg(w.center);
        warp.width = static_cast<float>(w.radius);
        warp.lambda = static_cast<float>(w.falloff);
        warp.omega = static_cast<float>(w.strength);
        warp.axis = w.inverted ? 1 : 0;
        break;
    default: // the mapping warps
        warp.vector = toOsg(w.orientation);
        warp.lambda = static_cast<float>(w.distExp);
        warp.width =
            static_cast<float>(w.kind == Kind::Toroidal ? w.majorRadius : w.planarDistance);
        break;
    }
    return warp;
}

osg::ref_ptr<osg::Texture2D> SceneBuilder::imageTexture(const scene::ImageMap& map, bool indices,
                                                        bool entries)
{
    const bool ownEntries = entries && !indices && !map.palette.empty();
    const bool filterRows = ownEntries && map.filtersEntries();
    osg::ref_ptr<osg::Texture2D>& texture = _imageTextures[std::make_tuple(
        map.image.get(), map.once, indices, ownEntries ? &map : nullptr)];
    if (texture)
    {
        return texture;
    }
    const scene::RasterImage& picture = *map.image;
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(picture.width, filterRows ? 2 * picture.height : picture.height, 1,
                         GL_RGBA, GL_FLOAT);
    image->setInternalTextureFormat(GL_RGBA32F_ARB);
    float* texels = reinterpret_cast<float*>(image->data());
    std::fill(texels, texels + 4 * std::size_t(image->s()) * image->t(), 0.0f);
    if (indices)
    {
        for (std::size_t i = 0; i < picture.indices.size(); ++i)
        {
            const float index = static_cast<float>(picture.indices[i]);
            texels[4 * i] = texels[4 * i + 1] = texels[4 * i + 2] = index;
            texels[4 * i + 3] = 1.0f;
        }
    }
    else
    {
        std::copy(picture.rgba.begin(), picture.rgba.end(), texels);
    }
    if (ownEntries)
    {
        // Each pixel's palette entry: its transmit as 1 − alpha, its filter in the rows below.
        const std::size_t count = std::size_t(picture.width) * picture.height;
        for (std::size_t i = 0; i < count; ++i)
        {
            const glm::dvec2 ft = map.pixelFilterTransmit(i);
            texels[4 * i + 3] = static_cast<float>(1.0 - ft.y);
            if (filterRows)
            {
                texels[4 * (count + i)] = static_cast<float>(ft.x);
            }
        }
    }
    texture = new osg::Texture2D(image.get());
    // POV-Ray's own lookup and interpolation run in the shader: nearest texels, no mipmaps.
    texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
    texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
    texture->setResizeNonPowerOfTwoHint(false);
    const osg::Texture::WrapMode wrap =
        map.once ? osg::Texture::CLAMP_TO_EDGE : osg::Texture::REPEAT;
    texture->setWrap(osg::Texture::WRAP_S, wrap);
    texture->setWrap(osg::Texture::WRAP_T, wrap);
    return texture;
}

bool SceneBuilder::functionPattern(osgPovMaterial::PatternParams& p, const scene::Pattern& shape,
                                   bool pigment, const scene::SourceLoc& loc)
{
    FunctionShader glsl;
    if (shape.kind == scene::PatternKind::PigmentPattern)
    {
        if (!shape.pigment)
        {
            return false;
        }
        warnUntypedPattern("pigment", shape.pigment->pattern != nullptr, shape.pigment->unrendered);
        glsl = pigmentPatternShader(*shape.pigment);
    }
    else
    {
        const std::string block = pigment ? "pigment function" : "normal function";
        if (!shape.function)
        {
            warnNotRendered(block + " (" + shape.functionProblem + ")", loc);
            return false;
        }
        glsl = functionShader(*shape.function);
        if (!glsl.unsupported.empty())
        {
            warnNotRendered(block + " (" + glsl.unsupported + ")", loc);
            return false;
        }
    }
    // pigment_pattern is a function of its pigment: the same code reads it.
    p.kind = osgPovMaterial::PatternParams::Kind::Function;
    p.function = glsl.source;
    p.functionReadsNoise = glsl.readsNoise;
    for (const scene::PigmentPattern* callee : glsl.patterns)
    {
        // Evaluated at the function's arguments: the callee's transform alone places it.
        osgPovMaterial::PatternParams c = createPattern(*callee, glm::dmat4(1.0), loc);
        if (c.kind == osgPovMaterial::PatternParams::Kind::None)
        {
            return false; // the callee has no code here (it warned): neither has the caller
        }
        c.toPattern = toOsg(callee->transform.inverse);
        p.functionPatterns.push_back(c);
    }
    return true;
}

glm::dvec4 SceneBuilder::mirrorPlane(const scene::Object& object, const scene::Plane& plane) const
{
    const glm::dvec4 p = worldPlane(object, plane);
    return glm::dot(glm::dvec3(p), _rays.location) < p.w ? -p : p;
}

bool SceneBuilder::refracts(const scene::Object& object, const scene::Texture& texture) const
{
    // A torus is drawn straight through: cubes centred in its hole see neither side of its
    // tube (a glass torus before a checker: 25.23 dB straight through against 23.89 bent
    // through cubes, tube 0.1; 20.85 against 19.32, tube 0.3; incdemo/screen's crosshair ring
    // 34.55 against 31.76). Taking every object whose centre lies outside it straight through
    // cost interior/atten2's prisms 5.4 dB (POV-Ray's inside() finds no point inside them).
    const auto interior = _objectInteriors.find(&object);
    return interior != _objectInteriors.end() && interior->second.refracts() &&
           pigmentSeeThrough(texture.pigment) &&
           !std::holds_alternative<scene::Torus>(object.shape);
}

std::vector<osg::ref_ptr<osgPovMaterial::PlanarMirror>>
SceneBuilder::createMirrors(const scene::Scene& scene)
{
    std::vector<osg::ref_ptr<osgPovMaterial::PlanarMirror>> mirrors;
    _mirrors.clear();
    _cubeChildren.clear();
    _cubeChildNodes.clear();
    const auto refracting = [this](const scene::Object& object, const scene::Texture& texture)
    { return refracts(object, texture); };
    for (const CubeUnit& unit : mirrorUnits(scene, refracting))
    {
        const scene::Object& object = *unit.object;
        const auto* plane = std::get_if<scene::Plane>(&object.shape);
        if (!plane || !textureReflects(*unit.texture) || object.noImage ||
            scene.globals.maxTraceLevel < 2 || !drawsPlaneImage())
        {
            continue; // other projections see planes in cube mirrors (createCubeMirrors)
        }
        if (mirrors.size() == maxMirrors)
        {
            warnNotRendered("more than " + std::to_string(maxMirrors) +
                                " reflecting planes (the first reflect)",
                            object.loc);
            break;
        }
        const glm::dvec4 p = mirrorPlane(unit.child ? unit.placed : object, *plane);
        osg::ref_ptr<osgPovMaterial::PlanarMirror> mirror = new osgPovMaterial::PlanarMirror(
            osg::Vec4d(p.x, p.y, p.z, p.w), _options.imageWidth, _options.imageHeight);
        _mirrors[&object] = mirror.get();
        mirrors.push_back(mirror);
        if (unit.child)
        {
            _cubeChildren[&object] = unit.parent; // it hides in its own mirror
        }
    }
    return mirrors;
}

std::vector<osg::ref_ptr<osgPovMaterial::CubeMirror>>
SceneBuilder::createCubeMirrors(const scene::Scene& scene)
{
    std::vector<osg::ref_ptr<osgPovMaterial::CubeMirror>> cubes;
    _cubeMirrors.clear();
    _insideCubes.clear();
    _insideCubeOwners.clear();
    if (scene.globals.maxTraceLevel < 2)
    {
        return cubes;
    }
    // The largest face: about half the image's height (a curved mirror shrinks what it shows).
    int largest = 64;
    while (largest < 512 && largest < _options.imageHeight)
    {
        largest *= 2;
    }
    // All the cubes together hold no more than eight of the largest would.
    constexpr std::size_t texelBudget = 8 * 6 * 512 * 512;
    std::size_t texels = 0;
    const auto refracting = [this](const scene::Object& object, const scene::Texture& texture)
    { return refracts(object, texture); };
    const std::vector<CubeUnit> units = mirrorUnits(scene, refracting);
    for (const CubeUnit& unit : units)
    {
        const scene::Object& object = *unit.object;
        const bool refracts = refracting(object, *unit.texture);
        const auto* plane = std::get_if<scene::Plane>(&object.shape);
        // Planes have their own mirror pass, unless the projection forms no plane image.
        const bool planeCube = plane && !unit.child && !drawsPlaneImage() &&
                               textureReflects(object.texture) && !object.noImage;
        const bool reflects = reflectsAnywhere(object, unit.child ? unit.texture : nullptr);
        if (!planeCube && (plane || object.noImage || !(reflects || refracts)))
        {
            continue;
        }
        const scene::Bounds b = scene::worldBounds(unit.child ? unit.placed : object);
        const glm::dvec3 half = 0.5 * (b.max - b.min);
        if (!planeCube && !(glm::length(half) < scene::infiniteBound))
        {
            continue; // infinite: createMaterial warns
        }
        if (cubes.size() == maxCubeMirrors)
        {
            warnNotRendered("more than " + std::to_string(maxCubeMirrors) +
                                " reflecting curved objects (the first reflect)",
                            object.loc);
            break;
        }
        int size = largest;
        const glm::dvec3 centre = 0.5 * (b.min + b.max);
        const std::optional<double> perUnit = pixelsPerUnitAt(centre, glm::length(half));
        if (perUnit && !refracts) // a refracting object magnifies what lies beyond it
        {
            // A sphere of radius r pixels on screen turns its reflected rays 2/r radians a
            // pixel at its centre: a face's 90 degrees then span about 0.8 r pixels. Faces of
            // 2r to 4r texels (r from the bound's half diagonal) keep what larger ones showed:
            // halving to r..2r cost templates/Basic_Scenes/Checkered_plane 1.3 dB, and
            // interior/atten1's glass spheres 2.1 dB.
            const double r = glm::length(half) * *perUnit;
            while (size > 16 && size >= 4.0 * r)
            {
                size /= 2;
            }
        }
        const std::size_t cubeTexels = (refracts && !planeCube ? 12u : 6u);
        while (size > 16 && texels + cubeTexels * size * size > texelBudget)
        {
            size /= 2;
        }
        texels += cubeTexels * size * size;
        if (planeCube)
        {
            // Seen from the eye's mirror image, the plane's reflection has no parallax.
            const glm::dvec4 p = mirrorPlane(object, *plane);
            const glm::dvec3 n(p);
            const double height = glm::dot(n, _rays.location) - p.w;
            const glm::dvec3 image = _rays.location - 2.0 * height * n;
            osg::ref_ptr<osgPovMaterial::CubeMirror> cube =
                new osgPovMaterial::CubeMirror(toOsgd(image), 0.5 * height, 1e7, size);
            cube->setPlane(osg::Vec4d(p.x, p.y, p.z, p.w));
            registerTree(object, cube.get(), _cubeMirrors);
            cubes.push_back(cube);
            continue;
        }
        // Nothing outside the object lies nearer its centre than its smallest half extent;
        // the near plane's corners lie √3 times as far as its centre.
        const double smallest = std::max(std::min({half.x, half.y, half.z}), 0.0);
        const double nearDistance = std::max(0.5 * smallest, 1e-4 * glm::length(half));
        osg::ref_ptr<osgPovMaterial::CubeMirror> cube =
            new osgPovMaterial::CubeMirror(toOsgd(centre), nearDistance, 1e7, size);
        registerTree(object, cube.get(), _cubeMirrors);
        cubes.push_back(cube);
        if (refracts)
        {
            // Its own surface from the same centre, however close to it.
            osg::ref_ptr<osgPovMaterial::CubeMirror> inside = new osgPovMaterial::CubeMirror(
                toOsgd(centre), 1e-4 * glm::length(half), 4.0 * glm::length(half), size);
            inside->setInside();
            registerTree(object, inside.get(), _insideCubes);
            _insideCubeOwners.emplace_back(&object, inside);
            cubes.push_back(inside);
        }
        if (unit.child)
        {
            _cubeChildren[&object] = unit.parent;
        }
    }
    return cubes;
}

std::vector<osgPovMaterial::FogParams> SceneBuilder::createFogs(const scene::Scene& scene)
{
    std::vector<osgPovMaterial::FogParams> fogs;
    for (const scene::Fog& fog : scene.fogs)
    {
        if (std::abs(fog.distance) <= 1e-10)
        {
            continue; // POV-Ray skips a fog without a distance
        }
        osgPovMaterial::FogParams f;
        if (fog.turbulent)
        {
            f.turbulent = true;
            f.turbulence = toOsg(fog.turbulence);
            f.octaves = fog.turbulenceParams.octaves;
            f.lambda = static_cast<float>(fog.turbulenceParams.lambda);
            f.omega = static_cast<float>(fog.turbulenceParams.omega);
            f.turbDepth = static_cast<float>(fog.turbDepth);
        }
        f.ground = fog.type == 2;
        f.distance = static_cast<float>(fog.distance);
        f.color = toOsg(fog.color.rgb);
        f.filter = static_cast<float>(fog.color.filter);
        f.transmit = static_cast<float>(fog.color.transmit);
        f.up = toOsg(fog.up);
        f.offset = static_cast<float>(fog.offset);
        f.alt = static_cast<float>(fog.alt);
        fogs.push_back(f);
    }
    if (fogs.size() > osgPovMaterial::SceneShading::maxFogs)
    {
        warnNotRendered("more than " + std::to_string(osgPovMaterial::SceneShading::maxFogs) +
                            " fogs (the first are drawn)",
                        scene.fogs.front().loc);
        fogs.resize(osgPovMaterial::SceneShading::maxFogs);
    }
    if (!fogs.empty() && _cameraInSolid)
    {
        fogs.clear();
    }
    return fogs;
}

namespace
{

/// Whether `point` (in the coordinates `object` is placed in) lies inside a part of `object`
/// that is not hollow. A union's or merge's own flag does not count: its children's do (a
/// union of a submarine and a hollow sphere of media around the camera holds it in no solid,
/// as povray renders advanced/abyss), and `hollow` on the union makes every child hollow.
bool insideSolid(const scene::Object& object, const glm::dvec3& point, bool hollowAbove)
{
    const bool hollow = hollowAbove || object.hollow;
    const auto* csg = std::get_if<scene::Csg>(&object.shape);
    if (csg && csg->children && !object.inverse &&
        (csg->kind == scene::CsgKind::Union || csg->kind == scene::CsgKind::Merge))
    {
        const glm::dvec3 local = object.transform.inverted().point(point);
        return std::any_of(csg->children->begin(), csg->children->end(),
                           [&](const scene::Object& child)
                           { return insideSolid(child, local, hollow); });
    }
    return !hollow && !scene::unsupportedPart(object, scene::Query::Inside) &&
           !scene::patchPart(object) && scene::inside(object, point);
}

} // namespace

glm::dvec3 SceneBuilder::constantAtmosphereExtinction(const scene::Scene& scene,
                                                      const std::vector<scene::Media>& atmosphere)
{
    glm::dvec3 extinction(0.0);
    if (atmosphere.empty() || _cameraInSolid)
    {
        return extinction; // no media, or none that POV-Ray's rays see
    }
    const bool lightsDimmed =
        std::any_of(scene.lights.begin(), scene.lights.end(),
                    [](const scene::LightSource& l) { return l.mediaAttenuation; });
    for (const scene::Media& media : atmosphere)
    {
        if (!media.densities.empty())
        {
            if (lightsDimmed)
            {
                warnNotRendered("light_source media_attenuation through patterned media",
                                scene.lights.front().loc);
            }
            continue;
        }
        extinction += media.extinctionCoefficient();
    }
    return extinction;
}

bool SceneBuilder::cameraInsideSolid(const scene::Scene& scene) const
{
    return std::any_of(scene.objects.begin(), scene.objects.end(),
                       [&](const scene::Object& object)
                       { return insideSolid(object, _rays.location, false); });
}

osg::ref_ptr<osg::Node> SceneBuilder::createSky(const scene::SkySphere& sky,
                                                const glm::dvec3& background, int version)
{
    if (sky.pigments.empty())
    {
        return nullptr; // POV-Ray's sky without a pigment shows the background
    }
    osgPovMaterial::SkyParams p;
    p.layers.clear();
    for (const scene::Pigment& pigment : sky.pigments)
    {
        warnUntypedPattern("pigment", pigment.pattern != nullptr, pigment.unrendered);
        if (pigment.unrendered && !pigment.pattern)
        {
            // An untyped pattern: leave it out rather than guess a colour.
            continue;
        }
        osgPovMaterial::SkyLayer layer;
        layer.pigment = toOsg(pigment.color.rgb);
        layer.filter = static_cast<float>(pigment.color.filter);
        layer.transmit = static_cast<float>(pigment.color.transmit);
        if (pigment.pattern)
        {
            // The sky's transform stands where an object's would: directions go through its
            // inverse.
            layer.pattern = createPattern(*pigment.pattern, sky.transform.matrix, sky.loc);
        }
        p.layers.push_back(layer);
    }
    if (p.layers.empty())
    {
        return nullptr; // the background shows
    }
    p.legacy = version < 370;
    p.emission = toOsg(sky.emission);
    p.background = toOsg(background);
    return _materials->createSky(p);
}

scene::PigmentPattern SceneBuilder::readableOn(const scene::Object& object,
                                               const scene::PigmentPattern& pattern,
                                               const char* what)
{
    if (!pattern.uvMapping)
    {
        return pattern;
    }
    const bool normal = std::string_view(what) == "normal";
    if (std::holds_alternative<scene::Mesh>(object.shape) && !normal)
    {
        return pattern; // the mesh's geometry carries its uv coordinates (a bicubic_patch's too)
    }
    // povray reads the points of the shapes that have no uv coordinates (a cylinder, a plane,
    // ...): only those that have them are drawn otherwise here.
    const bool povHasUv = normal || std::holds_alternative<scene::Sphere>(object.shape) ||
                          std::holds_alternative<scene::Box>(object.shape) ||
                          std::holds_alternative<scene::Torus>(object.shape) ||
                          std::holds_alternative<scene::Lathe>(object.shape) ||
                          std::holds_alternative<scene::Sor>(object.shape) ||
                          std::holds_alternative<scene::Ovus>(object.shape);
    if (povHasUv)
    {
        warnNotRendered(std::string(what) + " uv_mapping on a " +
                            scene::shapeKeyword(object.shape) + " (its points are read)",
                        object.loc);
    }
    scene::PigmentPattern points = pattern;
    points.uvMapping = false;
    return points;
}

osgPovMaterial::MaterialParams SceneBuilder::createMaterial(const scene::Object& object,
                                                            const scene::Texture& t,
                                                            const glm::dmat4& textureToGeometry)
{
    warnUntyped(t.unrendered);
    warnUntypedPattern("pigment", t.pigment.pattern != nullptr, t.pigment.unrendered);
    warnUntypedPattern("normal", t.normal.pattern != nullptr, t.normal.unrendered);
    warnUntyped(t.finish.unrendered);
    osgPovMaterial::MaterialParams m;
    if (t.pigment.pattern)
    {
        m.pattern = createPattern(readableOn(object, *t.pigment.pattern, "pigment"),
                                  textureToGeometry, object.loc);
    }
    if (t.normal.pattern)
    {
        m.normal =
            createNormal(*t.normal.pattern, readableOn(object, t.normal.pattern->pattern, "normal"),
                         textureToGeometry, object.loc);
    }
    m.pigment = toOsg(t.pigment.color.rgb);
    m.filter = static_cast<float>(t.pigment.color.filter);
    m.transmit = static_cast<float>(t.pigment.color.transmit);
    m.ambient = _radiosityReplacesAmbient ? osg::Vec3() : toOsg(t.finish.ambient);
    m.emission = toOsg(t.finish.emission);
    m.diffuse = static_cast<float>(t.finish.diffuse);
    m.backDiffuse = static_cast<float>(t.finish.backDiffuse);
    m.brilliance = static_cast<float>(t.finish.brilliance);
    m.phong = static_cast<float>(t.finish.phong);
    m.phongSize = static_cast<float>(t.finish.phongSize);
    m.specular = static_cast<float>(t.finish.specular);
    m.specularExponent = static_cast<float>(t.finish.roughnessExponent);
    m.metallic = static_cast<float>(t.finish.metallic);
    m.crand = static_cast<float>(t.finish.crand);
    m.irid = static_cast<float>(t.finish.irid);
    m.iridThickness = static_cast<float>(t.finish.iridThickness);
    m.iridTurbulence = static_cast<float>(t.finish.iridTurbulence);
    m.iridWavelength = toOsg(_iridWavelength);
    m.iridNoiseGenerator = static_cast<int>(_noiseGenerator);
    m.conserveEnergy = t.finish.conserveEnergy;
    // With max_trace_level 1 POV-Ray traces no reflected ray either.
    if (t.finish.reflects() && _maxTraceLevel >= 2)
    {
        const auto mirror = _mirrors.find(&object);
        const auto cube = _cubeMirrors.find(&object);
        if (mirror == _mirrors.end() && cube == _cubeMirrors.end())
        {
            warnNotRendered("reflection of a surface without a mirror (infinite, or past the "
                            "mirrors drawn)",
                            object.loc);
        }
        else
        {
            if (t.finish.reflectionFresnel)
            {
                // Without an interior POV-Ray's ior is 1: fresnel gives the minimum.
                const auto interior = _objectInteriors.find(&object);
                m.reflectionFresnelIor = static_cast<float>(
                    interior == _objectInteriors.end() ? 1.0 : interior->second.ior);
            }
            if (mirror != _mirrors.end())
            {
                m.mirror = mirror->second->texture();
            }
            else
            {
                m.mirrorCube = cube->second->texture();
                m.mirrorCubeCentre = osg::Vec3(cube->second->centre());
            }
            m.reflectionMin = toOsg(t.finish.reflectionMin);
            m.reflectionMax = toOsg(t.finish.reflectionMax);
            m.reflectionFalloff = static_cast<float>(t.finish.reflectionFalloff);
            m.reflectionPower = static_cast<float>(t.finish.reflectionPower);
            m.reflectionMetallic = static_cast<float>(t.finish.reflectionMetallic);
        }
    }
    // A transmitted ray bends through a refracting interior (level 2 and 3: in and out).
    const auto interior = _objectInteriors.find(&object);
    const auto inside = _insideCubes.find(&object);
    const auto surroundings = _cubeMirrors.find(&object);
    if (interior != _objectInteriors.end() && inside != _insideCubes.end() &&
        surroundings != _cubeMirrors.end())
    {
        m.ior = static_cast<float>(interior->second.ior);
        m.insideCube = inside->second->texture();
        m.mirrorCube = surroundings->second->texture();
        m.mirrorCubeCentre = osg::Vec3(surroundings->second->centre());
        m.fadeColor = toOsg(interior->second.fadeColor);
        m.fadeDistance = static_cast<float>(interior->second.fadeDistance);
        m.fadePower = static_cast<float>(interior->second.fadePower);
    }
    m.doubleIlluminate = object.doubleIlluminate;
    m.drawSide = _drawSide;
    return m;
}

osg::ref_ptr<osg::Group> SceneBuilder::createShadowedScene(const scene::Scene& scene)
{
    std::vector<osgShadowExt::ShadowLight> lights;
    bool anyShadow = false;
    for (const scene::LightSource& light : scene.lights)
    {
        lights.push_back(createShadowLight(light));
        anyShadow = anyShadow || lights.back().kind != osgShadowExt::ShadowLight::Kind::None;
    }
    _shadows = _options.shadows && anyShadow;
    if (!_shadows)
    {
        return nullptr;
    }
    // What casts: every finite object that is not no_shadow (infinite ones would give the
    // orthographic maps an infinite window); the maps start before the infinite ones.
    osg::BoundingBox casters;
    for (const scene::Object& object : scene.objects)
    {
        if (object.noShadow || std::holds_alternative<scene::UnrenderedShape>(object.shape))
        {
            continue;
        }
        const std::optional<scene::Bounds> b = drawnBox(object);
        if (b && glm::length(b->max - b->min) <= 0.0)
        {
            continue;
        }
        if (!b)
        {
            const auto* plane = std::get_if<scene::Plane>(&object.shape);
            const glm::dvec4 p = plane ? worldPlane(object, *plane) : glm::dvec4(0.0);
            const double eyeSide = glm::dot(glm::dvec3(p), _rays.location) - p.w;
            for (std::size_t i = 0; i < lights.size(); ++i)
            {
                lights[i].unboundedCasterDistance =
                    std::min(lights[i].unboundedCasterDistance,
                             unboundedCasterDistance(object, scene.lights[i].position));
                // A plane between the light and the eye (a cloud layer, a ceiling) shadows
                // what is seen.
                const double lightSide = glm::dot(glm::dvec3(p), scene.lights[i].position) - p.w;
                lights[i].unboundedCasterInView =
                    lights[i].unboundedCasterInView || (plane && lightSide * eyeSide < 0.0);
            }
            continue;
        }
        casters.expandBy(toOsg(b->min));
        casters.expandBy(toOsg(b->max));
    }
    osg::ref_ptr<osgShadow::ShadowedScene> shadowed = new osgShadow::ShadowedScene;
    shadowed->setName("povShadows");
    shadowed->getShadowSettings()->setCastsShadowTraversalMask(castsShadowMask);
    shadowed->getShadowSettings()->setReceivesShadowTraversalMask(receivesShadowMask);
    osg::ref_ptr<osgShadowExt::ShadowAtlas> atlas = new osgShadowExt::ShadowAtlas;
    atlas->getSettings()->setMapSize(_options.shadowMapSize);
    atlas->getSettings()->setMaxAreaSamples(_options.maxAreaSamples);
    atlas->getSettings()->setLargeAreaMethod(
        _options.filteredLargeAreas ? osgShadowExt::ShadowSettings::LargeAreaMethod::Filtered
                                    : osgShadowExt::ShadowSettings::LargeAreaMethod::CoarseGrid);
    atlas->getSettings()->setStaticScene(!_options.shadowsEveryFrame);
    // Sized for the main view from the first view culled, which may be a radiosity pass.
    atlas->getSettings()->setViewEdge(
        static_cast<unsigned>(std::max(_options.imageWidth, _options.imageHeight)));
    _shadowSettings = atlas->getSettings();
    atlas->setLights(lights);
    atlas->setCasterBounds(casters);
    shadowed->setShadowTechnique(atlas.get());
    for (osg::Program* program : _materials->programs())
    {
        osgShadowExt::ShadowAtlas::addReceiverShader(*program);
    }
    return shadowed;
}

osgShadowExt::ShadowLight SceneBuilder::createShadowLight(const scene::LightSource& light)
{
    using Kind = osgShadowExt::ShadowLight::Kind;
    osgShadowExt::ShadowLight s;
    s.position = osg::Vec3d(light.position.x, light.position.y, light.position.z);
    glm::dvec3 axis = light.pointAt - light.position;
    if (glm::length(axis) > 0.0)
    {
        axis = glm::normalize(axis);
    }
    else
    {
        axis = glm::dvec3(0.0, 0.0, 1.0);
    }
    s.direction = osg::Vec3d(axis.x, axis.y, axis.z);
    if (light.shadowless)
    {
        s.kind = Kind::None;
        return s;
    }
    if (light.parallel || light.type == scene::LightSource::Type::Cylinder)
    {
        s.kind = Kind::Parallel;
        if (light.type == scene::LightSource::Type::Cylinder)
        {
            s.cylinderRadius = std::max(light.falloff, 0.0);
        }
    }
    else if (light.type == scene::LightSource::Type::Spot)
    {
        s.kind = Kind::Spot;
        // No light arrives beyond the falloff angle, or the radius when falloff < radius;
        // cosR ≤ 0 (radius ≥ 90°) leaves only the forward hemisphere (pov-model.md §4.3).
        const double edge = light.radius >= 90.0 ? 90.0 : std::max(light.radius, light.falloff);
        s.spotHalfAngle = std::min(edge, 90.0);
    }
    if (light.isArea)
    {
        if (light.area.jitter)
        {
            warnNotRendered("area_light jitter (the regular grid is used)", light.loc);
        }
        if (light.area.orient)
        {
            warnNotRendered("area_light orient per shaded point (the grid faces the casters)",
                            light.loc);
        }
        s.axis1 = toOsgd(light.area.axis1);
        s.axis2 = toOsgd(light.area.axis2);
        s.size1 = light.area.size1;
        s.size2 = light.area.size2;
        s.circular = light.area.circular;
        s.orient = light.area.orient;
        s.adaptive = light.area.adaptive;
    }
    return s;
}

osgPovMaterial::LightParams SceneBuilder::createLight(const scene::LightSource& light)
{
    if (light.isArea && light.area.areaIllumination)
    {
        warnNotRendered("area_illumination (shading from the centre)", light.loc);
    }
    osgPovMaterial::LightParams l;
    l.position = toOsg(light.position);
    l.color = toOsg(light.color);
    l.pointAt = toOsg(light.pointAt);
    l.parallel = light.parallel;
    l.shadowless = light.shadowless;
    l.fadeDistance = static_cast<float>(light.fadeDistance);
    l.fadePower = static_cast<float>(light.fadePower);
    l.tightness = static_cast<float>(light.tightness);
    if (light.type == scene::LightSource::Type::Spot)
    {
        l.cone = osgPovMaterial::LightParams::Cone::Spot;
        l.radius = static_cast<float>(std::cos(glm::radians(light.radius)));
        l.falloff = static_cast<float>(std::cos(glm::radians(light.falloff)));
    }
    else if (light.type == scene::LightSource::Type::Cylinder)
    {
        l.cone = osgPovMaterial::LightParams::Cone::Cylinder;
        l.radius = static_cast<float>(light.radius);
        l.falloff = static_cast<float>(light.falloff);
    }
    return l;
}

void SceneBuilder::warnNotRendered(const std::string& feature, const scene::SourceLoc& loc)
{
    if (_warned.insert(feature).second)
    {
        _diagnostics.report(
            scene::Diagnostic{scene::Severity::Warning, loc, "not rendered yet: " + feature, {}});
    }
}

} // namespace osgPov::builder
