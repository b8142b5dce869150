// SPDX-License-Identifier: MIT
#pragma once
// What the passes of reflected rays share (PlanarMirror, CubeMirror, RadiosityGather): their
// cameras' name, the cull callback that keeps nodes out of them, and the one that renders once.

#include <osg/Camera>
#include <osg/NodeCallback>
#include <osg/Texture>
#include <osgUtil/CullVisitor>

#include <algorithm>
#include <vector>

namespace osgPovMaterial
{

/// A reflection pass's target: half floats (working values, unclipped), linear, clamped.
inline void setReflectionTarget(osg::Texture& texture)
{
    texture.setInternalFormat(GL_RGBA16F_ARB);
    texture.setSourceFormat(GL_RGBA);
    texture.setSourceType(GL_FLOAT);
    texture.setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR);
    texture.setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
    texture.setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
    texture.setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
    texture.setWrap(osg::Texture::WRAP_R, osg::Texture::CLAMP_TO_EDGE);
}

/// Culls its node's children in the first frame only: the passes of a static scene render once
/// and their textures are kept.
class FirstFrameOnly : public osg::NodeCallback
{
public:
    void operator()(osg::Node* node, osg::NodeVisitor* nv) override
    {
        if (!_done)
        {
            _done = true;
            traverse(node, nv);
        }
    }

private:
    bool _done = false;
};

/// Every reflection pass's camera has this name: `no_reflection` objects skip them all.
constexpr const char* mirrorPassName = "osgPovMaterial mirror pass";

/// Skips its node while a reflection pass is culled: one of `only`, or any when it is empty.
class HiddenInMirrorsCallback : public osg::NodeCallback
{
public:
    explicit HiddenInMirrorsCallback(std::vector<const osg::Camera*> only = {})
        : _only(std::move(only))
    {
    }

    void operator()(osg::Node* node, osg::NodeVisitor* nv) override
    {
        auto* cv = dynamic_cast<osgUtil::CullVisitor*>(nv);
        const osg::Camera* camera = cv ? cv->getCurrentCamera() : nullptr;
        const bool hidden = camera && (_only.empty() ? camera->getName() == mirrorPassName
                                                     : std::find(_only.begin(), _only.end(),
                                                                 camera) != _only.end());
        if (!hidden)
        {
            traverse(node, nv);
        }
    }

private:
    // The passes' cameras outlive the scene's nodes' use of them.
    std::vector<const osg::Camera*> _only;
};

/// Skips its node while a pass that culls with a bit of `viewMask` is culled, unless that pass
/// is a reflection pass.
class ShownOnlyInMirrorsCallback : public osg::NodeCallback
{
public:
    explicit ShownOnlyInMirrorsCallback(osg::Node::NodeMask viewMask) : _viewMask(viewMask) {}

    void operator()(osg::Node* node, osg::NodeVisitor* nv) override
    {
        auto* cv = dynamic_cast<osgUtil::CullVisitor*>(nv);
        const osg::Camera* camera = cv ? cv->getCurrentCamera() : nullptr;
        const bool viewed = cv && (cv->getTraversalMask() & _viewMask) != 0;
        if (!viewed || (camera && camera->getName() == mirrorPassName))
        {
            traverse(node, nv);
        }
    }

private:
    osg::Node::NodeMask _viewMask;
};

} // namespace osgPovMaterial
