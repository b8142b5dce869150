// SPDX-License-Identifier: MIT
#pragma once

#include "ImageMetrics.h"

#include <vector>

namespace osgPov::compare
{

/// How the images are looked at: FLIP's filters are sized in degrees of visual angle, so
/// the same pair of images gives a different error seen from nearer or farther away.
struct FlipOptions
{
    /// Pixels per degree of visual angle. The paper's default: a 0.7 m wide monitor of 3840
    /// pixels seen from 0.7 m, 3840·π/180 ≈ 67.02.
    double pixelsPerDegree = 3840.0 * 3.14159265358979323846 / 180.0;
};

/// LDR-FLIP error map: 0 where the images cannot be told apart when flipped between, 1 at
/// the largest difference.
struct FlipResult
{
    int width = 0;
    int height = 0;
    /// Per pixel, 0–1, in the images' row order.
    std::vector<float> error;
    /// Mean of `error` (0 for an empty image): the one number FLIP reports for a pair.
    double mean = 0.0;
    double max = 0.0;
};

/// LDR-FLIP (Andersson et al., "FLIP: A Difference Evaluator for Alternating Images", HPG
/// 2020) of two sRGB-encoded images. Sizes must match (throws std::invalid_argument); so
/// must pixelsPerDegree be positive.
FlipResult computeFlip(const RgbImage& reference, const RgbImage& test,
                       const FlipOptions& options = {});

/// The error drawn with the magma colour map (black–purple–orange–pale yellow), the map
/// FLIP's own tool uses, so a report gallery reads the same way: 0 is near black, 1 pale
/// yellow. Same size as the result.
RgbImage flipHeatMap(const FlipResult& result);

/// The two halves of FLIP and their constants, exposed for the tests.
namespace detail
{

/// Exponent on the HyAB colour distance.
constexpr double qc = 0.7;
/// Exponent on the feature difference.
constexpr double qf = 0.5;
/// Share of cmax below which colour errors are spread over [0, pt] ...
constexpr double pc = 0.4;
/// ... and above which over (pt, 1].
constexpr double pt = 0.95;

/// cmax: the HyAB distance (raised to qc) between Hunt-adjusted pure green and pure blue,
/// the largest colour difference the remap expects.
double maxColorDifference();

/// Maps a HyAB distance already raised to qc onto [0, 1]: linear to pt at pc·cmax, then
/// linear to 1 at cmax (more, beyond it).
double remapColorError(double poweredHyab);

/// Radius in pixels of the colour (contrast-sensitivity) filters: 3 standard deviations of
/// the widest of their Gaussians.
int colorFilterRadius(double pixelsPerDegree);

/// Radius in pixels of the edge and point detectors: 3 standard deviations.
int featureFilterRadius(double pixelsPerDegree);

/// ΔE_c per pixel: the colour pipeline alone, 0–1.
std::vector<float> colorDifference(const RgbImage& reference, const RgbImage& test,
                                   const FlipOptions& options = {});

/// ΔE_f per pixel: the feature (edge and point) pipeline alone, 0–1.
std::vector<float> featureDifference(const RgbImage& reference, const RgbImage& test,
                                     const FlipOptions& options = {});

} // namespace detail

} // namespace osgPov::compare
