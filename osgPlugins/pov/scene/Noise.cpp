// SPDX-License-Identifier: MIT
// POV-Ray 3.7's noise, evaluated as povray evaluates it so that noise patterns land on the same
// pixels. The lattice noise (generators 1 and 2) interpolates, with the cubic s-curve, a value and
// a gradient per lattice corner, looked up through a hash of the corner in a table of 267 values;
// generator 3 is Perlin's gradient noise over 2048 unit gradients. The hash and Perlin's tables
// come from POV-Ray's linear congruential generator (rebuilt here from its constants); the 267
// values cannot be derived and were measured from povray (scripts/measure_noise_table.py).
#include "Noise.h"

#include "Math.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace osgPov::scene
{

namespace
{

/// POV-Ray's random step: a 32-bit linear congruential generator, of which bits 16..30 are used.
struct PovRandom
{
    std::int32_t state;

    int next()
    {
        state = static_cast<std::int32_t>(static_cast<std::uint32_t>(state) * 1812433253u + 12345u);
        return (state >> 16) & 0x7FFF;
    }
};

/// The lattice noise's coordinates are offset by this before wrapping to 4096 cells, so that
/// negative coordinates hash as POV-Ray's do.
constexpr int kLatticeOffset = -10000;

std::array<std::uint16_t, 8192> makeHashTable()
{
    std::array<std::uint16_t, 8192> table{};
    for (int i = 0; i < 4096; ++i)
    {
        table[i] = static_cast<std::uint16_t>(i);
    }
    PovRandom random{0};
    for (int i = 4095; i >= 0; --i)
    {
        const int j = random.next() % 4096;
        std::swap(table[i], table[j]);
    }
    std::copy(table.begin(), table.begin() + 4096, table.begin() + 4096);
    return table;
}

const std::array<double, 267> kValues = {
#include "NoiseTable.inc"
};

/// One axis of the lattice: the wrapped cell index and the offset within the cell. POV-Ray
/// truncates towards zero and moves negative values down by (1 − 1e-10), so a negative integer
/// stays in its own cell.
struct LatticeAxis
{
    int cell;
    double offset;
};

LatticeAxis latticeAxis(double v)
{
    const int t = v >= 0.0 ? x86Int(v) : x86Int(v - (1.0 - 1e-10));
    // In 64 bits: INT_MIN less the offset must not overflow.
    const auto cell = static_cast<int>((static_cast<long long>(t) - kLatticeOffset) & 0xFFF);
    return {cell, v - t};
}

double sCurve(double t)
{
    return t * t * (3.0 - 2.0 * t);
}

/// The table index of lattice corner (ix, iy, iz) (each already wrapped to 0..4095).
int cornerEntry(const std::array<std::uint16_t, 8192>& hash, int ix, int iy, int iz)
{
    return hash[hash[hash[ix] ^ iy] ^ iz] & 0xFF;
}

/// The corner's contribution: half its value plus its gradient dotted with the offset.
double cornerTerm(int entry, const glm::dvec3& d)
{
    return 0.5 * kValues[entry] + kValues[entry + 1] * d.x + kValues[entry + 2] * d.y +
           kValues[entry + 3] * d.z;
}

/// The s-curve blend of `term` (a double, or a dvec3 for DNoise's three components) over the
/// eight corners of p's lattice cell: in about [-0.5, 0.5] for the value, [-1, 1] for a
/// gradient component. The corners are hashed once, whatever `term` reads.
template <typename Term> auto latticeSum(const glm::dvec3& p, Term term)
{
    const std::array<std::uint16_t, 8192>& hash = noiseHashTable();
    const LatticeAxis ax = latticeAxis(p.x), ay = latticeAxis(p.y), az = latticeAxis(p.z);
    const glm::dvec3 s(sCurve(ax.offset), sCurve(ay.offset), sCurve(az.offset));
    decltype(term(0, glm::dvec3())) sum{};
    for (int cz = 0; cz < 2; ++cz)
    {
        for (int cy = 0; cy < 2; ++cy)
        {
            for (int cx = 0; cx < 2; ++cx)
            {
                const double w =
                    (cx ? s.x : 1.0 - s.x) * (cy ? s.y : 1.0 - s.y) * (cz ? s.z : 1.0 - s.z);
                const int entry = cornerEntry(hash, ax.cell + cx, ay.cell + cy, az.cell + cz);
                const glm::dvec3 d(ax.offset - cx, ay.offset - cy, az.offset - cz);
                sum += w * term(entry, d);
            }
        }
    }
    return sum;
}

// Perlin's gradient noise (generator 3).
constexpr int kPerlinEntries = 2048;
/// Doubled (plus two) so that sums of indices need no wrap.
constexpr std::size_t kPerlinTableSize = 2 * (kPerlinEntries + 1);
/// Coordinates are offset by this before wrapping, as POV-Ray's are.
constexpr double kPerlinRollover = 10000000.023157213;

struct PerlinTables
{
    std::array<int, kPerlinTableSize> permutation{};
    std::array<glm::dvec3, kPerlinTableSize> gradients{};
};

PerlinTables makePerlinTables()
{
    PerlinTables t;
    PovRandom random{1};
    // Gradients uniform on the unit sphere: random points of the cube, kept inside the ball.
    for (int i = 0; i < kPerlinEntries; ++i)
    {
        glm::dvec3 v;
        double s;
        do
        {
            for (int j = 0; j < 3; ++j)
            {
                v[j] = static_cast<double>(random.next() % (kPerlinEntries << 1) - kPerlinEntries) /
                       kPerlinEntries;
            }
            s = glm::dot(v, v);
        } while (s > 1.0 || s < 1.0e-5);
        t.gradients[i] = v / std::sqrt(s);
    }
    for (int i = 0; i < kPerlinEntries; ++i)
    {
        t.permutation[i] = i;
    }
    // POV-Ray's shuffle visits every second slot from the top; kept as it is for its values.
    for (int i = kPerlinEntries; i > 0; i -= 2)
    {
        const int j = random.next() % kPerlinEntries;
        std::swap(t.permutation[i], t.permutation[j]);
    }
    for (int i = 0; i < kPerlinEntries + 2; ++i)
    {
        t.permutation[kPerlinEntries + i] = t.permutation[i];
        t.gradients[kPerlinEntries + i] = t.gradients[i];
    }
    return t;
}

const PerlinTables& perlinTables()
{
    static const PerlinTables tables = makePerlinTables();
    return tables;
}

double perlinNoise(const glm::dvec3& p)
{
    const PerlinTables& tables = perlinTables();
    int b0[3], b1[3];
    double r0[3];
    for (int i = 0; i < 3; ++i)
    {
        const double t = p[i] + kPerlinRollover;
        const int it = x86Int(std::floor(t));
        b0[i] = it & (kPerlinEntries - 1);
        b1[i] = (b0[i] + 1) & (kPerlinEntries - 1);
        r0[i] = t - it;
    }
    const int i = tables.permutation[b0[0]];
    const int j = tables.permutation[b1[0]];
    const int rows[2][2] = {{tables.permutation[i + b0[1]], tables.permutation[j + b0[1]]},
                            {tables.permutation[i + b1[1]], tables.permutation[j + b1[1]]}};
    const glm::dvec3 s(sCurve(r0[0]), sCurve(r0[1]), sCurve(r0[2]));
    double planes[2];
    for (int cz = 0; cz < 2; ++cz)
    {
        const int bz = cz ? b1[2] : b0[2];
        double lines[2];
        for (int cy = 0; cy < 2; ++cy)
        {
            double ends[2];
            for (int cx = 0; cx < 2; ++cx)
            {
                const glm::dvec3 d(r0[0] - cx, r0[1] - cy, r0[2] - cz);
                ends[cx] = glm::dot(tables.gradients[rows[cy][cx] + bz], d);
            }
            lines[cy] = ends[0] + s.x * (ends[1] - ends[0]);
        }
        planes[cz] = lines[0] + s.y * (lines[1] - lines[0]);
    }
    return planes[0] + s.z * (planes[1] - planes[0]);
}

double clampUnit(double v)
{
    return std::min(std::max(v, 0.0), 1.0);
}

/// One octave of Turbulence(): generator 1 takes noise as it is, the others 2·noise − 0.5
/// (clamped only in the first octave, as POV-Ray does).
double octaveNoise(const glm::dvec3& p, NoiseGenerator generator, bool first)
{
    const double n = noise(p, generator);
    if (generator == NoiseGenerator::Original)
    {
        return n;
    }
    const double v = 2.0 * n - 0.5;
    return first ? clampUnit(v) : v;
}

} // namespace

TurbulenceParams storedTurbulence(const TurbulenceParams& t)
{
    return {t.octaves, asStoredFloat(t.lambda), asStoredFloat(t.omega)};
}

std::vector<WaveSource> waveSources(int count)
{
    std::vector<WaveSource> sources;
    // Its own generator state, seeded with a constant of POV-Ray's; bits 16..30 again.
    PovRandom random{-560851967};
    for (int i = 0; i < count; ++i)
    {
        const glm::dvec3 d = dnoise(glm::dvec3(i, 0.0, 0.0));
        const double length = glm::length(d);
        const double frequency = random.next() * 0.000030518509476 + 0.01;
        sources.push_back({length > 0.0 ? d / length : glm::dvec3(0.0), frequency});
    }
    return sources;
}

const std::array<std::uint16_t, 8192>& noiseHashTable()
{
    static const std::array<std::uint16_t, 8192> table = makeHashTable();
    return table;
}

const std::array<double, 267>& noiseValueTable()
{
    return kValues;
}

std::size_t perlinTableSize()
{
    return kPerlinTableSize;
}

glm::dvec3 perlinGradient(std::size_t k)
{
    return perlinTables().gradients[k];
}

int perlinPermutation(std::size_t k)
{
    return perlinTables().permutation[k];
}

const std::array<double, 4098>& patternRandomTable()
{
    static const std::array<double, 4098> table = []
    {
        // POV-Ray draws the table once with boost's mt19937 (default seed 5489, as
        // std::mt19937's) through uniform_real(0, 1): one 32-bit draw over 2^32 per value.
        // Checked against povray's cells pattern, which returns the entry itself.
        std::mt19937 twister;
        std::array<double, 4098> values{};
        for (double& v : values)
        {
            v = static_cast<double>(twister()) / 4294967296.0;
        }
        return values;
    }();
    return table;
}

int cellHash(int ix, int iy, int iz)
{
    const std::array<std::uint16_t, 8192>& hash = noiseHashTable();
    return hash[hash[hash[ix & 0xFFF] ^ (iy & 0xFFF)] ^ (iz & 0xFFF)];
}

double noise(const glm::dvec3& p, NoiseGenerator generator)
{
    if (generator == NoiseGenerator::Perlin)
    {
        // POV-Ray's correction of the gradient noise's bias and range.
        return clampUnit(0.5 * (1.59 * perlinNoise(p) + 0.985));
    }
    const double sum = latticeSum(p, cornerTerm);
    if (generator == NoiseGenerator::RangeCorrected)
    {
        // The lattice sum spans about [-1.05242, 0.988997]: stretched onto [0, 1].
        return clampUnit((sum + 1.05242) * 0.48985582);
    }
    return clampUnit(sum + 0.5);
}

glm::dvec3 dnoise(const glm::dvec3& p)
{
    // Components from entries e, e + 4 and e + 8 of each corner.
    return latticeSum(p,
                      [](int entry, const glm::dvec3& d) {
                          return glm::dvec3(cornerTerm(entry, d), cornerTerm(entry + 4, d),
                                            cornerTerm(entry + 8, d));
                      });
}

double turbulence(const glm::dvec3& p, const TurbulenceParams& t, NoiseGenerator generator)
{
    double value = octaveNoise(p, generator, true);
    double l = t.lambda, o = t.omega;
    for (int i = 2; i <= t.octaves; ++i)
    {
        value += o * octaveNoise(p * l, generator, false);
        l *= t.lambda;
        o *= t.omega;
    }
    return value;
}

glm::dvec3 dturbulence(const glm::dvec3& p, const TurbulenceParams& t)
{
    glm::dvec3 result = dnoise(p);
    double l = t.lambda, o = t.omega;
    for (int i = 2; i <= t.octaves; ++i)
    {
        result += o * dnoise(p * l);
        l *= t.lambda;
        o *= t.omega;
    }
    return result;
}

} // namespace osgPov::scene
