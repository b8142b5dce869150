// SPDX-License-Identifier: MIT
#pragma once

#include "CameraRay.h"

#include <glm/vec2.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace osgPov::scene
{

/// The rays of a `mesh_camera` for a width × height image, as POV-Ray 3.7.0 casts them
/// (docs/cameras.md, tests/sdl/MeshCameraRayTest.cpp): a ray leaves a face's centroid (or, for
/// distribution 3, the point whose uv is the pixel's) along the face's normal, moved by the
/// camera's location.z along it, reversed when direction.z < 0, then carried by the mesh's own
/// transforms. A pixel takes up to raysPerPixel rays and averages the colours of those cast.
class MeshCameraRays
{
public:
    /// `camera` as resolved (its location.z and direction.z are read); `mesh` its faces.
    MeshCameraRays(const MeshCamera& mesh, const CameraRays& camera, int width, int height);

    int raysPerPixel() const { return _raysPerPixel; }
    int distribution() const { return _distribution; }
    int meshCount() const { return static_cast<int>(_meshes.size()); }
    /// Ray `k` (0 .. raysPerPixel − 1) of pixel (column, row), row 0 at the top: its unit
    /// direction, and which mesh it leaves; nothing where POV-Ray casts none.
    std::optional<Ray> ray(int column, int row, int k, int* meshIndex = nullptr) const;

private:
    struct Face
    {
        std::array<glm::dvec3, 3> points{};
        std::array<glm::dvec3, 3> normals{}; ///< the vertex normals, when smooth
        std::array<glm::dvec2, 3> uvs{};
        glm::dvec3 normal{0.0}; ///< POV-Ray's face normal: (P3 − P1) × (P2 − P1), unit
        bool smooth = false;
        bool hasUv = false;
    };
    struct MeshFaces
    {
        std::vector<Face> faces;
        Transform transform;
    };

    std::optional<Ray> faceRay(const MeshFaces& mesh, const glm::dvec3& origin,
                               const glm::dvec3& normal) const;
    std::optional<Ray> uvRay(double u, double v) const;

    std::vector<MeshFaces> _meshes;
    int _raysPerPixel = 1;
    int _distribution = 0;
    bool _smooth = false;
    int _width = 1;
    int _height = 1;
    double _offset = 0.0;  ///< location.z: how far the origin moves along the ray
    bool _reverse = false; ///< direction.z < 0: the rays go against the normals
    /// Distribution 3: the first mesh's faces by uv cell (uvGrid × uvGrid over [0, 1]²), each
    /// cell's faces in their order, so the first face holding a uv is found quickly.
    static constexpr int uvGrid = 64;
    std::vector<std::vector<std::uint32_t>> _uvCells;
};

} // namespace osgPov::scene
