// SPDX-License-Identifier: MIT
#include "Flip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace osgPov::compare
{

namespace
{

constexpr double pi = 3.14159265358979323846;

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;

/// One channel of an image, in floats: the filters work a channel at a time.
struct Plane
{
    int width = 0;
    int height = 0;
    std::vector<float> values;
};

Plane emptyPlane(int width, int height)
{
    return Plane{width, height, std::vector<float>(static_cast<std::size_t>(width) * height)};
}

void requireValidOptions(const FlipOptions& options)
{
    if (!(options.pixelsPerDegree > 0.0) || !std::isfinite(options.pixelsPerDegree))
    {
        throw std::invalid_argument("FLIP needs a positive pixelsPerDegree, not " +
                                    std::to_string(options.pixelsPerDegree));
    }
}

// --- Colour spaces --------------------------------------------------------------------------

/// Linear sRGB to CIE XYZ under D65, as exact fractions: the matrix the FLIP reference takes
/// from image-engineering.de (technote 958), so that our numbers match the reference's. Each
/// row sums to the D65 white, and the Y row to exactly 1.
const Mat3 rgbToXyz = {{
    {10135552.0 / 24577794.0, 8788810.0 / 24577794.0, 4435075.0 / 24577794.0},
    {2613072.0 / 12288897.0, 8788810.0 / 12288897.0, 887015.0 / 12288897.0},
    {1425312.0 / 73733382.0, 8788810.0 / 73733382.0, 70074185.0 / 73733382.0},
}};

Vec3 multiply(const Mat3& m, const Vec3& v)
{
    return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
            m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
            m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

/// Inverse by cofactors; computed rather than written out so that it is the exact inverse
/// of rgbToXyz in double precision and white goes back to (1, 1, 1).
Mat3 inverse(const Mat3& m)
{
    Mat3 cofactors{};
    for (int r = 0; r < 3; ++r)
    {
        for (int c = 0; c < 3; ++c)
        {
            const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
            cofactors[r][c] = m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1];
        }
    }
    const double det =
        m[0][0] * cofactors[0][0] + m[0][1] * cofactors[0][1] + m[0][2] * cofactors[0][2];
    Mat3 result{};
    for (int r = 0; r < 3; ++r)
    {
        for (int c = 0; c < 3; ++c)
        {
            result[r][c] = cofactors[c][r] / det;
        }
    }
    return result;
}

const Mat3& xyzToRgb()
{
    static const Mat3 m = inverse(rgbToXyz);
    return m;
}

/// The D65 white that YCxCz and CIELAB are relative to: XYZ of linear RGB (1, 1, 1), so that
/// white has L* = 100 exactly.
const Vec3& whitePoint()
{
    static const Vec3 white = multiply(rgbToXyz, {1.0, 1.0, 1.0});
    return white;
}

/// The sRGB transfer function, inverted, for every 8-bit level.
const std::array<float, 256>& srgbToLinearTable()
{
    static const std::array<float, 256> table = []
    {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i)
        {
            const double c = i / 255.0;
            t[i] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
        }
        return t;
    }();
    return table;
}

Vec3 linearRgb(const RgbImage& image, std::size_t pixel)
{
    const std::array<float, 256>& table = srgbToLinearTable();
    const std::uint8_t* rgb = &image.pixels[pixel * 3];
    return {table[rgb[0]], table[rgb[1]], table[rgb[2]]};
}

/// YCxCz: CIELAB without its cube root, so that it is linear in XYZ and may be filtered.
Vec3 xyzToYcxcz(const Vec3& xyz)
{
    const Vec3& white = whitePoint();
    const double x = xyz[0] / white[0], y = xyz[1] / white[1], z = xyz[2] / white[2];
    return {116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)};
}

Vec3 ycxczToXyz(const Vec3& ycxcz)
{
    const Vec3& white = whitePoint();
    const double y = (ycxcz[0] + 16.0) / 116.0;
    const double x = y + ycxcz[1] / 500.0;
    const double z = y - ycxcz[2] / 200.0;
    return {x * white[0], y * white[1], z * white[2]};
}

/// CIELAB's companding function, with its linear part near black.
double labCompand(double t)
{
    constexpr double delta = 6.0 / 29.0;
    return t > delta * delta * delta ? std::cbrt(t) : t / (3.0 * delta * delta) + 4.0 / 29.0;
}

/// CIELAB with the Hunt effect: chroma is scaled by 0.01·L*, so dark colours, whose hue is
/// hard to see, count for less.
Vec3 linearRgbToHuntLab(const Vec3& rgb)
{
    const Vec3 xyz = multiply(rgbToXyz, rgb);
    const Vec3& white = whitePoint();
    const double fx = labCompand(xyz[0] / white[0]);
    const double fy = labCompand(xyz[1] / white[1]);
    const double fz = labCompand(xyz[2] / white[2]);
    const double l = 116.0 * fy - 16.0;
    return {l, 0.01 * l * 500.0 * (fx - fy), 0.01 * l * 200.0 * (fy - fz)};
}

/// HyAB: city-block in lightness, Euclidean in chroma; better than ΔE for large differences.
double hyab(const Vec3& p, const Vec3& q)
{
    return std::abs(p[0] - q[0]) + std::hypot(p[1] - q[1], p[2] - q[2]);
}

// --- Separable filtering --------------------------------------------------------------------

/// Odd-length 1D kernel; weight i applies to the sample i − radius away.
using Kernel = std::vector<float>;

int kernelRadius(const Kernel& kernel)
{
    return int(kernel.size() / 2);
}

/// Correlates every row with `kernel`, repeating the edge pixels beyond the borders.
Plane filterRows(const Plane& in, const Kernel& kernel)
{
    const int r = kernelRadius(kernel);
    const int w = in.width;
    Plane out = emptyPlane(in.width, in.height);
    std::vector<float> padded(static_cast<std::size_t>(w) + 2 * r);
    for (int y = 0; y < in.height; ++y)
    {
        const float* src = &in.values[static_cast<std::size_t>(y) * w];
        for (int i = 0; i < w + 2 * r; ++i)
        {
            padded[i] = src[std::clamp(i - r, 0, w - 1)];
        }
        // Tap by tap along the whole row, rather than pixel by pixel, so the inner loop
        // vectorises.
        float* dst = &out.values[static_cast<std::size_t>(y) * w];
        for (int j = 0; j <= 2 * r; ++j)
        {
            const float k = kernel[j];
            const float* shifted = &padded[j];
            for (int x = 0; x < w; ++x)
            {
                dst[x] += k * shifted[x];
            }
        }
    }
    return out;
}

/// Correlates every column with `kernel`, repeating the edge rows beyond the borders; done
/// row by row so the inner loop runs along memory.
Plane filterColumns(const Plane& in, const Kernel& kernel)
{
    const int r = kernelRadius(kernel);
    const int w = in.width;
    Plane out = emptyPlane(in.width, in.height);
    for (int y = 0; y < in.height; ++y)
    {
        float* dst = &out.values[static_cast<std::size_t>(y) * w];
        for (int j = 0; j <= 2 * r; ++j)
        {
            const int sy = std::clamp(y + j - r, 0, in.height - 1);
            const float* src = &in.values[static_cast<std::size_t>(sy) * w];
            const float k = kernel[j];
            for (int x = 0; x < w; ++x)
            {
                dst[x] += k * src[x];
            }
        }
    }
    return out;
}

Kernel toKernel(const std::vector<double>& weights)
{
    return Kernel(weights.begin(), weights.end());
}

std::vector<double> scaled(std::vector<double> weights, double factor)
{
    for (double& w : weights)
    {
        w *= factor;
    }
    return weights;
}

double sum(const std::vector<double>& weights)
{
    double s = 0.0;
    for (double w : weights)
    {
        s += w;
    }
    return s;
}

// --- Colour pipeline ------------------------------------------------------------------------

/// A channel's contrast sensitivity in the spatial domain (the paper's eq. 2): a sum of two
/// Gaussians a·√(π/b)·exp(−π²·r²/b), r in degrees.
struct Csf
{
    double a1, b1, a2, b2;
};

/// The paper's Table 1. Where a2 = 0, b2 is only there to avoid a division by zero.
constexpr Csf achromaticCsf{1.0, 0.0047, 0.0, 1e-5};
constexpr Csf redGreenCsf{1.0, 0.0053, 0.0, 1e-5};
constexpr Csf blueYellowCsf{34.1, 0.04, 13.5, 0.025};
/// The widest Gaussian of the three, which sets the one radius all three filters share.
constexpr double widestCsfB = 0.04;

/// exp(−π²·(i/ppd)²/b) for i in [−radius, radius]: one axis of a CSF Gaussian, unnormalised.
std::vector<double> csfGaussian(double b, double pixelsPerDegree, int radius)
{
    std::vector<double> weights;
    for (int i = -radius; i <= radius; ++i)
    {
        const double degrees = i / pixelsPerDegree;
        weights.push_back(std::exp(-pi * pi * degrees * degrees / b));
    }
    return weights;
}

/// Filters one YCxCz channel with its CSF over a (2·radius+1)² square, normalised to sum 1.
/// Each Gaussian is separable; a sum of two is filtered one Gaussian at a time and the two
/// results blended by the share of the 2D kernel's sum each Gaussian carries (its amplitude
/// times the square of its 1D sum), which is exactly the normalised 2D filter.
Plane filterCsf(const Plane& in, const Csf& csf, double pixelsPerDegree, int radius)
{
    struct Term
    {
        double a, b;
    };
    std::vector<std::pair<double, Kernel>> parts; // (share of the 2D sum, 1D kernel)
    double total = 0.0;
    for (const Term& term : {Term{csf.a1, csf.b1}, Term{csf.a2, csf.b2}})
    {
        if (term.a == 0.0)
        {
            continue;
        }
        const std::vector<double> g = csfGaussian(term.b, pixelsPerDegree, radius);
        const double s = sum(g);
        const double mass = term.a * std::sqrt(pi / term.b) * s * s;
        parts.emplace_back(mass, toKernel(scaled(g, 1.0 / s)));
        total += mass;
    }
    Plane out = emptyPlane(in.width, in.height);
    for (const auto& [mass, kernel] : parts)
    {
        const Plane part = filterColumns(filterRows(in, kernel), kernel);
        const float share = float(mass / total);
        for (std::size_t i = 0; i < out.values.size(); ++i)
        {
            out.values[i] += share * part.values[i];
        }
    }
    return out;
}

std::array<Plane, 3> toYcxcz(const RgbImage& image)
{
    std::array<Plane, 3> planes;
    for (Plane& plane : planes)
    {
        plane = emptyPlane(image.width, image.height);
    }
    const std::size_t count = static_cast<std::size_t>(image.width) * image.height;
    for (std::size_t p = 0; p < count; ++p)
    {
        const Vec3 ycxcz = xyzToYcxcz(multiply(rgbToXyz, linearRgb(image, p)));
        for (int c = 0; c < 3; ++c)
        {
            planes[c].values[p] = float(ycxcz[c]);
        }
    }
    return planes;
}

/// The image as the eye sees it at this distance: CSF-filtered, clamped back into the RGB
/// cube (the filter may leave it), in Hunt-adjusted CIELAB.
std::vector<Vec3> perceivedColors(const RgbImage& image, double pixelsPerDegree)
{
    const std::array<Plane, 3> ycxcz = toYcxcz(image);
    const int radius = detail::colorFilterRadius(pixelsPerDegree);
    const std::array<Plane, 3> filtered = {
        filterCsf(ycxcz[0], achromaticCsf, pixelsPerDegree, radius),
        filterCsf(ycxcz[1], redGreenCsf, pixelsPerDegree, radius),
        filterCsf(ycxcz[2], blueYellowCsf, pixelsPerDegree, radius),
    };
    std::vector<Vec3> lab(filtered[0].values.size());
    for (std::size_t p = 0; p < lab.size(); ++p)
    {
        Vec3 rgb = multiply(xyzToRgb(), ycxczToXyz({filtered[0].values[p], filtered[1].values[p],
                                                    filtered[2].values[p]}));
        for (double& c : rgb)
        {
            c = std::clamp(c, 0.0, 1.0);
        }
        lab[p] = linearRgbToHuntLab(rgb);
    }
    return lab;
}

// --- Feature pipeline -----------------------------------------------------------------------

/// The detectors' 1D factors. Each 2D detector is (derivative along one axis) × (Gaussian
/// along the other); the paper normalises the 2D kernel's positive weights to sum 1 and its
/// negative ones to −1, and since the sign depends only on the derivative factor that is the
/// derivative normalised the same way times the Gaussian normalised to sum 1.
struct FeatureKernels
{
    Kernel gaussian;
    Kernel edge;  // first derivative of the Gaussian
    Kernel point; // second derivative of the Gaussian
};

/// Positive weights scaled to sum 1, negative ones to sum −1.
std::vector<double> normaliseSigns(std::vector<double> weights)
{
    double positive = 0.0, negative = 0.0;
    for (double w : weights)
    {
        (w > 0.0 ? positive : negative) += std::abs(w);
    }
    for (double& w : weights)
    {
        if (w > 0.0)
        {
            w /= positive;
        }
        else if (w < 0.0)
        {
            w /= negative;
        }
    }
    return weights;
}

FeatureKernels featureKernels(double pixelsPerDegree)
{
    // Standard deviation: half the 0.082° peak-to-trough width of the eye's edge detector.
    const double sd = 0.5 * 0.082 * pixelsPerDegree;
    const int radius = detail::featureFilterRadius(pixelsPerDegree);
    std::vector<double> gaussian, edge, point;
    for (int i = -radius; i <= radius; ++i)
    {
        const double g = std::exp(-double(i) * i / (2.0 * sd * sd));
        gaussian.push_back(g);
        edge.push_back(-i * g);
        point.push_back((double(i) * i / (sd * sd) - 1.0) * g);
    }
    return {toKernel(scaled(gaussian, 1.0 / sum(gaussian))), toKernel(normaliseSigns(edge)),
            toKernel(normaliseSigns(point))};
}

/// Luminance relative to white, 0–1: YCxCz's Y normalised as (Y + 16)/116, which is just Y.
Plane luminance(const RgbImage& image)
{
    Plane plane = emptyPlane(image.width, image.height);
    for (std::size_t p = 0; p < plane.values.size(); ++p)
    {
        plane.values[p] = float(multiply(rgbToXyz, linearRgb(image, p))[1] / whitePoint()[1]);
    }
    return plane;
}

std::vector<float> magnitudes(const Plane& x, const Plane& y)
{
    std::vector<float> result(x.values.size());
    for (std::size_t i = 0; i < result.size(); ++i)
    {
        result[i] = std::hypot(x.values[i], y.values[i]);
    }
    return result;
}

/// Edge and point strength per pixel: the length of the detector's (x, y) response.
struct Features
{
    std::vector<float> edges;
    std::vector<float> points;
};

Features detectFeatures(const RgbImage& image, const FeatureKernels& kernels)
{
    const Plane y = luminance(image);
    const Plane smoothedAlongX = filterRows(y, kernels.gaussian);
    const Plane edgesY = filterColumns(smoothedAlongX, kernels.edge);
    const Plane pointsY = filterColumns(smoothedAlongX, kernels.point);
    const Plane edgesX = filterColumns(filterRows(y, kernels.edge), kernels.gaussian);
    const Plane pointsX = filterColumns(filterRows(y, kernels.point), kernels.gaussian);
    return {magnitudes(edgesX, edgesY), magnitudes(pointsX, pointsY)};
}

// --- Heat map -------------------------------------------------------------------------------

/// Magma (matplotlib's, CC0) at 0, 1/8, ..., 1: entries 0, 32, 64, 96, 128, 159, 191, 223
/// and 255 of its 256-entry table, interpolated linearly in between.
constexpr std::array<std::array<float, 3>, 9> magmaSamples = {{
    {0.001462f, 0.000466f, 0.013866f},
    {0.113094f, 0.065492f, 0.276784f},
    {0.316654f, 0.071690f, 0.485380f},
    {0.512831f, 0.148179f, 0.507648f},
    {0.716387f, 0.214982f, 0.475290f},
    {0.899552f, 0.314616f, 0.391037f},
    {0.985693f, 0.528148f, 0.379371f},
    {0.997019f, 0.762398f, 0.528821f},
    {0.987053f, 0.991438f, 0.749504f},
}};

std::array<std::uint8_t, 3> magma(float value)
{
    const float t = std::clamp(value, 0.0f, 1.0f) * float(magmaSamples.size() - 1);
    const std::size_t lower = std::min(std::size_t(t), magmaSamples.size() - 2);
    const float f = t - float(lower);
    std::array<std::uint8_t, 3> rgb{};
    for (int c = 0; c < 3; ++c)
    {
        const float v = magmaSamples[lower][c] * (1.0f - f) + magmaSamples[lower + 1][c] * f;
        rgb[c] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    }
    return rgb;
}

} // namespace

namespace detail
{

double maxColorDifference()
{
    static const double cmax = std::pow(
        hyab(linearRgbToHuntLab({0.0, 1.0, 0.0}), linearRgbToHuntLab({0.0, 0.0, 1.0})), qc);
    return cmax;
}

double remapColorError(double poweredHyab)
{
    const double cmax = maxColorDifference();
    const double knee = pc * cmax;
    return poweredHyab < knee ? pt * poweredHyab / knee
                              : pt + (poweredHyab - knee) / (cmax - knee) * (1.0 - pt);
}

int colorFilterRadius(double pixelsPerDegree)
{
    // A Gaussian exp(−π²r²/b) has standard deviation √(b/2π²) degrees.
    return int(std::ceil(3.0 * std::sqrt(widestCsfB / (2.0 * pi * pi)) * pixelsPerDegree));
}

int featureFilterRadius(double pixelsPerDegree)
{
    return int(std::ceil(3.0 * 0.5 * 0.082 * pixelsPerDegree));
}

std::vector<float> colorDifference(const RgbImage& reference, const RgbImage& test,
                                   const FlipOptions& options)
{
    requireSameSize(reference, test);
    requireValidOptions(options);
    const std::vector<Vec3> a = perceivedColors(reference, options.pixelsPerDegree);
    const std::vector<Vec3> b = perceivedColors(test, options.pixelsPerDegree);
    std::vector<float> error(a.size());
    for (std::size_t p = 0; p < error.size(); ++p)
    {
        error[p] = float(remapColorError(std::pow(hyab(a[p], b[p]), qc)));
    }
    return error;
}

std::vector<float> featureDifference(const RgbImage& reference, const RgbImage& test,
                                     const FlipOptions& options)
{
    requireSameSize(reference, test);
    requireValidOptions(options);
    const FeatureKernels kernels = featureKernels(options.pixelsPerDegree);
    const Features a = detectFeatures(reference, kernels);
    const Features b = detectFeatures(test, kernels);
    std::vector<float> error(a.edges.size());
    for (std::size_t p = 0; p < error.size(); ++p)
    {
        const double difference =
            std::max(std::abs(a.edges[p] - b.edges[p]), std::abs(a.points[p] - b.points[p]));
        error[p] = float(std::pow(difference / std::sqrt(2.0), qf));
    }
    return error;
}

} // namespace detail

FlipResult computeFlip(const RgbImage& reference, const RgbImage& test, const FlipOptions& options)
{
    requireSameSize(reference, test);
    requireValidOptions(options);
    FlipResult result;
    result.width = reference.width;
    result.height = reference.height;
    const std::vector<float> color = detail::colorDifference(reference, test, options);
    const std::vector<float> features = detail::featureDifference(reference, test, options);
    result.error.resize(color.size());
    double total = 0.0;
    for (std::size_t p = 0; p < color.size(); ++p)
    {
        // Features sharpen the colour error: the larger ΔE_f, the closer ΔE_c^(1 − ΔE_f) is
        // to 1.
        result.error[p] = float(std::pow(double(color[p]), 1.0 - double(features[p])));
        total += result.error[p];
        result.max = std::max(result.max, double(result.error[p]));
    }
    result.mean = color.empty() ? 0.0 : total / double(color.size());
    return result;
}

RgbImage flipHeatMap(const FlipResult& result)
{
    RgbImage image{result.width, result.height, std::vector<std::uint8_t>(result.error.size() * 3)};
    for (std::size_t p = 0; p < result.error.size(); ++p)
    {
        const std::array<std::uint8_t, 3> rgb = magma(result.error[p]);
        std::copy(rgb.begin(), rgb.end(), image.pixels.begin() + std::ptrdiff_t(p * 3));
    }
    return image;
}

} // namespace osgPov::compare
