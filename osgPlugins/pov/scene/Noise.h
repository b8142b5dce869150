// SPDX-License-Identifier: MIT
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace osgPov::scene
{

/// POV-Ray 3.7's noise generators (`noise_generator N`, global or per pattern).
enum class NoiseGenerator
{
    Original = 1,       ///< POV-Ray 3.1's lattice noise, value + 0.5
    RangeCorrected = 2, ///< the same lattice, rescaled to about [0, 1] (3.7's default)
    Perlin = 3,         ///< Perlin's improved gradient noise
};

/// `turbulence`'s fractal sum: how many octaves, each `lambda` times finer and `omega` times
/// weaker than the one before (POV-Ray's defaults 6, 2, 0.5).
struct TurbulenceParams
{
    int octaves = 6;
    double lambda = 2.0;
    double omega = 0.5;

    bool operator==(const TurbulenceParams& o) const
    {
        return octaves == o.octaves && lambda == o.lambda && omega == o.omega;
    }
};

/// `t` with lambda and omega rounded as POV-Ray stores them (32-bit floats).
TurbulenceParams storedTurbulence(const TurbulenceParams& t);

/// POV-Ray's Noise(): a lattice noise in [0, 1] at `p`, as povray 3.7 computes it (checked to
/// 1e-15 against povray's f_noise3d and vturbulence, tests/scene/NoiseTest.cpp).
double noise(const glm::dvec3& p, NoiseGenerator generator);

/// POV-Ray's DNoise(): the vector-valued lattice noise (each component in about [-1, 1]) that
/// turbulence warps and bump normals use. Generator 3 has no vector form in POV-Ray 3.7: every
/// generator uses this one.
glm::dvec3 dnoise(const glm::dvec3& p);

/// POV-Ray's Turbulence(): the fractal sum of noise (granite, agate, marble and wood use it).
double turbulence(const glm::dvec3& p, const TurbulenceParams& t, NoiseGenerator generator);

/// POV-Ray's DTurbulence(): the fractal sum of dnoise (the turbulence warp, `vturbulence`).
glm::dvec3 dturbulence(const glm::dvec3& p, const TurbulenceParams& t);

/// One of the wave sources of the ripples and waves patterns: a point on the unit sphere
/// (POV-Ray's normalised DNoise at <i, 0, 0>) and, for waves, its frequency.
struct WaveSource
{
    glm::dvec3 center;
    double frequency;
};

/// POV-Ray's wave sources: `number_of_waves` of them (10 by default).
std::vector<WaveSource> waveSources(int count = 10);

/// The tables the lattice noise reads, laid out for a shader: POV-Ray's hash permutation of
/// 0..4095 (doubled to 8192 so that the sum of a hash and 4095 needs no wrap), and its 267
/// lattice values (half of value k goes with the gradient k + 1, k + 2, k + 3).
const std::array<std::uint16_t, 8192>& noiseHashTable();
const std::array<double, 267>& noiseValueTable();

/// Generator 3's tables (Perlin's gradient noise over 2048 unit gradients), for a shader: entry
/// k's gradient and its permutation value, k up to 2 · 2048 + 1 (the second half repeats the
/// first, so that sums of two need no wrap).
std::size_t perlinTableSize();
glm::dvec3 perlinGradient(std::size_t k);
int perlinPermutation(std::size_t k);

/// The start of POV-Ray's pattern random table (`gPatternRands`, 32768 uniform doubles in
/// [0, 1) from a Mersenne twister with its default seed), which the crackle and cells patterns
/// index by a cell's hash (at most 4095, plus 2 for the third coordinate): all they ever read.
const std::array<double, 4098>& patternRandomTable();

/// POV-Ray's Hash3d(): the hash of cell (ix, iy, iz), each wrapped to 12 bits (0..4095).
int cellHash(int ix, int iy, int iz);

} // namespace osgPov::scene
