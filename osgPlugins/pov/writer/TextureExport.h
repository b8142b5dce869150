// SPDX-License-Identifier: MIT
#pragma once
// Materials as POV-Ray textures: the node kit's parameters exactly (what the reader built
// exports back to the pigment, normal and finish it was read from), OSG's fixed-function
// material and texture state by the rule in docs/writer.md.

#include <osgPovMaterial/MaterialParams>

#include <osg/Image>
#include <osg/Vec4>

#include <functional>
#include <optional>

#include <string>
#include <vector>

namespace osg
{
class Material;
class StateSet;
class Texture;
} // namespace osg

namespace osgPov::writer
{

/// Collects what the writer could not say in SDL, once per kind.
class ExportWarnings
{
public:
    void add(const std::string& what);
    const std::vector<std::string>& all() const { return _all; }

private:
    std::vector<std::string> _all;
};

/// What writing textures needs besides their parameters.
struct ExportContext
{
    ExportWarnings warnings;
    /// Saves an image map's picture (RGBA, 16 bits, working values) beside the scene and gives
    /// the file name to write; empty (or returning "") where none can be saved.
    std::function<std::string(const osg::Image&)> saveImage;
    /// The gamma that turns those working values back into linear ones (the scene's working
    /// gamma), so that POV-Ray reads the picture as the reader decoded it.
    std::string imageGamma = "1"; ///< a number, or "srgb"
    /// The `number_of_waves` of the ripples and waves written (0: none written yet), which the
    /// scene's global_settings then say.
    int waveCount = 0;
    /// The `irid_wavelength` of the films written (none: no irid written yet), which the
    /// scene's global_settings then say.
    std::optional<osg::Vec3> iridWavelength;
};

/// `pigment { … }` of a pattern (or of the solid colour when it has none).
std::string pigmentText(const osg::Vec3& rgb, float filter, float transmit,
                        const osgPovMaterial::PatternParams& pattern, ExportContext& context);
/// `texture { pigment {…} normal {…} finish {…} }` of one layer.
std::string textureText(const osgPovMaterial::MaterialParams& m, ExportContext& context);
/// `texture { PATTERN texture_map { [value TEXTURE] … } matrix }` of a texture map whose
/// pattern is `map` read through `geometryToMap` (a list pattern: `PATTERN TEXTURE, …`).
/// `entries` hold each entry's value and texture text, written in the map's space.
std::string textureMapText(const osgPovMaterial::PatternParams& map,
                           const osg::Matrixf& geometryToMap,
                           const std::vector<std::pair<float, std::string>>& entries);
/// `average texture_map { [weight TEXTURE] … }`.
std::string averageTextureText(const std::vector<std::pair<float, std::string>>& entries);
/// The material with its patterns moved from the geometry's space into the space that
/// `toGeometry` maps to the geometry (where POV-Ray reads a texture map's entries).
osgPovMaterial::MaterialParams inSpaceOf(const osgPovMaterial::MaterialParams& m,
                                         const osg::Matrixf& toGeometry);

/// `interior { … }` where the material refracts, fades or reflects by fresnel; "" otherwise.
std::string interiorText(const osgPovMaterial::MaterialParams& m);

/// OSG's fixed-function state, as the writer maps it: the colour of a surface (the vertex
/// colour where the material follows it), its finish and, with `imageFile`, an image map.
struct FixedFunctionState
{
    const osg::Material* material = nullptr;
    /// The image file the texture on unit 0 shows ("" for none), and its POV-Ray file type.
    std::string imageFile;
    std::string imageType;
    bool imageNearest = false; ///< the texture magnifies without filtering
    bool lighting = true;
    bool blending = false;
};

/// The state that reaches a drawable through its StateSets, top to bottom.
FixedFunctionState fixedFunctionStateOf(const std::vector<const osg::StateSet*>& path);
/// Whether per-vertex colours colour the surface (OSG's default colour material follows
/// the vertex colour for ambient and diffuse).
bool followsVertexColour(const FixedFunctionState& state);
/// The texture of a fixed-function surface of colour `rgba` (display values, as OSG shades).
std::string fixedFunctionTextureText(const FixedFunctionState& state, const osg::Vec4& rgba,
                                     const osg::Vec3& sceneAmbient, bool uvMapped);

} // namespace osgPov::writer
