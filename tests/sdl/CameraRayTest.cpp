// SPDX-License-Identifier: MIT
// scene::primaryRay against POV-Ray, pixel by pixel: povray renders a sky_sphere whose colour is
// the ray's direction (rgb = (d + 1) / 2, 16 bits a channel, no gamma), and each pixel's
// direction must match the one primaryRay gives for the same camera within 2e-4 (what the
// 16-bit file keeps, 1.5e-5, plus povray's single-precision colours). Pixels where POV-Ray casts
// no ray are black in its image and must have none here.

#include "DirectionProbe.h"
#include "TestScene.h"

#include "scene/CameraRay.h"

#include <glm/geometric.hpp>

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
    const std::string sdl = std::string(directionSky) + "camera { " + c.camera + " }\n";
    const std::optional<scene::ImagePixels> probe =
        renderDirectionProbe("camera_rays", c.name, sdl, width, height);
    ASSERT_TRUE(probe);
    const scene::ImagePixels& pov = *probe;

    TestScene parsed(sdl);
    ASSERT_TRUE(parsed.scene && parsed.scene->camera) << parsed.diagnostics();
    const scene::CameraRays rays = scene::resolveCamera(*parsed.scene->camera);
    double worst = 0.0;
    int traced = 0;
    for (int row = 0; row < height; ++row)
    {
        for (int column = 0; column < width; ++column)
        {
            const glm::dvec3 colour = probeColour(pov, column, row);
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
    // A lens `normal`: each unit direction tilted by the pattern at the lens coordinates.
    {"normalWaves", "location <1, 2, 3> right x*4/3 look_at <2, 1, 5> angle 70 "
                    "normal { waves 0.3 frequency 5 phase 0.2 }"},
    {"normalRipplesScaled", "location <1, 2, 3> right x*4/3 look_at <2, 1, 5> "
                            "normal { ripples 0.4 scale 0.3 rotate z*30 translate x*0.1 }"},
    {"normalBumps", "location <1, 2, 3> right x*4/3 look_at <2, 1, 5> normal { bumps 0.5 "
                    "scale 0.05 }"},
    {"normalDents", "location <1, 2, 3> right x*4/3 look_at <2, 1, 5> normal { dents 0.8 "
                    "scale 0.1 }"},
    {"normalWrinkles", "location <1, 2, 3> right x*4/3 look_at <2, 1, 5> normal { wrinkles "
                       "0.3 scale 0.1 }"},
    {"normalCrackle", "location <1, 2, 3> right x*4/3 look_at <2, 1, 5> "
                      "normal { crackle 0.2 scale 0.1 }"},
    {"normalGradientSlopeMap",
     "location <1, 2, 3> right x*4/3 look_at <2, 1, 5> normal { gradient x 0.5 "
     "slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } scale 0.25 }"},
    {"normalTurbulence", "location <1, 2, 3> right x*4/3 look_at <2, 1, 5> "
                         "normal { marble 0.4 turbulence 0.5 scale 0.3 }"},
    {"fisheyeNormal", "fisheye location <1, 2, 3> right x*4/3 look_at <2, 1, 5> angle 200 "
                      "normal { waves 0.2 frequency 2 }"},
    {"panoramicNormal", "panoramic location <1, 2, 3> right x*4/3 look_at <2, 1, 5> "
                        "normal { bumps 0.3 scale 0.2 }"},
    {"cylinder2Normal", "cylinder 2 location <1, 2, 3> right x*4/3 look_at <2, 1, 5> "
                        "normal { ripples 0.3 }"},
    {"orthographicNormal", "orthographic location <1, 2, 3> right x*4/3 look_at <2, 1, 5> "
                           "normal { waves 0.3 frequency 3 }"},
};

INSTANTIATE_TEST_SUITE_P(CameraRayTest, CameraRays, testing::ValuesIn(cameraCases), caseName);

} // namespace
} // namespace osgPov::sdltest
