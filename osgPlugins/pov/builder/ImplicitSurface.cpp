// SPDX-License-Identifier: MIT
#include "ImplicitSurface.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace osgPov::builder
{

namespace
{

/// The six tetrahedra of a cell around its diagonal from corner 0 to corner 7; corner c sits
/// at offset (c & 1, c >> 1 & 1, c >> 2 & 1). Every cell face is then cut along the diagonal
/// from its lowest to its highest corner, the same from both cells that share it.
constexpr std::array<std::array<int, 4>, 6> tetrahedra = {
    {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}}};

/// A regular grid of nodes over a box, with the field's value at each node.
class Grid
{
public:
    Grid(const ImplicitFunction& f, const GridBox& box, int cells)
        : Grid(f, box, gridCells(box, cells))
    {
    }

    Grid(const ImplicitFunction& f, const GridBox& box, const glm::ivec3& cells)
        : _f(f), _lo(box.lo)
    {
        const glm::dvec3 size = glm::max(box.hi - box.lo, glm::dvec3(0.0));
        for (int a = 0; a < 3; ++a)
        {
            _n[a] = std::max(1, cells[a]);
            _step[a] = size[a] > 0.0 ? size[a] / _n[a] : 0.0;
        }
        _values.resize(nodeCount());
        for (int k = 0; k <= _n[2]; ++k)
        {
            for (int j = 0; j <= _n[1]; ++j)
            {
                for (int i = 0; i <= _n[0]; ++i)
                {
                    const double v = _f.value(position(i, j, k));
                    // A value that is not a number counts as outside.
                    _values[node(i, j, k)] = std::isnan(v) ? 1.0 : v;
                }
            }
        }
    }

    std::size_t nodeCount() const
    {
        return static_cast<std::size_t>(_n[0] + 1) * (_n[1] + 1) * (_n[2] + 1);
    }
    int cells(int axis) const { return _n[axis]; }
    std::size_t node(int i, int j, int k) const
    {
        return (static_cast<std::size_t>(k) * (_n[1] + 1) + j) * (_n[0] + 1) + i;
    }
    glm::dvec3 position(int i, int j, int k) const
    {
        return _lo + glm::dvec3(i * _step[0], j * _step[1], k * _step[2]);
    }
    glm::dvec3 position(std::size_t n) const
    {
        const std::size_t nx = _n[0] + 1;
        const std::size_t ny = _n[1] + 1;
        return position(static_cast<int>(n % nx), static_cast<int>(n / nx % ny),
                        static_cast<int>(n / (nx * ny)));
    }
    double value(std::size_t n) const { return _values[n]; }
    /// The node lies on the box's boundary; `normal` gets the outward normal of its faces.
    bool onBoundary(std::size_t n, glm::dvec3* normal = nullptr) const
    {
        const std::size_t nx = _n[0] + 1;
        const std::size_t ny = _n[1] + 1;
        const int index[3] = {static_cast<int>(n % nx), static_cast<int>(n / nx % ny),
                              static_cast<int>(n / (nx * ny))};
        glm::dvec3 sum(0.0);
        for (int a = 0; a < 3; ++a)
        {
            if (index[a] == 0)
            {
                sum[a] -= 1.0;
            }
            else if (index[a] == _n[a])
            {
                sum[a] += 1.0;
            }
        }
        if (normal)
        {
            *normal = sum;
        }
        return sum != glm::dvec3(0.0);
    }
    const ImplicitFunction& function() const { return _f; }

private:
    const ImplicitFunction& _f;
    glm::dvec3 _lo;
    int _n[3] = {1, 1, 1};
    double _step[3] = {0.0, 0.0, 0.0};
    std::vector<double> _values;
};

/// The point where f crosses 0 between `inside` (f < 0) and `outside` (f >= 0): regula falsi
/// with the Illinois modification, kept a little away from both ends so that the vertices of
/// one cell never coincide.
glm::dvec3 crossing(const ImplicitFunction& f, const glm::dvec3& inside, double fi,
                    const glm::dvec3& outside, double fo)
{
    double a = 0.0;
    double b = 1.0;
    double fa = fi;
    double fb = fo;
    int side = 0;
    double t = 0.5;
    for (int iteration = 0; iteration < 16; ++iteration)
    {
        t = fb - fa != 0.0 ? (a * fb - b * fa) / (fb - fa) : 0.5 * (a + b);
        if (!(t > a && t < b))
        {
            t = 0.5 * (a + b);
        }
        const double ft = f.value(inside + t * (outside - inside));
        if (ft == 0.0 || b - a < 1e-9)
        {
            break;
        }
        if (ft < 0.0)
        {
            a = t;
            fa = ft;
            if (side == -1)
            {
                fb *= 0.5;
            }
            side = -1;
        }
        else
        {
            b = t;
            fb = ft;
            if (side == 1)
            {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    t = std::clamp(t, 1e-4, 1.0 - 1e-4);
    return inside + t * (outside - inside);
}

class Mesher
{
public:
    Mesher(const Grid& grid, bool closed) : _grid(grid), _closed(closed) {}

    TriangleMesh run()
    {
        for (int k = 0; k < _grid.cells(2); ++k)
        {
            for (int j = 0; j < _grid.cells(1); ++j)
            {
                for (int i = 0; i < _grid.cells(0); ++i)
                {
                    cell(i, j, k);
                }
            }
        }
        finishNormals();
        _mesh.solid = _closed;
        return std::move(_mesh);
    }

private:
    bool inside(std::size_t n) const
    {
        return _grid.value(n) < 0.0 && !(_closed && _grid.onBoundary(n));
    }

    void cell(int i, int j, int k)
    {
        std::array<std::size_t, 8> corners{};
        int insideCount = 0;
        for (int c = 0; c < 8; ++c)
        {
            corners[c] = _grid.node(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1));
            insideCount += inside(corners[c]) ? 1 : 0;
        }
        if (insideCount == 0 || insideCount == 8)
        {
            return;
        }
        for (const auto& tet : tetrahedra)
        {
            tetrahedron({corners[tet[0]], corners[tet[1]], corners[tet[2]], corners[tet[3]]});
        }
    }

    void tetrahedron(const std::array<std::size_t, 4>& v)
    {
        std::array<std::size_t, 4> in{};
        std::array<std::size_t, 4> out{};
        int ni = 0;
        int no = 0;
        for (std::size_t n : v)
        {
            if (inside(n))
            {
                in[ni++] = n;
            }
            else
            {
                out[no++] = n;
            }
        }
        if (ni == 0 || no == 0)
        {
            return;
        }
        // From the inside corners towards the outside ones: where the triangles must face.
        glm::dvec3 direction(0.0);
        for (int a = 0; a < no; ++a)
        {
            direction += _grid.position(out[a]) / double(no);
        }
        for (int a = 0; a < ni; ++a)
        {
            direction -= _grid.position(in[a]) / double(ni);
        }
        if (ni == 1)
        {
            triangle(edge(in[0], out[0]), edge(in[0], out[1]), edge(in[0], out[2]), direction);
        }
        else if (ni == 3)
        {
            triangle(edge(in[0], out[0]), edge(in[1], out[0]), edge(in[2], out[0]), direction);
        }
        else
        {
            const std::uint32_t a = edge(in[0], out[0]);
            const std::uint32_t b = edge(in[0], out[1]);
            const std::uint32_t c = edge(in[1], out[1]);
            const std::uint32_t d = edge(in[1], out[0]);
            triangle(a, b, c, direction);
            triangle(a, c, d, direction);
        }
    }

    /// The vertex where the surface crosses the grid edge from node `in` to node `out`.
    std::uint32_t edge(std::size_t in, std::size_t out)
    {
        const std::uint64_t nodes = _grid.nodeCount();
        // A cap vertex (the node is outside only because the box ends there) is the node.
        const bool cap = _closed && _grid.value(out) < 0.0;
        const std::uint64_t key =
            cap ? nodes * nodes + out
                : std::uint64_t(std::min(in, out)) * nodes + std::max(in, out);
        const auto found = _vertices.find(key);
        if (found != _vertices.end())
        {
            return found->second;
        }
        const auto index = static_cast<std::uint32_t>(_mesh.positions.size());
        glm::dvec3 p;
        glm::dvec3 n(0.0);
        if (cap)
        {
            p = _grid.position(out);
            _grid.onBoundary(out, &n);
        }
        else
        {
            p = crossing(_grid.function(), _grid.position(in), _grid.value(in), _grid.position(out),
                         _grid.value(out));
            n = _grid.function().gradient(p);
        }
        const double length = glm::length(n);
        _mesh.positions.push_back(p);
        _mesh.normals.push_back(std::isfinite(length) && length > 0.0 ? n / length
                                                                      : glm::dvec3(0.0));
        _vertices.emplace(key, index);
        return index;
    }

    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, const glm::dvec3& direction)
    {
        if (a == b || b == c || a == c)
        {
            return; // collapsed where a cap meets a node
        }
        const glm::dvec3 n = glm::cross(_mesh.positions[b] - _mesh.positions[a],
                                        _mesh.positions[c] - _mesh.positions[a]);
        if (glm::dot(n, direction) < 0.0)
        {
            std::swap(b, c);
        }
        _mesh.triangles.push_back({a, b, c});
    }

    /// Vertices whose gradient vanished (a cusp, a double point) take their faces' normals.
    void finishNormals()
    {
        std::vector<glm::dvec3> faceSums(_mesh.positions.size(), glm::dvec3(0.0));
        bool any = false;
        for (const auto& t : _mesh.triangles)
        {
            const glm::dvec3 n = glm::cross(_mesh.positions[t[1]] - _mesh.positions[t[0]],
                                            _mesh.positions[t[2]] - _mesh.positions[t[0]]);
            for (std::uint32_t v : t)
            {
                faceSums[v] += n;
                any = any || _mesh.normals[v] == glm::dvec3(0.0);
            }
        }
        if (!any)
        {
            return;
        }
        for (std::size_t v = 0; v < _mesh.normals.size(); ++v)
        {
            const double length = glm::length(faceSums[v]);
            if (_mesh.normals[v] == glm::dvec3(0.0))
            {
                _mesh.normals[v] = length > 0.0 ? faceSums[v] / length : glm::dvec3(0.0, 1.0, 0.0);
            }
        }
    }

    const Grid& _grid;
    bool _closed;
    TriangleMesh _mesh;
    std::unordered_map<std::uint64_t, std::uint32_t> _vertices;
};

} // namespace

glm::ivec3 gridCells(const GridBox& box, int cells, int fewestAcross)
{
    const glm::dvec3 size = glm::max(box.hi - box.lo, glm::dvec3(0.0));
    const double longest = std::max({size.x, size.y, size.z, 1e-300});
    const double step = longest / std::max(1, cells);
    const int fewest = std::min(fewestAcross, std::max(1, cells));
    glm::ivec3 n;
    for (int a = 0; a < 3; ++a)
    {
        n[a] = std::max(size[a] > 0.0 ? fewest : 1,
                        static_cast<int>(std::ceil(size[a] / step - 1e-9)));
    }
    return n;
}

TriangleMesh meshImplicit(const ImplicitFunction& f, const GridBox& box, int cells, bool closed)
{
    const Grid grid(f, box, cells);
    return Mesher(grid, closed).run();
}

TriangleMesh meshImplicit(const ImplicitFunction& f, const GridBox& box, const glm::ivec3& cells,
                          bool closed)
{
    const Grid grid(f, box, cells);
    return Mesher(grid, closed).run();
}

bool surfaceExtent(const ImplicitFunction& f, const GridBox& box, int cells, GridBox& extent,
                   bool (*touches)[6], const std::function<bool(const glm::dvec3&)>& keep)
{
    const Grid grid(f, box, cells);
    std::vector<signed char> kept;
    if (keep)
    {
        kept.resize(grid.nodeCount(), -1);
    }
    const auto keptAt = [&](std::size_t n)
    {
        if (kept[n] < 0)
        {
            kept[n] = keep(grid.position(n)) ? 1 : 0;
        }
        return kept[n] == 1;
    };
    int lo[3] = {grid.cells(0), grid.cells(1), grid.cells(2)};
    int hi[3] = {-1, -1, -1};
    for (int k = 0; k < grid.cells(2); ++k)
    {
        for (int j = 0; j < grid.cells(1); ++j)
        {
            for (int i = 0; i < grid.cells(0); ++i)
            {
                int insideCount = 0;
                for (int c = 0; c < 8; ++c)
                {
                    insideCount += grid.value(grid.node(i + (c & 1), j + (c >> 1 & 1),
                                                        k + (c >> 2 & 1))) < 0.0;
                }
                if (insideCount == 0 || insideCount == 8)
                {
                    continue;
                }
                bool anyKept = !keep;
                for (int c = 0; c < 8 && !anyKept; ++c)
                {
                    anyKept = keptAt(grid.node(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1)));
                }
                if (!anyKept)
                {
                    continue;
                }
                const int index[3] = {i, j, k};
                for (int a = 0; a < 3; ++a)
                {
                    lo[a] = std::min(lo[a], index[a]);
                    hi[a] = std::max(hi[a], index[a]);
                }
            }
        }
    }
    if (hi[0] < 0)
    {
        return false;
    }
    int from[3];
    int to[3];
    for (int a = 0; a < 3; ++a)
    {
        if (touches)
        {
            (*touches)[2 * a] = lo[a] == 0;
            (*touches)[2 * a + 1] = hi[a] == grid.cells(a) - 1;
        }
        from[a] = std::max(0, lo[a] - 1);
        to[a] = std::min(grid.cells(a), hi[a] + 2);
    }
    extent.lo = grid.position(from[0], from[1], from[2]);
    extent.hi = grid.position(to[0], to[1], to[2]);
    return true;
}

GridBox movedBox(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dmat4& m)
{
    GridBox box{glm::dvec3(HUGE_VAL), glm::dvec3(-HUGE_VAL)};
    for (int c = 0; c < 8; ++c)
    {
        const glm::dvec3 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y,
                                (c & 4) ? hi.z : lo.z);
        const glm::dvec3 p(m * glm::dvec4(corner, 1.0));
        box.lo = glm::min(box.lo, p);
        box.hi = glm::max(box.hi, p);
    }
    return box;
}

} // namespace osgPov::builder
