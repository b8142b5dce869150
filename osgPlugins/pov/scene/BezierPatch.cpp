// SPDX-License-Identifier: MIT
#include "BezierPatch.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace osgPov::scene
{

namespace
{

constexpr double tiny = 1e-10; // POV-Ray's EPSILON

using Patch = BezierControlPoints;

glm::dvec3& at(Patch& p, int i, int j)
{
    return p[static_cast<std::size_t>(4 * i + j)];
}
const glm::dvec3& at(const Patch& p, int i, int j)
{
    return p[static_cast<std::size_t>(4 * i + j)];
}

/// De Casteljau at the middle of the four points a[k] (k = 0..3): the two halves.
void halve(const glm::dvec3 a[4], glm::dvec3 lo[4], glm::dvec3 hi[4])
{
    const glm::dvec3 m01 = 0.5 * (a[0] + a[1]);
    const glm::dvec3 m12 = 0.5 * (a[1] + a[2]);
    const glm::dvec3 m23 = 0.5 * (a[2] + a[3]);
    const glm::dvec3 l2 = 0.5 * (m01 + m12);
    const glm::dvec3 h1 = 0.5 * (m12 + m23);
    const glm::dvec3 mid = 0.5 * (l2 + h1);
    lo[0] = a[0];
    lo[1] = m01;
    lo[2] = l2;
    lo[3] = mid;
    hi[0] = mid;
    hi[1] = h1;
    hi[2] = m23;
    hi[3] = a[3];
}

/// The two halves of `p` along u (its first index) or along v (its second).
void split(const Patch& p, bool alongU, Patch& lo, Patch& hi)
{
    for (int k = 0; k < 4; ++k)
    {
        glm::dvec3 a[4];
        glm::dvec3 l[4];
        glm::dvec3 h[4];
        for (int m = 0; m < 4; ++m)
        {
            a[m] = alongU ? at(p, m, k) : at(p, k, m);
        }
        halve(a, l, h);
        for (int m = 0; m < 4; ++m)
        {
            (alongU ? at(lo, m, k) : at(lo, k, m)) = l[m];
            (alongU ? at(hi, m, k) : at(hi, k, m)) = h[m];
        }
    }
}

/// How far the control points stray from the plane through three corners, or −1 when no
/// three usable corners are found (POV-Ray's choice of corners, kept as it is).
double flatness(const Patch& p)
{
    glm::dvec3 v0 = at(p, 0, 0);
    glm::dvec3 v1 = at(p, 0, 3);
    glm::dvec3 v2;
    if (glm::length(v0 - v1) < tiny)
    {
        v1 = at(p, 3, 3);
        v2 = at(p, 3, 0);
        if (glm::length(v0 - v1) < tiny || glm::length(v1 - v2) < tiny)
        {
            return -1.0;
        }
    }
    else
    {
        v2 = at(p, 3, 0);
        if (glm::length(v1 - v2) < tiny)
        {
            return -1.0;
        }
    }
    const glm::dvec3 a = v0 - v1;
    const glm::dvec3 b = v2 - v1;
    glm::dvec3 n = glm::cross(a, b);
    const double n2 = glm::dot(n, n);
    if (n2 <= tiny * glm::dot(a, a) * glm::dot(b, b))
    {
        return -1.0;
    }
    n /= std::sqrt(n2);
    const double d = -glm::dot(n, v0);
    double most = 0.0;
    for (const glm::dvec3& q : p)
    {
        most = std::max(most, std::abs(glm::dot(n, q) + d));
    }
    return most;
}

struct Builder
{
    const Patch& original;
    int uSteps;
    int vSteps;
    double flat;
    MeshData mesh;

    std::uint32_t vertex(double u, double v)
    {
        glm::dvec3 p;
        glm::dvec3 n;
        bezierValue(original, u, v, p, n);
        mesh.vertices.push_back(p);
        mesh.normals.push_back(n);
        mesh.uvs.emplace_back(u, v);
        return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
    }

    void triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                  const glm::dvec2& ta, const glm::dvec2& tb, const glm::dvec2& tc)
    {
        // POV-Ray skips a piece's triangle that has no area.
        const glm::dvec3 e0 = b - a;
        const glm::dvec3 e1 = c - a;
        const glm::dvec3 n = glm::cross(e0, e1);
        if (glm::dot(n, n) <= tiny * glm::dot(e0, e0) * glm::dot(e1, e1))
        {
            return;
        }
        MeshTriangle t;
        t.vertices = {vertex(ta.x, ta.y), vertex(tb.x, tb.y), vertex(tc.x, tc.y)};
        // The corners are the patch's own points: the piece's corners stand for them exactly.
        mesh.vertices[t.vertices[0]] = a;
        mesh.vertices[t.vertices[1]] = b;
        mesh.vertices[t.vertices[2]] = c;
        t.normals = t.vertices;
        t.uvs = t.vertices;
        t.smooth = true;
        t.hasUv = true;
        mesh.triangles.push_back(t);
    }

    void piece(const Patch& p, double u0, double u1, double v0, double v1, int depth)
    {
        const double f = flatness(p);
        const bool flatEnough = f >= 0.0 && f < flat;
        const bool moreU = depth < uSteps;
        const bool moreV = depth < vSteps;
        if (flatEnough || (!moreU && !moreV))
        {
            // Corners (u0, v0), (u0, v1), (u1, v1) and (u0, v0), (u1, v1), (u1, v0).
            triangle(at(p, 0, 0), at(p, 0, 3), at(p, 3, 3), {u0, v0}, {u0, v1}, {u1, v1});
            triangle(at(p, 0, 0), at(p, 3, 3), at(p, 3, 0), {u0, v0}, {u1, v1}, {u1, v0});
            return;
        }
        const double um = 0.5 * (u0 + u1);
        const double vm = 0.5 * (v0 + v1);
        Patch lo;
        Patch hi;
        if (moreU && moreV)
        {
            split(p, true, lo, hi);
            Patch loLo, loHi, hiLo, hiHi;
            split(lo, false, loLo, loHi);
            split(hi, false, hiLo, hiHi);
            piece(loLo, u0, um, v0, vm, depth + 1);
            piece(loHi, u0, um, vm, v1, depth + 1);
            piece(hiLo, um, u1, v0, vm, depth + 1);
            piece(hiHi, um, u1, vm, v1, depth + 1);
        }
        else if (moreU)
        {
            split(p, true, lo, hi);
            piece(lo, u0, um, v0, v1, depth + 1);
            piece(hi, um, u1, v0, v1, depth + 1);
        }
        else
        {
            split(p, false, lo, hi);
            piece(lo, u0, u1, v0, vm, depth + 1);
            piece(hi, u0, u1, vm, v1, depth + 1);
        }
    }
};

} // namespace

void bezierValue(const BezierControlPoints& points, double u, double v, glm::dvec3& point,
                 glm::dvec3& normal)
{
    // Bernstein polynomials and their derivatives in u and v.
    const double bu[4] = {(1 - u) * (1 - u) * (1 - u), 3 * u * (1 - u) * (1 - u),
                          3 * u * u * (1 - u), u * u * u};
    const double bv[4] = {(1 - v) * (1 - v) * (1 - v), 3 * v * (1 - v) * (1 - v),
                          3 * v * v * (1 - v), v * v * v};
    const double du[4] = {-3 * (1 - u) * (1 - u), 3 * (1 - u) * (1 - 3 * u), 3 * u * (2 - 3 * u),
                          3 * u * u};
    const double dv[4] = {-3 * (1 - v) * (1 - v), 3 * (1 - v) * (1 - 3 * v), 3 * v * (2 - 3 * v),
                          3 * v * v};
    point = glm::dvec3(0.0);
    glm::dvec3 tu(0.0);
    glm::dvec3 tv(0.0);
    for (int i = 0; i < 4; ++i)
    {
        for (int j = 0; j < 4; ++j)
        {
            const glm::dvec3& c = at(points, i, j);
            point += bu[i] * bv[j] * c;
            tu += du[i] * bv[j] * c;
            tv += bu[i] * dv[j] * c;
        }
    }
    normal = glm::cross(tu, tv);
    const double n2 = glm::dot(normal, normal);
    normal = n2 > tiny * glm::dot(tu, tu) * glm::dot(tv, tv) ? normal / std::sqrt(n2)
                                                             : glm::dvec3(1.0, 0.0, 0.0);
}

std::shared_ptr<const MeshData> bicubicPatchMesh(const BezierControlPoints& points, int uSteps,
                                                 int vSteps, double flatness)
{
    Builder b{points, uSteps, vSteps, flatness, {}};
    b.piece(points, 0.0, 1.0, 0.0, 1.0, 0);
    return std::make_shared<const MeshData>(std::move(b.mesh));
}

} // namespace osgPov::scene
