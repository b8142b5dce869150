// SPDX-License-Identifier: MIT
// scene::MeshCameraRays against POV-Ray, pixel by pixel, as tests/sdl/CameraRayTest.cpp checks
// the other projections: povray renders a sky_sphere whose colour is the ray's direction
// (rgb = (d + 1) / 2, 16 bits, no gamma) through a mesh_camera of faces that all look another
// way, and each pixel's colour must be the mean of (d + 1) / 2 over the rays cast here within
// 2e-4; pixels where POV-Ray casts none are black and have none here. Every distribution
// method, several rays a pixel, reversed and transformed faces, and smooth uv faces.
// Also POV-Ray's errors for what does not go together.

#include "DirectionProbe.h"
#include "TestScene.h"

#include "scene/MeshCameraRays.h"

#include <glm/geometric.hpp>

namespace osgPov::sdltest
{
namespace
{

constexpr int width = 12;
constexpr int height = 9;

/// The macros the cases build their meshes with: Face(C, N), a small triangle at C whose
/// POV-Ray normal ((P3 − P1) × (P2 − P1)) is N, and Grid(First, Count, Tilt), Count faces
/// from pixel index First on, each looking another way.
const char* const meshMacros = R"(
#declare W = 12; #declare H = 9;
#macro Face(C, N)
  #local Nn = vnormalize(N);
  #local T = vnormalize(vcross(Nn, y));
  #local S = vcross(Nn, T);
  triangle { C, C + S * 0.5, C + T * 0.5 }
#end
#macro Grid(First, Count, Tilt)
  mesh {
    #local K = First;
    #while (K < First + Count)
      #local I = mod(K, W); #local J = div(K, W);
      Face(<K * 2, 0, 0>, <(I - 5.5) * 0.09 + Tilt, (J - 4) * 0.1 + I * 0.01, 1>)
      #local K = K + 1;
    #end
  }
#end
#declare Whole = Grid(0, W * H, 0);
// A bent sheet of uv cells (4 × 3), two smooth triangles each, the normals turning across it.
#macro Corner(A, B) <A * 4, B * 3, A * A + B> #end
#macro CornerNormal(A, B) <A - 0.5, B - 0.4, 1> #end
#macro UvCell(A0, B0, A1, B1)
  smooth_triangle { Corner(A0, B0), CornerNormal(A0, B0), Corner(A1, B0), CornerNormal(A1, B0),
                    Corner(A1, B1), CornerNormal(A1, B1)
                    uv_vectors <A0, B0>, <A1, B0>, <A1, B1> }
  smooth_triangle { Corner(A0, B0), CornerNormal(A0, B0), Corner(A1, B1), CornerNormal(A1, B1),
                    Corner(A0, B1), CornerNormal(A0, B1)
                    uv_vectors <A0, B0>, <A1, B1>, <A0, B1> }
#end
#declare UvSheet = mesh {
  #local J = 0;
  #while (J < 3)
    #local I = 0;
    #while (I < 4)
      UvCell(I / 4, J / 3, (I + 1) / 4, (J + 1) / 3)
      #local I = I + 1;
    #end
    #local J = J + 1;
  #end
}
)";

struct MeshCameraCase
{
    std::string name;
    std::string camera; ///< the camera statement's body
};

void PrintTo(const MeshCameraCase& c, std::ostream* out)
{
    *out << "camera { " << c.camera << " }";
}

std::string caseName(const testing::TestParamInfo<MeshCameraCase>& info)
{
    return info.param.name;
}

class MeshCameraRays : public testing::TestWithParam<MeshCameraCase>
{
};

TEST_P(MeshCameraRays, MatchPovRayPixelByPixel)
{
    const MeshCameraCase& c = GetParam();
    const std::string sdl =
        std::string(directionSky) + meshMacros + "camera { " + c.camera + " }\n";
    const std::optional<scene::ImagePixels> probe =
        renderDirectionProbe("mesh_camera_rays", c.name, sdl, width, height);
    ASSERT_TRUE(probe);
    const scene::ImagePixels& pov = *probe;

    TestScene parsed(sdl);
    ASSERT_TRUE(parsed.scene && parsed.scene->camera) << parsed.diagnostics();
    const scene::Camera& camera = *parsed.scene->camera;
    ASSERT_EQ(camera.type, scene::Camera::Type::Mesh);
    ASSERT_TRUE(camera.mesh);
    const scene::MeshCameraRays rays(*camera.mesh, scene::resolveCamera(camera), width, height);
    int traced = 0;
    for (int row = 0; row < height; ++row)
    {
        for (int column = 0; column < width; ++column)
        {
            const glm::dvec3 colour = probeColour(pov, column, row);
            glm::dvec3 sum(0.0);
            int cast = 0;
            for (int k = 0; k < rays.raysPerPixel(); ++k)
            {
                if (const std::optional<scene::Ray> ray = rays.ray(column, row, k))
                {
                    sum += (ray->direction + 1.0) * 0.5;
                    ++cast;
                }
            }
            if (cast == 0)
            {
                EXPECT_EQ(colour, glm::dvec3(0.0))
                    << "pixel " << column << ", " << row << ": POV-Ray casts a ray there";
                continue;
            }
            ++traced;
            const glm::dvec3 got = sum / double(cast);
            const glm::dvec3 off = glm::abs(got - colour);
            if (std::max({off.x, off.y, off.z}) > 2e-4)
            {
                ADD_FAILURE() << "pixel " << column << ", " << row << ": colour " << got.x << ", "
                              << got.y << ", " << got.z << "; POV-Ray's " << colour.x << ", "
                              << colour.y << ", " << colour.z;
                return;
            }
        }
    }
    EXPECT_GT(traced, width * height / 3); // the comparison covered the image
}

const MeshCameraCase meshCameraCases[] = {
    {"oneRay", "mesh_camera { 1 0 Grid(0, W * H, 0) } location <0, 0, -0.01>"},
    {"fewerFacesThanPixels", "mesh_camera { 1 0 Grid(0, W * H - 20, 0) }"},
    {"twoRaysAveraged", "mesh_camera { 2 0 Grid(0, W * H, 0) Grid(0, W * H, 0.3) }"},
    {"summedMeshes", "mesh_camera { 1 1 Grid(0, 50, 0) Grid(50, W * H - 50, 0.2) }"},
    {"summedRaysBeyondTheFaces", "mesh_camera { 2 1 Grid(0, 60, 0) Grid(60, W * H - 60, 0) }"},
    {"sideBySide", "mesh_camera { 1 2 Grid(0, W * H / 2, 0) Grid(0, W * H / 2, 0.4) }"},
    {"reversed", "mesh_camera { 1 0 Grid(0, W * H, 0) } direction <0, 0, -1>"},
    {"transformed", "mesh_camera { 1 0 mesh { Whole scale <1, 3, 0.5> "
                    "rotate <20, 30, 10> translate 5 } }"},
    {"uvFlat", "mesh_camera { 1 3 mesh { UvSheet rotate y * 20 } }"},
    {"uvSmooth", "mesh_camera { 1 3 mesh { UvSheet rotate y * 20 } smooth }"},
};

INSTANTIATE_TEST_SUITE_P(MeshCameraRayTest, MeshCameraRays, testing::ValuesIn(meshCameraCases),
                         caseName);

/// What POV-Ray refuses, refused here with the place.
TEST(MeshCameraParse, RefusesWhatPovRayRefuses)
{
    const std::string grid = std::string(meshMacros);
    const std::pair<std::string, std::string> cases[] = {
        {"mesh_camera { 0 0 Grid(0, 4, 0) }", "rays per pixel may not be 0"},
        {"mesh_camera { 1 4 Grid(0, 4, 0) }", "unrecognized distribution method"},
        {"mesh_camera { 2 3 Grid(0, 4, 0) }", "must be 1 for distribution method 2 or 3"},
        {"mesh_camera { 1 0 Grid(0, 4, 0) smooth }", "smooth can only be used"},
        {"mesh_camera { 3 0 Grid(0, 4, 0) Grid(0, 4, 0) }", "must not exceed the number of meshes"},
        {"mesh_camera { 1 0 sphere { 0, 1 } }", "a mesh or mesh2 was expected"},
    };
    for (const auto& [camera, message] : cases)
    {
        TestScene parsed(grid + "camera { " + camera + " }\n");
        EXPECT_NE(parsed.firstError().find(message), std::string::npos)
            << camera << ": " << parsed.firstError();
        EXPECT_NE(parsed.firstError().find("test.pov:"), std::string::npos) << parsed.firstError();
    }
}

} // namespace
} // namespace osgPov::sdltest
