// SPDX-License-Identifier: MIT
#pragma once
// Lights as POV-Ray light_sources: the node kit's exactly (with the area grid the shadow
// technique keeps), OSG's fixed-function lights by the rule in docs/writer.md.

#include <osgPovMaterial/LightParams>
#include <osgShadowExt/ShadowLight>

#include <osg/Light>
#include <osg/Matrixd>

#include <string>

namespace osgPov::writer
{

/// `light_source { … }` of one of the node kit's lights; `area` (may be null) adds its grid.
std::string lightText(const osgPovMaterial::LightParams& light,
                      const osgShadowExt::ShadowLight* area);

/// `light_source { … }` of an osg::Light whose position `toPov` takes to POV-Ray's world
/// (the light's own transforms and the coordinate mapping). A directional light (w = 0) is
/// parallel, placed `reach` from `centre` on its side.
std::string fixedFunctionLightText(const osg::Light& light, const osg::Matrixd& toPov,
                                   const osg::Vec3d& centre, double reach);

} // namespace osgPov::writer
