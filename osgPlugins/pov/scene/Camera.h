// SPDX-License-Identifier: MIT
#pragma once

#include "Math.h"
#include "SourceManager.h"

#include <glm/vec3.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace osgPov::scene
{

struct Object;

/// `mesh_camera { rays distribution [max_distance] MESH... [smooth] }`: every pixel's rays leave
/// faces of these meshes along their normals (docs/cameras.md, scene/MeshCameraRays.h).
struct MeshCamera
{
    int raysPerPixel = 1;
    /// 0: ray k of a pixel from mesh k's face at the pixel's index; 1: the meshes' faces counted
    /// as one list; 2: the meshes side by side, one per vertical band; 3: the face whose uv
    /// triangle holds the pixel's uv.
    int distribution = 0;
    double maxDistance = 0.0; ///< 0: rays go as far as any other
    /// Each a mesh object, its transforms included.
    std::vector<std::shared_ptr<const Object>> meshes;
    bool smooth = false; ///< distribution 3: the normal interpolated across the face
};

struct NormalPattern;

/// `camera { ... }` as written (pov-model.md §7.1, defaults §2.4). resolveCamera() turns it into
/// the four vectors POV-Ray traces with.
struct Camera
{
    /// POV-Ray's projections (docs/cameras.md). Orthographic and cylinder 3 and 4 shift the
    /// ray's origin across the image; the others cast every ray from `location`.
    enum class Type
    {
        Perspective,
        Orthographic,
        Fisheye,
        UltraWideAngle,
        Omnimax,
        Panoramic,
        Cylinder1, ///< axis along up
        Cylinder2, ///< axis along right
        Cylinder3, ///< axis along up, orthographic along it
        Cylinder4, ///< axis along right, orthographic along it
        Spherical,
        Mesh ///< mesh_camera: `mesh` holds the faces the rays leave
    };

    Type type = Type::Perspective;
    glm::dvec3 location{0.0};
    glm::dvec3 direction{0.0, 0.0, 1.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    glm::dvec3 right{1.33, 0.0, 0.0};
    glm::dvec3 sky{0.0, 1.0, 0.0};
    std::optional<glm::dvec3> lookAt;
    std::optional<double> angle;         // degrees, horizontal along `right`
    std::optional<double> verticalAngle; // degrees: `angle H, V` of a spherical camera
    bool upGiven = false;
    bool rightGiven = false;
    Transform transform;                    // the camera's own transforms, applied last
    std::shared_ptr<const MeshCamera> mesh; ///< set for Type::Mesh
    /// `normal { ... }`: every ray's direction tilted by it at its lens coordinates.
    std::shared_ptr<const NormalPattern> normal;
    SourceLoc loc;
};

/// The camera ready to cast rays: pixel (i, j) of W×H sees
/// dir = D + ((i+.5)/W − .5)·R + (.5 − (j+.5)/H)·U from `location` (perspective).
/// The other projections read `angle` as written (perspective and orthographic turn it into
/// the direction's length): its default is 90 degrees, a spherical camera's 360 by 180.
struct CameraRays
{
    Camera::Type type = Camera::Type::Perspective;
    glm::dvec3 location{0.0};
    glm::dvec3 direction{0.0, 0.0, 1.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    glm::dvec3 right{1.33, 0.0, 0.0};
    double angle = 90.0;          ///< degrees; a spherical camera's horizontal angle
    double verticalAngle = 180.0; ///< degrees; a spherical camera's only
    /// The camera's `normal { }` (null: none) and what it reads noise and waves with.
    std::shared_ptr<const NormalPattern> normal;
    int noiseGenerator = 2; ///< global_settings' noise_generator (scene::NoiseGenerator)
    int waveCount = 10;     ///< global_settings' number_of_waves
};

/// Perspective and orthographic cameras form a plane image, which a projection matrix draws.
bool isPlanarProjection(Camera::Type type);
/// Whether every ray of the camera leaves `location` (all but orthographic, cylinder 3 and 4
/// and the mesh camera).
bool raysShareOneOrigin(Camera::Type type);

/// POV-Ray's fixed set-up order: angle, look_at (sky), orthographic rescale, own transforms.
/// `skyParallel` is set when sky ∥ direction (POV-Ray warns and keeps the old right vector).
CameraRays resolveCamera(const Camera& camera, bool* skyParallel = nullptr);

} // namespace osgPov::scene
