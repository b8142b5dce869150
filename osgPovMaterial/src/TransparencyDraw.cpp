// SPDX-License-Identifier: MIT
#include "TransparencyDraw.h"

#include <osg/GLExtensions>
#include <osg/Program>
#include <osg/State>
#include <osg/Texture>
#include <osg/Uniform>
#include <osg/Viewport>

#include <algorithm>
#include <cmath>

namespace osgPovMaterial
{

WindowRect screenRect(const osg::State& state, const osg::Drawable& drawable)
{
    const osg::Viewport* vp = state.getCurrentViewport();
    const WindowRect all{int(vp->x()), int(vp->y()), int(vp->width()), int(vp->height())};
    const osg::BoundingBox& box = drawable.getBoundingBox();
    // Geometry that reaches infinity (a plane's vertices at w = 0) has no finite bound: its
    // box holds directions, not places.
    if (!box.valid() || !drawable.getCullingActive())
    {
        return all;
    }
    const osg::Matrix mvp = state.getModelViewMatrix() * state.getProjectionMatrix();
    double x0 = 1.0, y0 = 1.0, x1 = -1.0, y1 = -1.0;
    for (unsigned i = 0; i < 8; ++i)
    {
        const osg::Vec4d clip = osg::Vec4d(osg::Vec3d(box.corner(i)), 1.0) * mvp;
        if (!(clip.w() > 1e-9 * (std::abs(clip.x()) + std::abs(clip.y()) + std::abs(clip.z()))))
        {
            return all;
        }
        x0 = std::min(x0, clip.x() / clip.w());
        x1 = std::max(x1, clip.x() / clip.w());
        y0 = std::min(y0, clip.y() / clip.w());
        y1 = std::max(y1, clip.y() / clip.w());
    }
    // A pixel of margin each side for the rasterizer's rounding.
    const auto window = [](double ndc, double origin, double size)
    { return origin + (std::clamp(ndc, -1.0, 1.0) * 0.5 + 0.5) * size; };
    const int left = int(std::floor(window(x0, vp->x(), vp->width()))) - 1;
    const int right = int(std::ceil(window(x1, vp->x(), vp->width()))) + 1;
    const int bottom = int(std::floor(window(y0, vp->y(), vp->height()))) - 1;
    const int top = int(std::ceil(window(y1, vp->y(), vp->height()))) + 1;
    const int cx0 = std::max(left, all.x), cy0 = std::max(bottom, all.y);
    const int cx1 = std::min(right, all.x + all.width), cy1 = std::min(top, all.y + all.height);
    return {cx0, cy0, std::max(0, cx1 - cx0), std::max(0, cy1 - cy0)};
}

void BehindCopy::copy(osg::State& state, int x, int y, int width, int height) const
{
    PerContext& pc = _contexts[state.getContextID()];
    state.setActiveTextureUnit(_unit);
    if (pc.texture == 0)
    {
        glGenTextures(1, &pc.texture);
    }
    glBindTexture(GL_TEXTURE_RECTANGLE, pc.texture);
    const osg::Viewport* vp = state.getCurrentViewport();
    const int needWidth = int(vp->x() + vp->width());
    const int needHeight = int(vp->y() + vp->height());
    if (needWidth > pc.width || needHeight > pc.height)
    {
        pc.width = std::max(pc.width, needWidth);
        pc.height = std::max(pc.height, needHeight);
        // Half floats keep the mirror pass's and the float target's unclipped values.
        if (_depth)
        {
            glTexImage2D(GL_TEXTURE_RECTANGLE, 0, GL_DEPTH_COMPONENT24, pc.width, pc.height, 0,
                         GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
        }
        else
        {
            glTexImage2D(GL_TEXTURE_RECTANGLE, 0, GL_RGBA16F_ARB, pc.width, pc.height, 0, GL_RGBA,
                         GL_FLOAT, nullptr);
        }
        glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    if (width > 0 && height > 0)
    {
        glCopyTexSubImage2D(GL_TEXTURE_RECTANGLE, 0, x, y, x, y, width, height);
    }
}

void TransparencyDraw::drawImplementation(osg::RenderInfo& renderInfo,
                                          const osg::Drawable* drawable) const
{
    osg::State& state = *renderInfo.getState();
    static const unsigned behindName = osg::Uniform::getNameID("povBehindMap");
    static const unsigned facingName = osg::Uniform::getNameID("povFacing");
    const osg::Program::PerContextProgram* program = state.getLastAppliedProgramObject();
    if (!program || program->getUniformLocation(behindName) < 0)
    {
        drawable->drawImplementation(renderInfo); // a shadow map's pass
        return;
    }
    const WindowRect rect = screenRect(state, *drawable);
    if (rect.width <= 0 || rect.height <= 0)
    {
        return; // off screen
    }
    const GLint facing = program->getUniformLocation(facingName);
    if (!_facingPasses || facing < 0)
    {
        _copy->copy(state, rect.x, rect.y, rect.width, rect.height);
        drawable->drawImplementation(renderInfo);
        return;
    }
    // The program's uniform is set here between the passes and left at 0, the value OSG and
    // every other draw with this program take it to have.
    osg::GLExtensions* gl = state.get<osg::GLExtensions>();
    for (const float side : {-1.0f, 1.0f})
    {
        _copy->copy(state, rect.x, rect.y, rect.width, rect.height);
        gl->glUniform1f(facing, side);
        drawable->drawImplementation(renderInfo);
    }
    gl->glUniform1f(facing, 0.0f);
}

} // namespace osgPovMaterial
