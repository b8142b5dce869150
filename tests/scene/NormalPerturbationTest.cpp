// SPDX-License-Identifier: MIT
// Normal maps on the CPU (scene/NormalPerturbation.h): a map's value picks and weighs its
// entries' tilted normals as POV-Ray's Perturb_Normal does. bumps tilts by amount · DNoise, so
// blending two bumps entries is one bumps normal of the blended amount: the expected values
// are perturbedNormal's own of single normals.
#include "scene/NormalPerturbation.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

using namespace osgPov;
using scene::NormalMapEntry;
using scene::NormalPattern;
using scene::PatternKind;

namespace
{

std::shared_ptr<const NormalPattern> bumps(double amount)
{
    NormalPattern n;
    n.pattern.pattern.kind = PatternKind::Bumps;
    n.amount = amount;
    return std::make_shared<const NormalPattern>(n);
}

NormalPattern mapOf(PatternKind kind, std::vector<NormalMapEntry> entries)
{
    NormalPattern n;
    n.pattern.pattern.kind = kind;
    n.normalMap = std::move(entries);
    return n;
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b)
{
    EXPECT_NEAR(a.x, b.x, 1e-12);
    EXPECT_NEAR(a.y, b.y, 1e-12);
    EXPECT_NEAR(a.z, b.z, 1e-12);
}

const glm::dvec3 up(0.0, 1.0, 0.0);
const auto generator = scene::NoiseGenerator::RangeCorrected;

} // namespace

TEST(NormalMap, BlendsTheTwoEntriesAroundTheValue)
{
    // gradient x at x = 0.3125 lies a quarter of the way from 0.25 to 0.5 (values a float
    // holds exactly, as POV-Ray stores them).
    const NormalPattern map =
        mapOf(PatternKind::Gradient, {{0.25, bumps(0.2)}, {0.5, bumps(0.6)}, {0.875, bumps(4.0)}});
    const glm::dvec3 p(0.3125, 0.7, 0.2);
    expectNear(scene::perturbedNormal(map, up, p, generator),
               scene::perturbedNormal(*bumps(0.3), up, p, generator));
    // Below the first entry, the first alone; the amount of the map's own normal is unused.
    NormalPattern below = map;
    below.amount = 3.0;
    const glm::dvec3 q(0.1, 0.7, 0.2);
    expectNear(scene::perturbedNormal(below, up, q, generator),
               scene::perturbedNormal(*bumps(0.2), up, q, generator));
}

TEST(NormalMap, AListPatternsCellPicksItsEntry)
{
    const NormalPattern map = mapOf(PatternKind::Checker, {{0, bumps(0.2)}, {1, bumps(0.9)}});
    const glm::dvec3 even(0.5, 0.5, 0.5);
    const glm::dvec3 odd(1.5, 0.5, 0.5);
    expectNear(scene::perturbedNormal(map, up, even, generator),
               scene::perturbedNormal(*bumps(0.2), up, even, generator));
    expectNear(scene::perturbedNormal(map, up, odd, generator),
               scene::perturbedNormal(*bumps(0.9), up, odd, generator));
}

TEST(NormalMap, AverageWeighsEveryEntry)
{
    const NormalPattern map = mapOf(PatternKind::Average, {{3, bumps(0.2)}, {1, bumps(1.0)}});
    const glm::dvec3 p(0.3, -1.2, 2.5);
    expectNear(scene::perturbedNormal(map, up, p, generator),
               scene::perturbedNormal(*bumps(0.4), up, p, generator));
}

TEST(NormalMap, EntriesLieInTheMapsSpace)
{
    // The map scaled by 2: its entry is evaluated at the map's point, p / 2, and the normal
    // tilted there as the entry alone, scaled the same, tilts it.
    NormalPattern map = mapOf(PatternKind::Checker, {{0, bumps(0.5)}, {1, bumps(0.5)}});
    map.pattern.transform = scene::scaling(glm::dvec3(2.0));
    NormalPattern alone = *bumps(0.5);
    alone.pattern.transform = map.pattern.transform;
    const glm::dvec3 p(0.7, 0.3, 2.9);
    expectNear(scene::perturbedNormal(map, up, p, generator),
               scene::perturbedNormal(alone, up, p, generator));
}
