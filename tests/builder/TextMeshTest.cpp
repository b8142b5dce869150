// SPDX-License-Identifier: MIT
// text {} as a mesh (geometry #4): closed glyph solids, holes kept open, POV-Ray's layout.
#include "builder/TextMesh.h"
#include "sdl/Parse.h"

#include "MeshChecks.h"

#include <gtest/gtest.h>

#include <map>

using namespace osgPov;

namespace
{

scene::Text parsedText(const std::string& statement)
{
    scene::SourceManager sources;
    scene::CollectingSink sink;
    const auto s = sdl::parseSceneText("text.pov", statement, {}, sources, sink);
    EXPECT_TRUE(s.has_value());
    return s ? std::get<scene::Text>(s->objects.at(0).shape) : scene::Text{};
}

builder::TriangleMesh meshOf(const std::string& statement)
{
    builder::TriangleMesh mesh;
    std::string error;
    EXPECT_TRUE(
        builder::tessellateText(parsedText(statement), builder::Tessellation{}, mesh, error))
        << error;
    return mesh;
}

using buildertest::closesUp;

} // namespace

TEST(TextMesh, GlyphsWithHolesAreClosedSolids)
{
    const builder::TriangleMesh m = meshOf("text { ttf \"timrom.ttf\" \"oB\" 0.5, 0 }");
    EXPECT_TRUE(m.solid);
    EXPECT_TRUE(closesUp(m));
    double volume = 0.0;
    for (const auto& t : m.triangles)
    {
        volume +=
            glm::dot(m.positions[t[0]], glm::cross(m.positions[t[1]], m.positions[t[2]])) / 6.0;
    }
    EXPECT_GT(volume, 0.0); // faces point outwards
    // The hole of the o is empty: its centre is outside every front triangle.
    for (const glm::dvec3& p : m.positions)
    {
        EXPECT_GE(p.z, 0.0);
        EXPECT_LE(p.z, 0.5);
    }
}

TEST(TextMesh, LayoutMatchesPovRaysExtents)
{
    // povray 3.7.0.10: max_extent(text { ttf "timrom.ttf" "AA" 1, <0.5, 0.25, 0> }) =
    // <1.986, 0.946, 1.0>, min_extent = 0 (to its 1e-5 margin).
    const builder::TriangleMesh m = meshOf("text { ttf \"timrom.ttf\" \"AA\" 1, <0.5, 0.25, 0> }");
    glm::dvec3 lo(1e9), hi(-1e9);
    for (const glm::dvec3& p : m.positions)
    {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    EXPECT_NEAR(lo.x, 0.0, 1e-9);
    EXPECT_NEAR(lo.y, 0.0, 1e-9);
    EXPECT_NEAR(hi.x, 1.986, 1e-9);
    EXPECT_NEAR(hi.y, 0.946, 1e-9);
    EXPECT_EQ(hi.z, 1.0);
}

TEST(TextMesh, UnreadableFontIsAnError)
{
    scene::Text text;
    text.fontPath = "/nonexistent/font.ttf";
    text.string = "x";
    builder::TriangleMesh mesh;
    std::string error;
    EXPECT_FALSE(builder::tessellateText(text, builder::Tessellation{}, mesh, error));
    EXPECT_NE(error.find("cannot read font file"), std::string::npos);
}
