// SPDX-License-Identifier: MIT
#include "OutputEncoding.h"

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

namespace
{
double srgbEncode(double x)
{
    return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

/// POV-Ray replaces a power law within 1 % of linear by the neutral curve
/// (PowerLawGammaCurve::IsNeutral on the encoding gamma 1/G, colourspace.cpp).
bool isNeutralGamma(double decodingGamma)
{
    return std::abs(1.0 - 1.0 / decodingGamma) <= 0.01;
}
} // namespace

double OutputEncoding::powerBeforeSrgb() const
{
    return isNeutralGamma(workingGamma) ? 1.0 : workingGamma;
}

double OutputEncoding::encode(double v) const
{
    if (!std::isfinite(v))
    {
        return v > 0.0 ? 1.0 : 0.0; // NaN and -inf clip to black, +inf to white
    }
    double out = v;
    if (gammaHandling && !workingIsSrgb)
    {
        const double power = powerBeforeSrgb();
        const double linear = power == 1.0 ? v : std::pow(std::max(v, 0.0), power);
        out = srgbEncode(std::max(linear, 0.0));
    }
    return std::clamp(out, 0.0, 1.0);
}

int OutputEncoding::encode8(double v) const
{
    return static_cast<int>(std::floor(255.0 * encode(v) + 0.5));
}

OutputEncoding outputEncodingFor(const Scene& scene)
{
    OutputEncoding e;
    const bool v37 = scene.version.value >= 370;
    e.legacyTransparency = !v37;
    if (scene.globals.assumedGamma)
    {
        e.gammaHandling = true;
        e.workingGamma = *scene.globals.assumedGamma;
        e.workingIsSrgb = scene.globals.assumedGammaIsSrgb;
    }
    else
    {
        // 3.7 implies assumed_gamma 1.0; older scenes get no gamma handling at all.
        e.gammaHandling = v37;
        e.workingGamma = 1.0;
    }
    return e;
}

} // namespace osgPov::scene
