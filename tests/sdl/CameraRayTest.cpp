// SPDX-License-Identifier: MIT
// scene::primaryRay against POV-Ray, pixel by pixel: povray renders a sky_sphere whose colour is
// the ray's direction (rgb = (d + 1) / 2, 16 bits a channel, no gamma), and each pixel's
// direction must match the one primaryRay gives for the same camera within 2e-4 (what the
// 16-bit file keeps, 1.5e-5, plus povray's single-precision colours). Pixels where POV-Ray casts
// no ray are black in its image and must have none here.

#include "TestScene.h"

#include "scene/CameraRay.h"
#include "scene/PngFile.h"

#include <glm/geometric.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace osgPov::sdltest
{
namespace
{

struct CameraCase
{
    std::string name;
    std::string camera; ///< the camera statement's body
};

void PrintTo(const CameraCase& c, std::ostream* out)
{
    *out << "camera { " << c.camera << " }";
}

std::string caseName(const testing::TestParamInfo<CameraCase>& info)
{
    return info.param.name;
}

class CameraRays : public testing::TestWithParam<CameraCase>
{
};

constexpr int width = 40;
constexpr int height = 30;

TEST_P(CameraRays, MatchPovRayPixelByPixel)
{
    const CameraCase& c = GetParam();
    const std::string sdl =
        "#version 3.7;\n"
        "global_settings { assumed_gamma 1.0 }\n"
        "sky_sphere { pigment { average pigment_map {\n"
        "  [1 function { x * 0.5 + 0.5 } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]\n"
        "  [1 function { y * 0.5 + 0.5 } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]\n"
        "  [1 function { z * 0.5 + 0.5 } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }] } } }\n"
        "camera { " +
        c.camera + " }\n";
    const std::filesystem::path dir =
        std::filesystem::path(OSGPOV_BINARY_DIR) / "tests" / "camera_rays" / c.name;
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "probe.pov") << sdl;
    const std::string command = "cd '" + dir.string() +
                                "' && povray -D -GA +Iprobe.pov +Oprobe.png +FN16 File_Gamma=1.0 "
                                "+W" +
                                std::to_string(width) + " +H" + std::to_string(height) +
                                " > povray.log 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << "povray failed: see " << dir / "povray.log";
    scene::PngPixels pov;
    std::string error;
    ASSERT_TRUE(
        scene::readPngPixels((dir / "probe.png").string(), scene::PngExpansion::Rgba, pov, error))
        << error;
    ASSERT_EQ(pov.width, width);
    ASSERT_EQ(pov.height, height);

    TestScene parsed(sdl);
    ASSERT_TRUE(parsed.scene && parsed.scene->camera) << parsed.diagnostics();
    const scene::CameraRays rays = scene::resolveCamera(*parsed.scene->camera);
    double worst = 0.0;
    int traced = 0;
    for (int row = 0; row < height; ++row)
    {
        for (int column = 0; column < width; ++column)
        {
            const double scale = pov.sixteen ? 65535.0 : 255.0;
            const glm::dvec3 colour(pov.sample(column, row, 0) / scale,
                                    pov.sample(column, row, 1) / scale,
                                    pov.sample(column, row, 2) / scale);
            const std::optional<scene::Ray> ray =
                scene::primaryRay(rays, column, row, width, height);
            if (!ray)
            {
                EXPECT_EQ(colour, glm::dvec3(0.0))
                    << "pixel " << column << ", " << row << ": POV-Ray casts a ray there";
                continue;
            }
            ++traced;
            const glm::dvec3 expected = colour * 2.0 - 1.0;
            const glm::dvec3 got = glm::normalize(ray->direction);
            const glm::dvec3 off = glm::abs(got - expected);
            worst = std::max({worst, off.x, off.y, off.z});
            if (worst > 2e-4)
            {
                ADD_FAILURE() << "pixel " << column << ", " << row << ": direction " << got.x
                              << ", " << got.y << ", " << got.z << "; POV-Ray's " << expected.x
                              << ", " << expected.y << ", " << expected.z;
                return;
            }
        }
    }
    EXPECT_GT(traced, width * height / 4); // the comparison covered the image
}

const CameraCase cameraCases[] = {
    {"perspective", "location <1, 2, 3> right x*4/3 look_at <2, 1, 5> angle 70"},
    {"fisheye", "fisheye location <1, 2, 3> right x*4/3 look_at <2, 1, 5>"},
    {"fisheyeWide", "fisheye location <1, 2, 3> right x*4/3 look_at <2, 1, 5> angle 230"},
    {"fisheyeStretched", "fisheye location <1, 2, 3> right x*2 up y*0.8 look_at <2, 1, 5> "
                         "angle 180"},
    {"ultraWideAngle", "ultra_wide_angle location <1, 2, 3> right x*4/3 look_at <2, 1, 5>"},
    {"ultraWideAngle220", "ultra_wide_angle location <-1, 2, 3> right x*4/3 look_at <2, 1, 5> "
                          "angle 220"},
    {"omnimax", "omnimax location <1, 2, 3> right x*4/3 look_at <2, 1, 5>"},
    {"omnimaxWide", "omnimax location <1, 2, 3> right x*2 look_at <2, 1, 5>"},
    {"omnimaxTall", "omnimax location <1, 2, 3> right x*0.8 look_at <2, 1, 5>"},
    {"panoramic", "panoramic location <1, 2, 3> right x*4/3 look_at <2, 1, 5>"},
    {"panoramicScaled", "panoramic location <1, 2, 3> right x*2 up y*0.5 look_at <2, 1, 5>"},
    {"cylinder1", "cylinder 1 location <1, 2, 3> right x*4/3 look_at <2, 1, 5> angle 100"},
    {"cylinder2", "cylinder 2 location <1, 2, 3> right x*4/3 up y*1.5 look_at <2, 1, 5>"},
    {"cylinder3", "cylinder 3 location <1, 2, 3> right x*4/3 look_at <2, 1, 5> angle 200"},
    {"cylinder4", "cylinder 4 location <1, 2, 3> right x*4/3 look_at <2, 1, 5> angle 150"},
    {"spherical", "spherical location <1, 2, 3> right x*4/3 look_at <2, 1, 5>"},
    {"sphericalAngle", "spherical location <1, 2, 3> right x*4/3 look_at <2, 1, 5> angle 200"},
    {"sphericalAngles", "spherical location <1, 2, 3> look_at <2, 1, 5> angle 300, 100"},
    {"sphericalTransformed", "spherical location <1, 2, 3> look_at <2, 1, 5> rotate <10, 20, 30>"},
};

INSTANTIATE_TEST_SUITE_P(CameraRayTest, CameraRays, testing::ValuesIn(cameraCases), caseName);

} // namespace
} // namespace osgPov::sdltest
