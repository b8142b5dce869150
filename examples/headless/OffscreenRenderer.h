// SPDX-License-Identifier: MIT
#pragma once

#include "HeadlessContext.h"

#include <osg/Image>
#include <osg/Matrixd>
#include <osg/Node>
#include <osg/ref_ptr>

#include <functional>
#include <string>
#include <vector>

namespace osgPov::headless
{

/// What to draw and how.
struct RenderRequest
{
    osg::ref_ptr<osg::Node> scene;
    osg::Matrixd view;
    osg::Matrixd projection;
    int width = 320;
    int height = 240;
    /// Frames timed after the first; the first frame (program compilation) is timed apart.
    int frames = 10;
    Backend backend = Backend::OSMesa;
    /// Also draw into a 32-bit float RGBA target and read it back (RenderOutput::floatImage):
    /// values outside [0, 1], Inf and NaN survive there.
    bool floatTarget = false;
};

/// The image and the timings of one render.
struct RenderOutput
{
    osg::ref_ptr<osg::Image> image;      ///< RGB, 8 bits, GL order (bottom row first)
    osg::ref_ptr<osg::Image> floatImage; ///< RGBA floats, with RenderRequest::floatTarget
    double firstFrameMs = 0.0;           ///< the first frame alone, compile and upload included
    double medianFrameMs = 0.0; ///< median of `frames` later frames, each ending in glFinish
    std::vector<double> frameMs;
    std::string error; ///< set (and image null) when no context could be made
};

/// Renders `request.scene` with the exact camera matrices into an off-screen context.
/// `afterFirstFrame` runs once the first frame is finished (to stamp cold-start times).
RenderOutput renderOffscreen(const RenderRequest& request,
                             const std::function<void()>& afterFirstFrame = {});

} // namespace osgPov::headless
