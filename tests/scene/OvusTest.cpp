// SPDX-License-Identifier: MIT
// The ovus's outline (scene/Ovus.h): its three arcs meet with one tangent, its rays and its
// inside agree, and its poles and widest ring lie where the geometry puts them.
#include "scene/Ovus.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace osgPov;

namespace
{

/// Both cases POV-Ray distinguishes (top smaller or larger than the bottom), the equal radii
/// between them, a top sphere larger than 4/3 of the bottom one (its joint then below the
/// bottom sphere's top) and a tiny one.
const std::vector<scene::Ovus> ovi = {
    {1.0, 0.65}, {1.0, 1.0}, {0.5, 0.6}, {0.45, 0.85}, {0.6, 0.05}};

} // namespace

TEST(Ovus, ArcsMeetWithOneTangent)
{
    for (const scene::Ovus& o : ovi)
    {
        const scene::OvusProfile p = scene::ovusProfile(o);
        const double C = p.connectingRadius;
        EXPECT_DOUBLE_EQ(C, 2.0 * std::max(o.bottomRadius, o.topRadius));
        const glm::dvec2 top(0.0, o.bottomRadius);
        // Each joint lies on its sphere and on the connecting circle ...
        EXPECT_NEAR(glm::length(p.bottomJoint), o.bottomRadius, 1e-12);
        EXPECT_NEAR(glm::length(p.bottomJoint - p.connectingCentre), C, 1e-12);
        EXPECT_NEAR(glm::length(p.topJoint - top), o.topRadius, 1e-12);
        EXPECT_NEAR(glm::length(p.topJoint - p.connectingCentre), C, 1e-12);
        // ... where both share their normal, so the outline has no crease.
        const glm::dvec2 nb = glm::normalize(p.bottomJoint);
        const glm::dvec2 nc = glm::normalize(p.bottomJoint - p.connectingCentre);
        EXPECT_NEAR(glm::dot(nb, nc), 1.0, 1e-12);
        const glm::dvec2 nt = glm::normalize(p.topJoint - p.connectingCentre);
        EXPECT_NEAR(glm::dot(glm::normalize(p.topJoint - top), nt), 1.0, 1e-9);
        EXPECT_LT(p.bottomJoint.y, p.topJoint.y);
        EXPECT_LE(p.connectingCentre.x, 0.0); // across the axis: the lemon, not the apple
    }
}

TEST(Ovus, PovRaysClosedFormsForItsTwoCases)
{
    // Top smaller: the lemon's circle centre at V = 2r − R − r²/2R, its bottom joint at −V.
    const scene::OvusProfile small = scene::ovusProfile({1.0, 0.65});
    const double V = 2 * 0.65 - 1.0 - 0.65 * 0.65 / 2.0;
    EXPECT_NEAR(small.connectingCentre.y, V, 1e-15);
    EXPECT_NEAR(small.bottomJoint.y, -V, 1e-15);
    // Top larger: V = R − 2r + 1.5 r²/R, the top joint at 2R − V.
    const scene::OvusProfile large = scene::ovusProfile({0.5, 0.6});
    const double W = 0.5 - 1.2 + 1.5 * 0.36 / 0.5;
    EXPECT_NEAR(large.connectingCentre.y, W, 1e-15);
    EXPECT_NEAR(large.topJoint.y, 1.0 - W, 1e-12);
}

TEST(Ovus, PolesAndWidestRing)
{
    const scene::Ovus o{1.0, 0.65};
    const std::vector<scene::OvusHit> down =
        scene::ovusHits(o, glm::dvec3(0.0, 5.0, 0.0), glm::dvec3(0.0, -1.0, 0.0));
    ASSERT_EQ(down.size(), 2u);
    EXPECT_NEAR(down[0].t, 5.0 - 1.65, 1e-9); // the top of the top sphere
    EXPECT_NEAR(down[1].t, 5.0 + 1.0, 1e-9);  // the bottom of the bottom one
    EXPECT_NEAR(down[0].normal.y, 1.0, 1e-9);
    // Across the axis at the lemon's centre height: its widest ring, C − H from the axis.
    const scene::OvusProfile p = scene::ovusProfile(o);
    const std::vector<scene::OvusHit> across =
        scene::ovusHits(o, glm::dvec3(-5.0, p.connectingCentre.y, 0.0), glm::dvec3(1.0, 0.0, 0.0));
    ASSERT_EQ(across.size(), 2u);
    const double widest = p.connectingRadius + p.connectingCentre.x;
    EXPECT_NEAR(across[0].t, 5.0 - widest, 1e-9);
    EXPECT_NEAR(across[1].t, 5.0 + widest, 1e-9);
    EXPECT_NEAR(across[1].normal.x, 1.0, 1e-9);
    EXPECT_GT(widest, o.bottomRadius); // wider than the bottom sphere: the lemon bulges
}

TEST(Ovus, RaysAndInsideAgree)
{
    for (const scene::Ovus& o : ovi)
    {
        for (int k = 0; k < 200; ++k)
        {
            // Rays from all around, through points near the shape.
            const double a = 0.7 * k;
            const double b = 1.3 * k;
            const glm::dvec3 origin(3.0 * std::cos(a) * std::sin(b), 3.0 * std::cos(b),
                                    3.0 * std::sin(a) * std::sin(b));
            const glm::dvec3 target(0.3 * std::sin(k), 0.5 + 0.4 * std::cos(2.0 * k),
                                    0.2 * std::cos(3.0 * k));
            const glm::dvec3 d = target - origin;
            const std::vector<scene::OvusHit> hits = scene::ovusHits(o, origin, d);
            ASSERT_EQ(hits.size() % 2, 0u);
            double last = 0.0;
            bool inside = false;
            for (const scene::OvusHit& h : hits)
            {
                // Between two crossings the ray is inside or out as their count says.
                EXPECT_EQ(scene::insideOvus(o, origin + 0.5 * (last + h.t) * d), inside);
                // The normal points out of the shape.
                const glm::dvec3 q = origin + h.t * d;
                EXPECT_TRUE(scene::insideOvus(o, q - 1e-6 * h.normal));
                EXPECT_FALSE(scene::insideOvus(o, q + 1e-6 * h.normal));
                inside = !inside;
                last = h.t;
            }
        }
    }
}
