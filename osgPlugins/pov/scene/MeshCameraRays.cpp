// SPDX-License-Identifier: MIT
#include "MeshCameraRays.h"

#include "Mesh.h"
#include "Object.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

namespace
{

/// POV-Ray's EPSILON: a direction.z below −1e-10 reverses the rays.
constexpr double reverseEpsilon = 1e-10;

int uvCell(double t, int cells)
{
    const double c = std::floor(t * cells);
    return static_cast<int>(std::clamp(c, 0.0, cells - 1.0));
}

} // namespace

MeshCameraRays::MeshCameraRays(const MeshCamera& mesh, const CameraRays& camera, int width,
                               int height)
    : _raysPerPixel(std::max(mesh.raysPerPixel, 1)), _distribution(mesh.distribution),
      _smooth(mesh.smooth), _width(std::max(width, 1)), _height(std::max(height, 1)),
      _offset(camera.location.z), _reverse(camera.direction.z < -reverseEpsilon)
{
    for (const std::shared_ptr<const Object>& object : mesh.meshes)
    {
        MeshFaces out;
        const auto* shape = object ? std::get_if<Mesh>(&object->shape) : nullptr;
        if (shape && shape->data)
        {
            out.transform = object->transform;
            const MeshData& data = *shape->data;
            out.faces.reserve(data.triangles.size());
            for (const MeshTriangle& t : data.triangles)
            {
                Face face;
                for (std::size_t i = 0; i < 3; ++i)
                {
                    face.points[i] = data.vertices[t.vertices[i]];
                    if (t.smooth)
                    {
                        face.normals[i] = data.normals[t.normals[i]];
                    }
                    if (t.hasUv)
                    {
                        face.uvs[i] = data.uvs[t.uvs[i]];
                    }
                }
                // POV-Ray's face normal, from the corners in the order written (before it
                // reorders them for its intersection test).
                const glm::dvec3 n =
                    glm::cross(face.points[2] - face.points[0], face.points[1] - face.points[0]);
                const double length = glm::length(n);
                face.normal = length > 0.0 ? n / length : glm::dvec3(0.0);
                face.smooth = t.smooth;
                face.hasUv = t.hasUv;
                out.faces.push_back(face);
            }
        }
        _meshes.push_back(std::move(out));
    }
    if (_distribution == 3 && !_meshes.empty())
    {
        // Only the first mesh counts (POV-Ray warns about the others).
        _uvCells.resize(static_cast<std::size_t>(uvGrid) * uvGrid);
        const std::vector<Face>& faces = _meshes.front().faces;
        for (std::size_t f = 0; f < faces.size(); ++f)
        {
            const Face& face = faces[f];
            if (!face.hasUv)
            {
                continue;
            }
            const glm::dvec2 lo = glm::min(glm::min(face.uvs[0], face.uvs[1]), face.uvs[2]);
            const glm::dvec2 hi = glm::max(glm::max(face.uvs[0], face.uvs[1]), face.uvs[2]);
            for (int cv = uvCell(lo.y, uvGrid); cv <= uvCell(hi.y, uvGrid); ++cv)
            {
                for (int cu = uvCell(lo.x, uvGrid); cu <= uvCell(hi.x, uvGrid); ++cu)
                {
                    _uvCells[static_cast<std::size_t>(cv) * uvGrid + cu].push_back(
                        static_cast<std::uint32_t>(f));
                }
            }
        }
    }
}

std::optional<Ray> MeshCameraRays::ray(int column, int row, int k, int* meshIndex) const
{
    if (_meshes.empty() || k < 0 || k >= _raysPerPixel)
    {
        return std::nullopt;
    }
    // POV-Ray 3.7.0 takes the pixel's centre (x + 0.5, y − 0.5, its own convention, as for
    // every camera) kept within the image, and its whole part as the face's column and row:
    // rows 0 and 1 read the same faces (tests/sdl/MeshCameraRayTest.cpp).
    const double x = std::clamp(column + 0.5, 0.0, _width - 1.0);
    const double y = std::clamp(row - 0.5, 0.0, _height - 1.0);
    const auto ix = static_cast<std::size_t>(x);
    const auto iy = static_cast<std::size_t>(y);
    const auto width = static_cast<std::size_t>(_width);
    std::size_t mesh = 0;
    std::size_t index = 0;
    switch (_distribution)
    {
    case 0: // ray k from mesh k
        mesh = static_cast<std::size_t>(k);
        if (mesh >= _meshes.size())
        {
            return std::nullopt;
        }
        index = iy * width + ix;
        break;
    case 1:
    {
        // The meshes' faces as one list. POV-Ray moves ray k on by k times the number of all
        // faces, so only ray 0 is ever cast.
        std::size_t total = 0;
        for (const MeshFaces& m : _meshes)
        {
            total += m.faces.size();
        }
        index = iy * width + ix + static_cast<std::size_t>(k) * total;
        if (index >= total)
        {
            return std::nullopt;
        }
        while (index >= _meshes[mesh].faces.size())
        {
            index -= _meshes[mesh].faces.size();
            ++mesh;
        }
        break;
    }
    case 2:
    {
        // Side by side: mesh m takes the m-th vertical band, but its face index counts the
        // whole image's column (the right bands read one row further on, as in POV-Ray).
        const std::size_t count = _meshes.size();
        mesh = std::min(static_cast<std::size_t>(x / (double(_width) / double(count))), count - 1);
        index = iy * (width / count) + ix;
        break;
    }
    default: // 3: the face whose uv triangle holds the pixel's uv
    {
        const std::optional<Ray> found = uvRay((x - 0.5) / _width, 1.0 - (y + 0.5) / _height);
        if (found && meshIndex)
        {
            *meshIndex = 0;
        }
        return found;
    }
    }
    const MeshFaces& faces = _meshes[mesh];
    if (index >= faces.faces.size())
    {
        return std::nullopt;
    }
    const Face& face = faces.faces[index];
    const glm::dvec3 centroid = (face.points[0] + face.points[1] + face.points[2]) / 3.0;
    std::optional<Ray> out = faceRay(faces, centroid, face.normal);
    if (out && meshIndex)
    {
        *meshIndex = static_cast<int>(mesh);
    }
    return out;
}

std::optional<Ray> MeshCameraRays::uvRay(double u, double v) const
{
    const MeshFaces& mesh = _meshes.front();
    const std::vector<std::uint32_t>& cell =
        _uvCells[static_cast<std::size_t>(uvCell(v, uvGrid)) * uvGrid + uvCell(u, uvGrid)];
    for (const std::uint32_t f : cell)
    {
        const Face& face = mesh.faces[f];
        const glm::dvec2& p1 = face.uvs[0];
        const glm::dvec2& p2 = face.uvs[1];
        const glm::dvec2& p3 = face.uvs[2];
        // POV-Ray's barycentric test, comparisons as it writes them.
        const double scale = (p2.x - p1.x) * (p3.y - p1.y) - (p3.x - p1.x) * (p2.y - p1.y);
        const double b1 = ((p2.x - u) * (p3.y - v) - (p3.x - u) * (p2.y - v)) / scale;
        const double b2 = ((p3.x - u) * (p1.y - v) - (p1.x - u) * (p3.y - v)) / scale;
        const double b3 = ((p1.x - u) * (p2.y - v) - (p2.x - u) * (p1.y - v)) / scale;
        if (b1 < 0 || b2 < 0 || b3 < 0)
        {
            continue;
        }
        const glm::dvec3 origin = b1 * face.points[0] + b2 * face.points[1] + b3 * face.points[2];
        glm::dvec3 normal = face.normal;
        if (_smooth && face.smooth)
        {
            // POV-Ray interpolates the corner normals across the face (its scheme reduces to
            // these weights) and normalises.
            const glm::dvec3 n = b1 * face.normals[0] + b2 * face.normals[1] + b3 * face.normals[2];
            if (glm::length(n) > 0.0)
            {
                normal = glm::normalize(n);
            }
        }
        return faceRay(mesh, origin, normal);
    }
    return std::nullopt;
}

std::optional<Ray> MeshCameraRays::faceRay(const MeshFaces& mesh, const glm::dvec3& origin,
                                           const glm::dvec3& normal) const
{
    if (!(glm::length(normal) > 0.0))
    {
        return std::nullopt; // a degenerate face of a mesh2
    }
    Ray out;
    out.origin = mesh.transform.point(origin + _offset * normal);
    const glm::dvec3 d = mesh.transform.normal(_reverse ? -normal : normal);
    const double length = glm::length(d);
    if (!(length > 0.0) || !std::isfinite(length))
    {
        return std::nullopt;
    }
    out.direction = d / length;
    return out;
}

} // namespace osgPov::scene
