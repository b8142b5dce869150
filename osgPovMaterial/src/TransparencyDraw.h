// SPDX-License-Identifier: MIT
#pragma once

#include <osg/Drawable>
#include <osg/buffered_value>
#include <osg/ref_ptr>

namespace osgPovMaterial
{

/// A rectangle of window pixels.
struct WindowRect
{
    int x, y, width, height;
};

/// The window pixels the drawable's bound covers in the current viewport, a pixel of margin
/// each side (the whole viewport where the bound reaches behind the eye or has no size).
WindowRect screenRect(const osg::State& state, const osg::Drawable& drawable);

/// The framebuffer's copy that see-through surfaces read what lies behind them from: one
/// rectangle texture per graphics context, grown to the largest viewport drawn into. With
/// `depth` the depth buffer's copy instead (media cut their rays where the surfaces lie).
class BehindCopy : public osg::Referenced
{
public:
    explicit BehindCopy(unsigned unit, bool depth = false) : _unit(unit), _depth(depth) {}
    /// Copies the framebuffer's pixels in the window rectangle into the texture at the same
    /// place, and leaves the texture bound on its unit.
    void copy(osg::State& state, int x, int y, int width, int height) const;

private:
    struct PerContext
    {
        unsigned texture = 0;
        int width = 0;
        int height = 0;
    };
    unsigned _unit;
    bool _depth;
    mutable osg::buffered_object<PerContext> _contexts;
};

/// The draw of a surface that composites over what was drawn before it (POV_TRANSPARENT):
/// it copies the framebuffer under the drawable's screen bound, then draws. With
/// `facingPasses` it draws twice, each time after a fresh copy: first the sides of the surface
/// that face away from the ray, then those that face it, so that a transparent solid shows its
/// far side through its near one, as POV-Ray's continued ray meets them. Other passes (shadow
/// maps), whose programs read no copy, draw as usual.
class TransparencyDraw : public osg::Drawable::DrawCallback
{
public:
    TransparencyDraw(BehindCopy* copy, bool facingPasses) : _copy(copy), _facingPasses(facingPasses)
    {
    }
    void drawImplementation(osg::RenderInfo& renderInfo,
                            const osg::Drawable* drawable) const override;

private:
    osg::ref_ptr<BehindCopy> _copy;
    bool _facingPasses;
};

} // namespace osgPovMaterial
