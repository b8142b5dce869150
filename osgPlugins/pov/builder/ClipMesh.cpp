// SPDX-License-Identifier: MIT
#include "ClipMesh.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace osgPov::builder
{

namespace
{

/// A triangle is halved at most this many times over (2^12 pieces of one triangle).
constexpr int maxSplits = 12;

struct Vertex
{
    glm::dvec3 position;
    glm::dvec3 normal;
    glm::dvec2 uv; ///< when the mesh has uv coordinates
};

Vertex between(const Vertex& a, const Vertex& b, double t)
{
    return {a.position + t * (b.position - a.position), a.normal + t * (b.normal - a.normal),
            a.uv + t * (b.uv - a.uv)};
}

class Clipper
{
public:
    Clipper(TriangleMesh& mesh, const std::function<bool(const glm::dvec3&)>& keep, double maxEdge)
        : _mesh(mesh), _keep(keep), _maxEdge(maxEdge)
    {
    }

    void run()
    {
        const std::vector<std::array<std::uint32_t, 3>> triangles = std::move(_mesh.triangles);
        _mesh.triangles.clear();
        std::vector<signed char> kept(_mesh.positions.size(), -1);
        const auto keptAt = [&](std::uint32_t v)
        {
            if (kept[v] < 0)
            {
                kept[v] = _keep(_mesh.positions[v]) ? 1 : 0;
            }
            return kept[v] == 1;
        };
        for (const auto& t : triangles)
        {
            const bool a = keptAt(t[0]);
            const bool b = keptAt(t[1]);
            const bool c = keptAt(t[2]);
            if (a && b && c && longestEdge(t) <= _maxEdge)
            {
                _mesh.triangles.push_back(t); // whole: its vertices stay shared
                continue;
            }
            if (process({vertex(t[0]), vertex(t[1]), vertex(t[2])}, {a, b, c}, 0))
            {
                _mesh.triangles.push_back(t); // kept wherever it was looked at: whole
            }
        }
        _mesh.solid = false;
        for (glm::dvec3& n : _mesh.normals)
        {
            const double length = glm::length(n);
            if (length > 0.0)
            {
                n /= length;
            }
        }
    }

private:
    Vertex vertex(std::uint32_t i) const
    {
        return {_mesh.positions[i], _mesh.normals[i],
                _mesh.uvs.empty() ? glm::dvec2(0.0) : _mesh.uvs[i]};
    }

    double longestEdge(const std::array<std::uint32_t, 3>& t) const
    {
        return longestEdge({vertex(t[0]), vertex(t[1]), vertex(t[2])});
    }
    static double longestEdge(const std::array<Vertex, 3>& v)
    {
        return std::max({glm::length(v[1].position - v[0].position),
                         glm::length(v[2].position - v[1].position),
                         glm::length(v[0].position - v[2].position)});
    }

    /// Emits the kept part of triangle v (k: whether each corner is kept), split down to
    /// `_maxEdge`. Returns true, emitting nothing, when every point looked at is kept: the
    /// caller then emits the triangle whole, so that only the pieces near a cut are split.
    bool process(const std::array<Vertex, 3>& v, const std::array<bool, 3>& k, int depth)
    {
        if (depth < maxSplits && longestEdge(v) > _maxEdge)
        {
            // Halved across its longest edge: a long thin triangle (a cylinder's side) is cut
            // along its length only.
            int e = 0;
            for (int i = 1; i < 3; ++i)
            {
                if (glm::length(v[(i + 1) % 3].position - v[i].position) >
                    glm::length(v[(e + 1) % 3].position - v[e].position))
                {
                    e = i;
                }
            }
            const int a = e;
            const int b = (e + 1) % 3;
            const int c = (e + 2) % 3;
            const Vertex m = between(v[a], v[b], 0.5);
            const bool km = _keep(m.position);
            const std::array<std::array<Vertex, 3>, 2> pieces = {
                {{v[a], m, v[c]}, {m, v[b], v[c]}}};
            const std::array<std::array<bool, 3>, 2> kept = {{{k[a], km, k[c]}, {km, k[b], k[c]}}};
            const bool first = process(pieces[0], kept[0], depth + 1);
            const bool second = process(pieces[1], kept[1], depth + 1);
            if (first && second)
            {
                return true;
            }
            for (int i = 0; i < 2; ++i)
            {
                if (i == 0 ? first : second)
                {
                    emit({pieces[i][0], pieces[i][1], pieces[i][2]});
                }
            }
            return false;
        }
        if (k[0] && k[1] && k[2])
        {
            return true;
        }
        if (!k[0] && !k[1] && !k[2])
        {
            return false;
        }
        // Sutherland–Hodgman against the predicate: the kept corners, and where each edge
        // leaves or enters what is kept.
        std::vector<Vertex> polygon;
        for (int i = 0; i < 3; ++i)
        {
            const int j = (i + 1) % 3;
            if (k[i])
            {
                polygon.push_back(v[i]);
            }
            if (k[i] != k[j])
            {
                polygon.push_back(boundary(k[i] ? v[i] : v[j], k[i] ? v[j] : v[i]));
            }
        }
        emit(polygon);
        return false;
    }

    /// Where `keep` stops holding between `in` (kept) and `out`.
    Vertex boundary(const Vertex& in, const Vertex& out) const
    {
        double a = 0.0;
        double b = 1.0;
        for (int step = 0; step < 20; ++step)
        {
            const double m = 0.5 * (a + b);
            if (_keep(between(in, out, m).position))
            {
                a = m;
            }
            else
            {
                b = m;
            }
        }
        return between(in, out, a);
    }

    /// A convex polygon as a fan.
    void emit(const std::vector<Vertex>& polygon)
    {
        if (polygon.size() < 3)
        {
            return;
        }
        const auto first = static_cast<std::uint32_t>(_mesh.positions.size());
        for (const Vertex& p : polygon)
        {
            _mesh.positions.push_back(p.position);
            _mesh.normals.push_back(p.normal);
            if (!_mesh.uvs.empty())
            {
                _mesh.uvs.push_back(p.uv);
            }
        }
        for (std::uint32_t i = 1; i + 1 < polygon.size(); ++i)
        {
            _mesh.triangles.push_back({first, first + i, first + i + 1});
        }
    }

    TriangleMesh& _mesh;
    const std::function<bool(const glm::dvec3&)>& _keep;
    double _maxEdge;
};

} // namespace

void clipMesh(TriangleMesh& mesh, const std::function<bool(const glm::dvec3&)>& keep,
              double maxEdge)
{
    Clipper(mesh, keep, maxEdge).run();
}

TriangleMesh planePatch(const scene::Plane& plane, const GridBox& box)
{
    const glm::dvec3 n = plane.normal;
    const glm::dvec3 helper =
        std::abs(n.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
    const glm::dvec3 u = glm::normalize(glm::cross(helper, n));
    const glm::dvec3 v = glm::cross(n, u);
    const glm::dvec3 origin = n * plane.distance;
    glm::dvec2 lo(HUGE_VAL);
    glm::dvec2 hi(-HUGE_VAL);
    for (int corner = 0; corner < 8; ++corner)
    {
        const glm::dvec3 p(corner & 1 ? box.hi.x : box.lo.x, corner & 2 ? box.hi.y : box.lo.y,
                           corner & 4 ? box.hi.z : box.lo.z);
        const glm::dvec2 q(glm::dot(p - origin, u), glm::dot(p - origin, v));
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    TriangleMesh mesh;
    for (const glm::dvec2& q : {lo, glm::dvec2(hi.x, lo.y), hi, glm::dvec2(lo.x, hi.y)})
    {
        mesh.positions.push_back(origin + q.x * u + q.y * v);
        mesh.normals.push_back(n);
    }
    // Counter-clockwise in (u, v) faces u × v = n.
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    return mesh;
}

} // namespace osgPov::builder
