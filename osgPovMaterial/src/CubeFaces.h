// SPDX-License-Identifier: MIT
#pragma once
// What the cube-map passes share (CubeMirror, ProjectionCube): GL's six faces and a camera that
// renders one of them as seen from a point.

#include <osg/Camera>
#include <osg/TextureCubeMap>
#include <osg/Vec3d>
#include <osg/ref_ptr>

namespace osgPovMaterial
{

/// GL's cube map faces, each seen along its axis with the up vector that gives the face's
/// texel orientation (OpenGL 4.6 §8.13, Table 8.19), in GL's order (+x, −x, +y, −y, +z, −z).
struct CubeFace
{
    osg::TextureCubeMap::Face face;
    osg::Vec3d axis;
    osg::Vec3d up;
};

inline const CubeFace cubeFaces[6] = {
    {osg::TextureCubeMap::POSITIVE_X, {1, 0, 0}, {0, -1, 0}},
    {osg::TextureCubeMap::NEGATIVE_X, {-1, 0, 0}, {0, -1, 0}},
    {osg::TextureCubeMap::POSITIVE_Y, {0, 1, 0}, {0, 0, 1}},
    {osg::TextureCubeMap::NEGATIVE_Y, {0, -1, 0}, {0, 0, -1}},
    {osg::TextureCubeMap::POSITIVE_Z, {0, 0, 1}, {0, -1, 0}},
    {osg::TextureCubeMap::NEGATIVE_Z, {0, 0, -1}, {0, -1, 0}},
};

/// A pre-render pass into `face` of `texture`, seen from `centre` through a 90-degree frustum
/// from `nearDistance` to `farDistance`, `size` texels square. It overrides the view matrices
/// the shaders rebuild world positions and the eye from.
inline osg::ref_ptr<osg::Camera> createCubeFaceCamera(osg::TextureCubeMap& texture,
                                                      const CubeFace& face,
                                                      const osg::Vec3d& centre, double nearDistance,
                                                      double farDistance, int size)
{
    osg::ref_ptr<osg::Camera> camera = new osg::Camera;
    camera->setRenderOrder(osg::Camera::PRE_RENDER);
    camera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
    camera->attach(osg::Camera::COLOR_BUFFER, &texture, 0, face.face);
    camera->setViewport(0, 0, size, size);
    camera->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    camera->setClearColor(osg::Vec4(0.0f, 0.0f, 0.0f, 1.0f));
    camera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    const osg::Matrixd view = osg::Matrixd::lookAt(centre, centre + face.axis, face.up);
    camera->setViewMatrix(view);
    camera->setProjectionMatrix(osg::Matrixd::perspective(90.0, 1.0, nearDistance, farDistance));
    camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
    osg::StateSet* ss = camera->getOrCreateStateSet();
    ss->addUniform(new osg::Uniform("osg_ViewMatrix", osg::Matrixf(view)),
                   osg::StateAttribute::OVERRIDE | osg::StateAttribute::ON);
    ss->addUniform(
        new osg::Uniform("osg_ViewMatrixInverse", osg::Matrixf(osg::Matrixd::inverse(view))),
        osg::StateAttribute::OVERRIDE | osg::StateAttribute::ON);
    return camera;
}

} // namespace osgPovMaterial
