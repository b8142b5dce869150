// SPDX-License-Identifier: MIT
#include <osgPovMaterial/ProjectionCube>

#include "CubeFaces.h"
#include "ScreenTriangle.h"
#include "ShaderSources.h"

#include <osgPovMaterial/ParamsRecord>

#include <osg/Depth>
#include <osg/Geode>
#include <osg/Program>
#include <osg/Texture2D>

#include <algorithm>
#include <array>
#include <cmath>

namespace osgPovMaterial
{

namespace
{

/// The part of a face that rays read, in the face camera's own coordinates (−1 .. 1 across).
struct FaceWindow
{
    double x0 = 1.0, y0 = 1.0, x1 = -1.0, y1 = -1.0;
    bool empty() const { return !(x0 <= x1 && y0 <= y1); }
};

/// Which faces each ray reads (its largest component's; both where two components are all but
/// equal, as the GPU may take either there), and where on them, over every ray of the image
/// (alpha above 0.5).
std::array<FaceWindow, 6> faceWindows(const osg::Image& rays)
{
    std::array<FaceWindow, 6> windows;
    const auto* texel = reinterpret_cast<const float*>(rays.data());
    const std::size_t count = static_cast<std::size_t>(rays.s()) * rays.t();
    for (std::size_t i = 0; i < count; ++i, texel += 4)
    {
        if (!(texel[3] > 0.5f))
        {
            continue;
        }
        const osg::Vec3d d(texel[0], texel[1], texel[2]);
        const double largest = std::max({std::abs(d.x()), std::abs(d.y()), std::abs(d.z())});
        for (unsigned axis = 0; axis < 3; ++axis)
        {
            if (!(std::abs(d[axis]) >= largest * (1.0 - 1e-5)) || !(largest > 0.0))
            {
                continue;
            }
            const unsigned k = 2 * axis + (d[axis] >= 0.0 ? 0u : 1u);
            const CubeFace& face = cubeFaces[k];
            const double along = d * face.axis;
            const double x = (d * (face.axis ^ face.up)) / along;
            const double y = (d * face.up) / along;
            FaceWindow& w = windows[k];
            w.x0 = std::min(w.x0, x);
            w.x1 = std::max(w.x1, x);
            w.y0 = std::min(w.y0, y);
            w.y1 = std::max(w.y1, y);
        }
    }
    return windows;
}

/// Renders only the texels of the face that rays read (and 2 around them, for the filter):
/// a narrow view reads a small part of each face, and the rest would be shaded for nothing.
/// The viewport shrinks to them and the frustum to the same part of the face's.
void narrowToWindow(osg::Camera& camera, const FaceWindow& window, double nearDistance,
                    double farDistance, int size)
{
    const auto texel = [size](double at, double round)
    { return static_cast<int>(std::clamp(round + (at + 1.0) * 0.5 * size, 0.0, double(size))); };
    const int x0 = std::max(texel(window.x0, 0.0) - 2, 0);
    const int x1 = std::min(texel(window.x1, 1.0) + 2, size);
    const int y0 = std::max(texel(window.y0, 0.0) - 2, 0);
    const int y1 = std::min(texel(window.y1, 1.0) + 2, size);
    const auto edge = [&](int t) { return nearDistance * (2.0 * t / size - 1.0); };
    camera.setViewport(x0, y0, x1 - x0, y1 - y0);
    camera.setProjectionMatrix(
        osg::Matrixd::frustum(edge(x0), edge(x1), edge(y0), edge(y1), nearDistance, farDistance));
}

} // namespace

ProjectionCube::ProjectionCube(const osg::Vec3d& eye, osg::Image* rays, int size,
                               double nearDistance, double farDistance, const osg::Vec4& background,
                               bool floatFaces, int raysPerPixel)
{
    // The faces hold what the framebuffer would.
    _texture = new osg::TextureCubeMap;
    _texture->setTextureSize(size, size);
    _texture->setInternalFormat(floatFaces ? GL_RGBA32F_ARB : GL_RGBA8);
    _texture->setSourceFormat(GL_RGBA);
    _texture->setSourceType(floatFaces ? GL_FLOAT : GL_UNSIGNED_BYTE);
    // A ray between texel centres reads their blend: 1.5 to 2 dB nearer POV-Ray's single ray
    // per pixel than the nearest texel is (tests/image/CameraImageTest.cpp, 2 texels a pixel).
    _texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR);
    _texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
    _texture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
    _texture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
    _texture->setWrap(osg::Texture::WRAP_R, osg::Texture::CLAMP_TO_EDGE);

    _passes = new osg::Group;
    _passes->setName("osgPovMaterial projection cube");
    const std::array<FaceWindow, 6> windows = faceWindows(*rays);
    for (unsigned k = 0; k < 6; ++k)
    {
        if (windows[k].empty())
        {
            continue;
        }
        osg::ref_ptr<osg::Camera> camera =
            createCubeFaceCamera(*_texture, cubeFaces[k], eye, nearDistance, farDistance, size);
        narrowToWindow(*camera, windows[k], nearDistance, farDistance, size);
        camera->setName("osgPovMaterial projection face");
        camera->setUserValue(projectionFaceKey, true);
        camera->setClearColor(background);
        _passes->addChild(camera.get());
        _cameras.push_back(camera);
    }

    osg::ref_ptr<osg::Texture2D> directions = new osg::Texture2D(rays);
    directions->setInternalFormat(GL_RGBA32F_ARB);
    directions->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
    directions->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
    directions->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
    directions->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
    directions->setResizeNonPowerOfTwoHint(false);

    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->setName("osgPovMaterial projection");
    program->addShader(new osg::Shader(osg::Shader::VERTEX, shaders::pov_projection_vert));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_projection_frag));
    osg::ref_ptr<osg::Geometry> triangle = createScreenTriangle();
    osg::StateSet* ss = triangle->getOrCreateStateSet();
    ss->setAttributeAndModes(program.get(), osg::StateAttribute::ON);
    ss->setTextureAttributeAndModes(0, directions.get(), osg::StateAttribute::ON);
    ss->setTextureAttributeAndModes(1, _texture.get(), osg::StateAttribute::ON);
    ss->addUniform(new osg::Uniform("povRayDirections", 0));
    ss->addUniform(new osg::Uniform("povProjectionCube", 1));
    ss->addUniform(new osg::Uniform("povRaysPerPixel", std::clamp(raysPerPixel, 1, 16)));
    ss->setAttributeAndModes(new osg::Depth(osg::Depth::ALWAYS, 0.0, 1.0, false),
                             osg::StateAttribute::ON);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName("osgPovMaterial projection screen");
    geode->addDrawable(triangle.get());
    geode->setCullingActive(false);
    _screen = geode;
}

} // namespace osgPovMaterial
