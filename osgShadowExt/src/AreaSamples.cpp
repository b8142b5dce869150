// SPDX-License-Identifier: MIT
#include <osgShadowExt/ShadowLight>

#include <algorithm>
#include <cmath>

namespace osgShadowExt
{

namespace
{

/// POV-Ray averages an area light hierarchically: a range of more than two samples splits at
/// its middle into [lo, floor(m)] and [ceil(m), hi], each half worth half; a range of one or two
/// samples is the mean of its ends. Weights of the two axes multiply (pov-model.md §4.7).
void addWeights(int lo, int hi, double weight, std::vector<double>& out)
{
    if (hi - lo > 1)
    {
        const double m = 0.5 * (lo + hi);
        addWeights(lo, static_cast<int>(std::floor(m)), 0.5 * weight, out);
        addWeights(static_cast<int>(std::ceil(m)), hi, 0.5 * weight, out);
        return;
    }
    out[static_cast<std::size_t>(lo)] += 0.5 * weight;
    out[static_cast<std::size_t>(hi)] += 0.5 * weight;
}

double gridCoordinate(int i, int n)
{
    return n > 1 ? double(i) / double(n - 1) - 0.5 : 0.0;
}

} // namespace

std::vector<double> areaLightWeights(int n)
{
    std::vector<double> weights(static_cast<std::size_t>(std::max(n, 1)), 0.0);
    addWeights(0, std::max(n, 1) - 1, 1.0, weights);
    return weights;
}

std::vector<osg::Vec4d> areaLightSamples(const osg::Vec3d& axis1, const osg::Vec3d& axis2,
                                         int size1, int size2, bool circular)
{
    size1 = std::max(size1, 1);
    size2 = std::max(size2, 1);
    const std::vector<double> w1 = areaLightWeights(size1);
    const std::vector<double> w2 = areaLightWeights(size2);
    std::vector<osg::Vec4d> samples;
    samples.reserve(static_cast<std::size_t>(size1) * static_cast<std::size_t>(size2));
    for (int v = 0; v < size2; ++v)
    {
        for (int u = 0; u < size1; ++u)
        {
            double a = gridCoordinate(u, size1);
            double b = gridCoordinate(v, size2);
            if (circular && size1 > 1 && size2 > 1)
            {
                // POV-Ray nudges the grid off the centre before mapping squares onto circles.
                a += 0.001;
                b += 0.001;
                const double scale = std::max(std::abs(a), std::abs(b)) / std::hypot(a, b);
                a *= scale;
                b *= scale;
            }
            const osg::Vec3d offset = axis1 * a + axis2 * b;
            samples.emplace_back(offset.x(), offset.y(), offset.z(),
                                 w1[static_cast<std::size_t>(u)] * w2[static_cast<std::size_t>(v)]);
        }
    }
    return samples;
}

void orientedAxes(const osg::Vec3d& toward, double length, osg::Vec3d& axis1, osg::Vec3d& axis2)
{
    osg::Vec3d l = toward;
    l.normalize();
    const osg::Vec3d z =
        std::abs(std::abs(l.z()) - 1.0) < 0.01 ? osg::Vec3d(0, 1, 0) : osg::Vec3d(0, 0, 1);
    axis1 = l ^ z;
    axis1.normalize();
    axis2 = l ^ axis1;
    axis2.normalize();
    axis1 *= length;
    axis2 *= length;
}

void shadowGrid(const ShadowLight& light, unsigned maxSamples, int& size1, int& size2)
{
    size1 = std::max(light.size1, 1);
    size2 = std::max(light.size2, 1);
    maxSamples = std::max(maxSamples, 1u);
    // Shrink the longer side first, keeping the grid's aspect as far as whole numbers allow.
    while (static_cast<unsigned>(size1) * static_cast<unsigned>(size2) > maxSamples)
    {
        if (size1 >= size2 && size1 > 1)
        {
            --size1;
        }
        else if (size2 > 1)
        {
            --size2;
        }
    }
}

std::vector<osg::Vec4d> shadowSamples(const ShadowLight& light, unsigned maxSamples)
{
    int n1 = 1;
    int n2 = 1;
    shadowGrid(light, maxSamples, n1, n2);
    return areaLightSamples(light.axis1, light.axis2, n1, n2, light.circular);
}

} // namespace osgShadowExt
