// SPDX-License-Identifier: MIT
#pragma once

// `image_map { png "file" map_type N once interpolate N filter all F transmit all F }`: a
// picture laid on pattern space as POV-Ray 3.7 lays it (its planar, spherical, cylindrical and
// torus mappings, its pixel lookup and bilinear interpolation).

#include "Color.h"
#include "RasterImage.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace osgPov::scene
{

struct ImageMap
{
    enum class Mapping
    {
        Planar = 0,      ///< x, y of the unit square (the image's top at y = 1), along z
        Spherical = 1,   ///< longitude from +x towards +z, latitude; the unit sphere
        Cylindrical = 2, ///< the angle around y, y from 0 to 1
        Torus = 5,       ///< the angles around y and around the ring of radius 1
    };
    /// The picture; null when it cannot be drawn (`problem` says why).
    std::shared_ptr<const RasterImage> image;
    std::string problem;
    Mapping mapping = Mapping::Planar;
    bool once = false;
    /// 0 none, 2 bilinear, 3 bicubic, 4 normalised distance (POV-Ray's numbers).
    int interpolate = 0;
    /// `filter all F`, `transmit all F`: added to every pixel of a picture without a palette.
    double filterAll = 0.0;
    double transmitAll = 0.0;
    /// A palette picture's filter and transmit per entry (`filter N, F`, `transmit N, F`;
    /// `filter all` and `transmit all` set every entry), in the order written. An entry left
    /// unset has filter 0 and the file's transmit (1 − alpha). Checked with povray renders.
    struct PaletteEntry
    {
        std::optional<double> filter;
        std::optional<double> transmit;
        bool operator==(const PaletteEntry& o) const
        {
            return filter == o.filter && transmit == o.transmit;
        }
    };
    std::vector<PaletteEntry> palette;
    /// `use_index`: a palette bump_map's heights are its indices, not its colours' grey (the
    /// default, checked with povray).
    bool useIndex = false;

    /// The pixel coordinates (column, row from the top, in pixels) at pattern-space point p,
    /// or none off the image (`once`, or where the mapping has no point).
    std::optional<glm::dvec2> pixelAt(const glm::dvec3& p) const;
    /// The colour at pattern-space point p; off the image clear (white, transmit 1).
    Color colorAt(const glm::dvec3& p) const;
    /// Pixel `pixel`'s (row · width + column) own filter and transmit, before the `all` sums.
    glm::dvec2 pixelFilterTransmit(std::size_t pixel) const;
    /// Whether some palette entry has a filter.
    bool filtersEntries() const;
    /// Whether some point shows through (alpha, filter or transmit, `once`).
    bool seeThrough() const;

    bool operator==(const ImageMap& o) const
    {
        return image == o.image && problem == o.problem && mapping == o.mapping && once == o.once &&
               interpolate == o.interpolate && filterAll == o.filterAll &&
               transmitAll == o.transmitAll && palette == o.palette && useIndex == o.useIndex;
    }
};

/// The weights of the pixels at (i, j), (i − 1, j), (i, j − 1), (i − 1, j − 1) for a point
/// (p, q) past pixel centre (i − 1, j − 1) + 0.5 … : bilinear, or POV-Ray's normalised distance
/// (each the inverse of its squared distance, summing to 1).
glm::dvec4 cornerWeights(double p, double q, bool normalisedDistance);

} // namespace osgPov::scene
