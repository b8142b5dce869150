// SPDX-License-Identifier: MIT
#pragma once
// An OSG graph as POV-Ray SDL: a graph the reader built keeps POV-Ray's coordinates, its
// camera, lights, materials and sky exactly; a stock (right-handed, Z-up) graph is mapped to
// POV-Ray's left-handed, Y-up world so that it looks the same (docs/writer.md).

#include "WriteOptions.h"

#include <osg/Image>
#include <osg/Node>

#include <string>
#include <utility>
#include <vector>

namespace osgPov::writer
{

struct SceneText
{
    /// The scene file: version, global settings, camera, lights, background, sky, fog and,
    /// unless split, the objects.
    std::string main;
    /// With WriteOptions::split: the objects, which `main` includes.
    std::string geometry;
    /// Image files the scene names that should be copied beside it (copy_images): from, to.
    std::vector<std::pair<std::string, std::string>> imageCopies;
    /// Pictures of image maps to save beside the scene, under these names.
    std::vector<std::pair<std::string, osg::ref_ptr<osg::Image>>> images;
    /// What could not be said in SDL, once per kind.
    std::vector<std::string> warnings;
};

/// `geometryInclude` is the file name `main` includes when split; image maps' pictures are
/// named `imageBase`_imageN.png (none are saved when it is empty: a stream has no folder).
SceneText exportScene(const osg::Node& root, const WriteOptions& options,
                      const std::string& geometryInclude, const std::string& imageBase = {});

} // namespace osgPov::writer
