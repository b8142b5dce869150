// SPDX-License-Identifier: MIT
#include "Tessellate.h"

#include "ClipMesh.h"
#include "HeightFieldMesh.h"
#include "ImplicitSurface.h"
#include "JuliaFractalMesh.h"
#include "ParametricMesh.h"
#include "SphereSweepMesh.h"
#include "SplineMesh.h"
#include "scene/PolynomialShape.h"

#include "TextMesh.h"

#include "scene/Intersect.h"
#include "scene/Overloaded.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace osgPov::builder
{

using scene::Overloaded;

namespace
{

class MeshWriter
{
public:
    explicit MeshWriter(TriangleMesh& mesh) : _mesh(mesh) {}

    std::uint32_t vertex(const glm::dvec3& p, const glm::dvec3& n)
    {
        _mesh.positions.push_back(p);
        _mesh.normals.push_back(n);
        return static_cast<std::uint32_t>(_mesh.positions.size() - 1);
    }
    std::uint32_t vertex(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec2& uv)
    {
        _mesh.uvs.push_back(uv);
        return vertex(p, n);
    }
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c)
    {
        _mesh.triangles.push_back({a, b, c});
    }
    void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d)
    {
        triangle(a, b, c);
        triangle(a, c, d);
    }

private:
    TriangleMesh& _mesh;
};

int segmentsOf(const Tessellation& t)
{
    return std::max(8, t.sphereSegments);
}

TriangleMesh sphereMesh(const scene::Sphere& sphere, const Tessellation& t)
{
    TriangleMesh mesh;
    MeshWriter w(mesh);
    const int segments = segmentsOf(t);
    const int rings = std::max(4, segments / 2);
    const double r = std::abs(sphere.radius);
    const std::uint32_t top = w.vertex(sphere.center + glm::dvec3(0, r, 0), {0, 1, 0});
    for (int i = 1; i < rings; ++i)
    {
        const double theta = M_PI * i / rings; // from +y down to −y
        for (int s = 0; s < segments; ++s)
        {
            const double phi = 2.0 * M_PI * s / segments;
            const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                               -std::sin(theta) * std::sin(phi));
            w.vertex(sphere.center + r * n, n);
        }
    }
    const std::uint32_t bottom = w.vertex(sphere.center - glm::dvec3(0, r, 0), {0, -1, 0});
    auto at = [&](int ring, int s)
    { return static_cast<std::uint32_t>(1 + (ring - 1) * segments + (s % segments)); };
    for (int s = 0; s < segments; ++s)
    {
        w.triangle(top, at(1, s), at(1, s + 1));
        w.triangle(bottom, at(rings - 1, s + 1), at(rings - 1, s));
        for (int i = 1; i < rings - 1; ++i)
        {
            w.quad(at(i, s), at(i + 1, s), at(i + 1, s + 1), at(i, s + 1));
        }
    }
    mesh.solid = true;
    return mesh;
}

/// `base` raised to `power`, keeping its sign: the superquadric's signed power.
double signedPower(double base, double power)
{
    return std::copysign(std::pow(std::abs(base), power), base);
}

/// A superellipsoid as a sphere's rings and segments mapped onto it: the point at latitude v
/// and longitude u is (c(v)^n c(u)^e, c(v)^n s(u)^e, s(v)^n) with signed powers, its normal
/// the same with the powers 2 − n and 2 − e. The flat faces of a box-like one take few
/// triangles, its rounded edges many.
TriangleMesh superellipsoidMesh(const scene::Superellipsoid& shape, const Tessellation& t)
{
    TriangleMesh mesh;
    MeshWriter w(mesh);
    const int segments = segmentsOf(t);
    const int rings = std::max(4, segments / 2);
    const double e = std::max(shape.e, 1e-4);
    const double n = std::max(shape.n, 1e-4);
    // In the sphere's frame (its pole along y), swapped to z below.
    const auto at = [&](double theta, double phi, glm::dvec3& normal)
    {
        const double cv = std::sin(theta); // the ring's radius: cos of the latitude
        const double sv = std::cos(theta);
        const double cu = std::cos(phi);
        const double su = -std::sin(phi);
        const glm::dvec3 nn(signedPower(cv, 2.0 - n) * signedPower(cu, 2.0 - e),
                            signedPower(sv, 2.0 - n),
                            signedPower(cv, 2.0 - n) * signedPower(su, 2.0 - e));
        const double length = glm::length(nn);
        normal = length > 0.0 ? glm::dvec3(nn.x, nn.z, nn.y) / length
                              : glm::dvec3(0.0, 0.0, sv < 0.0 ? -1.0 : 1.0);
        return glm::dvec3(signedPower(cv, n) * signedPower(cu, e),
                          signedPower(cv, n) * signedPower(su, e), signedPower(sv, n));
    };
    glm::dvec3 normal;
    const std::uint32_t top = w.vertex(glm::dvec3(0, 0, 1), {0, 0, 1});
    for (int i = 1; i < rings; ++i)
    {
        for (int s = 0; s < segments; ++s)
        {
            const glm::dvec3 p = at(M_PI * i / rings, 2.0 * M_PI * s / segments, normal);
            w.vertex(p, normal);
        }
    }
    const std::uint32_t bottom = w.vertex(glm::dvec3(0, 0, -1), {0, 0, -1});
    auto index = [&](int ring, int s)
    { return static_cast<std::uint32_t>(1 + (ring - 1) * segments + (s % segments)); };
    // Swapping y and z mirrors the sphere's winding: each face is written the other way round.
    for (int s = 0; s < segments; ++s)
    {
        w.triangle(top, index(1, s + 1), index(1, s));
        w.triangle(bottom, index(rings - 1, s), index(rings - 1, s + 1));
        for (int i = 1; i < rings - 1; ++i)
        {
            w.quad(index(i, s), index(i, s + 1), index(i + 1, s + 1), index(i + 1, s));
        }
    }
    mesh.solid = true;
    return mesh;
}

/// A blob: its field's level set, by marching tetrahedra over the box of its components
/// (grown by two cells, so that the surface never reaches the box).
TriangleMesh blobMesh(const scene::Blob& blob, const Tessellation& t)
{
    glm::dvec3 lo;
    glm::dvec3 hi;
    if (!scene::blobBounds(blob, lo, hi))
    {
        return {};
    }
    const double margin =
        2.0 * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) / std::max(1, t.implicitCells);
    const ImplicitFunction f{[&](const glm::dvec3& p) { return scene::evaluate(blob, p); },
                             [&](const glm::dvec3& p) { return scene::gradient(blob, p); }};
    return meshImplicit(f, {lo - margin, hi + margin}, t.implicitCells, true);
}

/// An isosurface: F − threshold's level set by marching tetrahedra over its container. Closed
/// (POV-Ray's default), the surface is the boundary of {F < T} ∩ container: the level set of
/// max(F − T, d), d the container's own distance-like field (negative inside), over a grid a
/// little larger than the container, so that its caps lie on the container and the creases
/// where they meet the surface are found by root finding too. An open one is cut there.
TriangleMesh isosurfaceMesh(const scene::Isosurface& iso, const Tessellation& t)
{
    if (!iso.function)
    {
        return {};
    }
    const scene::FunctionCode& code = *iso.function;
    const scene::Container& c = iso.container;
    const double h = iso.accuracy; // POV-Ray's normals are differences of this step
    const int cells = std::max(1, t.implicitCells);
    const glm::dvec3 centre = c.sphere ? c.center : 0.5 * (c.lo + c.hi);
    const glm::dvec3 half = c.sphere ? glm::dvec3(c.radius) : 0.5 * (c.hi - c.lo);
    const double longest = std::max({half.x, half.y, half.z});
    // The container's field, and its gradient (the outward normal of the nearest face).
    const auto container = [&](const glm::dvec3& p, glm::dvec3* normal)
    {
        const glm::dvec3 q = p - centre;
        if (c.sphere)
        {
            if (normal)
            {
                *normal = q;
            }
            return glm::length(q) - c.radius;
        }
        int axis = 0;
        double d = -HUGE_VAL;
        for (int a = 0; a < 3; ++a)
        {
            const double da = std::abs(q[a]) - half[a];
            if (da > d)
            {
                d = da;
                axis = a;
            }
        }
        if (normal)
        {
            *normal = glm::dvec3(0.0);
            (*normal)[axis] = q[axis] < 0.0 ? -1.0 : 1.0;
        }
        return d;
    };
    const double hair = 1e-9 * longest;
    const ImplicitFunction f{[&](const glm::dvec3& p)
                             {
                                 const double v = code.at(p) - iso.threshold;
                                 return iso.open ? v : std::max(v, container(p, nullptr) - hair);
                             },
                             [&](const glm::dvec3& p)
                             {
                                 glm::dvec3 n;
                                 if (!iso.open && container(p, &n) > code.at(p) - iso.threshold)
                                 {
                                     return n;
                                 }
                                 return code.gradient(p, h);
                             }};
    // A thin container (benchmark.pov's floor: 30 by 30 by 0.2, a surface 0.01 to 0.04 above
    // its bottom; thinner than an eighth of its longest side) gets finer cells across its thin
    // sides: at least 32 (or `cells`).
    const bool thin = !c.sphere && std::min({half.x, half.y, half.z}) < longest / 8.0;
    const int fewestAcross = thin ? std::max(4, std::min(cells, 32)) : 4;
    if (iso.open && !c.sphere)
    {
        return meshImplicit(f, {c.lo, c.hi}, gridCells({c.lo, c.hi}, cells, fewestAcross), false);
    }
    if (thin)
    {
        // A thin box: its cells and two more on each side, its faces on nodes, which count
        // inside where the function is (the hair), so that a surface closer to a face than a
        // cell still has inside nodes under it.
        const glm::ivec3 inner = gridCells({c.lo, c.hi}, cells, fewestAcross);
        const glm::dvec3 step = (c.hi - c.lo) / glm::dvec3(inner);
        TriangleMesh mesh =
            meshImplicit(f, {c.lo - 2.0 * step, c.hi + 2.0 * step}, inner + glm::ivec3(4), false);
        mesh.solid = true;
        return mesh;
    }
    const double margin = 2.0 * longest / cells;
    TriangleMesh mesh =
        meshImplicit(f, {centre - half - margin, centre + half + margin}, cells, false);
    if (iso.open)
    {
        clipMesh(
            mesh, [&](const glm::dvec3& p) { return container(p, nullptr) <= 0.0; }, 2.0 * margin);
    }
    mesh.solid = !iso.open;
    return mesh;
}

/// A cylinder or cone between two circles, closed by discs unless `open`. A radius of 0 makes
/// an apex, one shared vertex.
TriangleMesh frustumMesh(const glm::dvec3& base, double baseRadius, const glm::dvec3& cap,
                         double capRadius, bool open, const Tessellation& t)
{
    TriangleMesh mesh;
    MeshWriter w(mesh);
    const int segments = segmentsOf(t);
    const glm::dvec3 axisVector = cap - base;
    const double height = glm::length(axisVector);
    const glm::dvec3 axis = axisVector / height;
    glm::dvec3 u, v;
    frameAround(axis, u, v);
    const double r0 = std::abs(baseRadius);
    const double r1 = std::abs(capRadius);
    // The side's normal leans towards the narrow end by the slope (r0 − r1) / height.
    const double slope = (r0 - r1) / height;
    std::vector<std::uint32_t> ring0, ring1;
    for (int s = 0; s < segments; ++s)
    {
        const double phi = 2.0 * M_PI * s / segments;
        const glm::dvec3 radial = std::cos(phi) * u + std::sin(phi) * v;
        const glm::dvec3 n = glm::normalize(radial + slope * axis);
        ring0.push_back(w.vertex(base + r0 * radial, n));
        ring1.push_back(w.vertex(cap + r1 * radial, n));
    }
    for (int s = 0; s < segments; ++s)
    {
        const std::size_t a = static_cast<std::size_t>(s);
        const std::size_t b = static_cast<std::size_t>((s + 1) % segments);
        if (r0 > 0.0)
        {
            w.triangle(ring0[a], ring0[b], ring1[r1 > 0.0 ? b : a]);
        }
        if (r1 > 0.0)
        {
            w.triangle(ring0[r0 > 0.0 ? a : b], ring1[b], ring1[a]);
        }
    }
    if (!open)
    {
        // End discs: their own vertices (a flat normal) at the same positions as the rim.
        auto disc = [&](const glm::dvec3& centre, double r, const glm::dvec3& n, bool flip)
        {
            if (r <= 0.0)
            {
                return;
            }
            const std::uint32_t c = w.vertex(centre, n);
            std::vector<std::uint32_t> rim;
            for (int s = 0; s < segments; ++s)
            {
                const double phi = 2.0 * M_PI * s / segments;
                rim.push_back(w.vertex(centre + r * (std::cos(phi) * u + std::sin(phi) * v), n));
            }
            for (int s = 0; s < segments; ++s)
            {
                const std::uint32_t a = rim[static_cast<std::size_t>(s)];
                const std::uint32_t b = rim[static_cast<std::size_t>((s + 1) % segments)];
                flip ? w.triangle(c, b, a) : w.triangle(c, a, b);
            }
        };
        disc(base, r0, -axis, true);
        disc(cap, r1, axis, false);
    }
    mesh.solid = !open;
    return mesh;
}

TriangleMesh torusMesh(const scene::Torus& torus, const Tessellation& t)
{
    TriangleMesh mesh;
    MeshWriter w(mesh);
    const int around = segmentsOf(t);
    const int tube = std::max(8, around / 2);
    const double major = torus.major;
    const double minor = std::abs(torus.minor);
    for (int i = 0; i < around; ++i)
    {
        const double phi = 2.0 * M_PI * i / around;
        const glm::dvec3 radial(std::cos(phi), 0.0, -std::sin(phi));
        for (int j = 0; j < tube; ++j)
        {
            const double theta = 2.0 * M_PI * j / tube;
            const glm::dvec3 n = std::cos(theta) * radial + std::sin(theta) * glm::dvec3(0, 1, 0);
            w.vertex(major * radial + minor * n, n);
        }
    }
    auto at = [&](int i, int j)
    { return static_cast<std::uint32_t>((i % around) * tube + (j % tube)); };
    for (int i = 0; i < around; ++i)
    {
        for (int j = 0; j < tube; ++j)
        {
            w.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
    mesh.solid = true;
    return mesh;
}

TriangleMesh discMesh(const scene::Disc& disc, const Tessellation& t)
{
    TriangleMesh mesh;
    MeshWriter w(mesh);
    const int segments = segmentsOf(t);
    glm::dvec3 u, v;
    frameAround(disc.normal, u, v);
    const double outer = std::abs(disc.radius);
    const double hole = std::min(std::abs(disc.holeRadius), outer);
    std::vector<std::uint32_t> rimOuter, rimInner;
    const std::uint32_t centre = hole > 0.0 ? 0 : w.vertex(disc.center, disc.normal);
    for (int s = 0; s < segments; ++s)
    {
        const double phi = 2.0 * M_PI * s / segments;
        const glm::dvec3 radial = std::cos(phi) * u + std::sin(phi) * v;
        rimOuter.push_back(w.vertex(disc.center + outer * radial, disc.normal));
        if (hole > 0.0)
        {
            rimInner.push_back(w.vertex(disc.center + hole * radial, disc.normal));
        }
    }
    for (int s = 0; s < segments; ++s)
    {
        const std::size_t a = static_cast<std::size_t>(s);
        const std::size_t b = static_cast<std::size_t>((s + 1) % segments);
        if (hole > 0.0)
        {
            w.quad(rimInner[a], rimOuter[a], rimOuter[b], rimInner[b]);
        }
        else
        {
            w.triangle(centre, rimOuter[a], rimOuter[b]);
        }
    }
    return mesh;
}

TriangleMesh triangleMesh(const scene::Triangle& triangle)
{
    TriangleMesh mesh;
    MeshWriter w(mesh);
    const auto& p = triangle.points;
    if (scene::isDegenerate(triangle))
    {
        return mesh; // POV-Ray drops it too ("Degenerate triangle. Please remove.")
    }
    const glm::dvec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
    const glm::dvec3 flat = cross / glm::length(cross);
    for (std::size_t i = 0; i < 3; ++i)
    {
        w.vertex(p[i], triangle.smooth ? triangle.normals[i] : flat);
    }
    w.triangle(0, 1, 2);
    return mesh;
}

/// Appends the faces of `mesh` whose first corner wears `texture` (all when `anyTexture`).
/// Smooth corners that share a vertex, a normal and a uv share one output vertex; a flat face
/// gets three of its own, so each carries the face normal. Where the mesh has uv coordinates,
/// every output vertex gets one: a face written without uv_vectors is at <0, 0>, as in povray.
void addMeshFaces(const scene::MeshData& mesh, bool anyTexture, int texture, TriangleMesh& out)
{
    MeshWriter w(out);
    const bool withUv = !mesh.uvs.empty();
    std::map<std::array<std::uint32_t, 3>, std::uint32_t> shared;
    for (const scene::MeshTriangle& face : mesh.triangles)
    {
        if (!anyTexture && face.textures[0] != texture)
        {
            continue;
        }
        const glm::dvec3& p0 = mesh.vertices[face.vertices[0]];
        const glm::dvec3 cross =
            glm::cross(mesh.vertices[face.vertices[1]] - p0, mesh.vertices[face.vertices[2]] - p0);
        const double area = glm::length(cross);
        if (!(area > 1e-10))
        {
            continue; // never seen in POV-Ray either
        }
        const glm::dvec3 flat = cross / area;
        std::array<std::uint32_t, 3> index{};
        for (std::size_t k = 0; k < 3; ++k)
        {
            const glm::dvec3& p = mesh.vertices[face.vertices[k]];
            const glm::dvec2 uv = face.hasUv ? mesh.uvs[face.uvs[k]] : glm::dvec2(0.0);
            const auto add = [&](const glm::dvec3& n)
            { return withUv ? w.vertex(p, n, uv) : w.vertex(p, n); };
            if (!face.smooth)
            {
                index[k] = add(flat);
                continue;
            }
            const glm::dvec3& n = mesh.normals[face.normals[k]];
            // uv index ~0: the face has none (<0, 0>).
            const std::array<std::uint32_t, 3> key = {face.vertices[k], face.normals[k],
                                                      face.hasUv ? face.uvs[k] : ~0u};
            const auto [it, inserted] = shared.try_emplace(key, 0u);
            if (inserted)
            {
                // A zero normal, which POV-Ray cannot shade either, takes the face's.
                it->second = add(glm::dot(n, n) > 0.0 ? n : flat);
            }
            index[k] = it->second;
        }
        w.triangle(index[0], index[1], index[2]);
    }
}

TriangleMesh meshMesh(const scene::Mesh& mesh)
{
    TriangleMesh out;
    if (mesh.data)
    {
        addMeshFaces(*mesh.data, true, -1, out);
        // POV-Ray gives a mesh an inside only through inside_vector.
        out.solid = mesh.data->insideVector.has_value();
    }
    return out;
}

} // namespace

std::vector<MeshPart> tessellateMeshParts(const scene::MeshData& mesh, bool* perCornerTextures)
{
    std::vector<MeshPart> parts;
    bool perCorner = false;
    for (const scene::MeshTriangle& face : mesh.triangles)
    {
        perCorner = perCorner || face.textures[1] != face.textures[0] ||
                    face.textures[2] != face.textures[0];
        const bool known =
            std::any_of(parts.begin(), parts.end(),
                        [&](const MeshPart& p) { return p.texture == face.textures[0]; });
        if (!known)
        {
            parts.push_back({face.textures[0], {}});
        }
    }
    for (MeshPart& part : parts)
    {
        addMeshFaces(mesh, parts.size() == 1, part.texture, part.mesh);
        part.mesh.solid = mesh.insideVector.has_value();
    }
    if (perCornerTextures)
    {
        *perCornerTextures = perCorner;
    }
    return parts;
}

TriangleMesh tessellateBox(const glm::dvec3& corner1, const glm::dvec3& corner2)
{
    TriangleMesh mesh;
    MeshWriter w(mesh);
    const glm::dvec3 lo = glm::min(corner1, corner2);
    const glm::dvec3 hi = glm::max(corner1, corner2);
    // One quad per face: the axis it faces, and whether it is the high side.
    for (int axis = 0; axis < 3; ++axis)
    {
        for (int side = 0; side < 2; ++side)
        {
            const int a = (axis + 1) % 3;
            const int b = (axis + 2) % 3;
            glm::dvec3 n(0.0);
            n[axis] = side ? 1.0 : -1.0;
            const double corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            std::uint32_t index[4];
            for (int c = 0; c < 4; ++c)
            {
                glm::dvec3 p;
                p[axis] = side ? hi[axis] : lo[axis];
                p[a] = corners[c][0] ? hi[a] : lo[a];
                p[b] = corners[c][1] ? hi[b] : lo[b];
                index[c] = w.vertex(p, n);
            }
            // (a, b, axis) is right-handed, so this order faces +axis; flip for the low side.
            side ? w.quad(index[0], index[1], index[2], index[3])
                 : w.quad(index[0], index[3], index[2], index[1]);
        }
    }
    mesh.solid = true;
    return mesh;
}

void frameAround(const glm::dvec3& axis, glm::dvec3& u, glm::dvec3& v)
{
    const glm::dvec3 helper =
        std::abs(axis.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
    u = glm::normalize(glm::cross(helper, axis));
    v = glm::cross(axis, u);
}

void transformMesh(TriangleMesh& mesh, const glm::dmat4& matrix)
{
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(matrix)));
    for (glm::dvec3& p : mesh.positions)
    {
        p = glm::dvec3(matrix * glm::dvec4(p, 1.0));
    }
    for (glm::dvec3& n : mesh.normals)
    {
        n = glm::normalize(normalMatrix * n);
    }
    if (glm::determinant(glm::dmat3(matrix)) < 0.0)
    {
        for (auto& t : mesh.triangles)
        {
            std::swap(t[1], t[2]); // a mirror turns the winding inside out
        }
    }
}

TriangleMesh tessellate(const scene::Shape& shape, const Tessellation& tessellation)
{
    return std::visit(
        Overloaded{
            [&](const scene::Sphere& s) { return sphereMesh(s, tessellation); },
            [&](const scene::Box& b) { return tessellateBox(b.corner1, b.corner2); },
            [&](const scene::Cylinder& c)
            { return frustumMesh(c.base, c.radius, c.cap, c.radius, c.open, tessellation); },
            [&](const scene::Cone& c)
            { return frustumMesh(c.base, c.baseRadius, c.cap, c.capRadius, c.open, tessellation); },
            [&](const scene::Torus& t) { return torusMesh(t, tessellation); },
            [&](const scene::Disc& d) { return discMesh(d, tessellation); },
            [&](const scene::Triangle& t) { return triangleMesh(t); },
            [&](const scene::Mesh& m) { return meshMesh(m); },
            [&](const scene::Superellipsoid& e) { return superellipsoidMesh(e, tessellation); },
            [&](const scene::Blob& b) { return blobMesh(b, tessellation); },
            [&](const scene::Isosurface& i) { return isosurfaceMesh(i, tessellation); },
            [&](const scene::HeightField& h) { return tessellateHeightField(h); },
            [&](const scene::JuliaFractal& j) { return tessellateJuliaFractal(j, tessellation); },
            [&](const scene::Lathe& l) { return tessellateLathe(l, tessellation); },
            [&](const scene::Prism& p) { return tessellatePrism(p, tessellation); },
            [&](const scene::Sor& s) { return tessellateSor(s, tessellation); },
            [&](const scene::Polygon& p) { return tessellatePolygon(p); },
            [&](const scene::Parametric& p) { return tessellateParametric(p, tessellation); },
            [&](const scene::SphereSweep& s) { return tessellateSphereSweep(s, tessellation); },
            [&](const scene::Ovus& o) { return tessellateOvus(o, tessellation); },
            [&](const scene::Text& t)
            {
                // The parser found the font; one it cannot read draws nothing.
                TriangleMesh mesh;
                std::string error;
                tessellateText(t, tessellation, mesh, error);
                return mesh;
            },
            [](const auto&) { return TriangleMesh{}; }},
        shape);
}

} // namespace osgPov::builder
