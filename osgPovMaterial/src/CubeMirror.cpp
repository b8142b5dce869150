// SPDX-License-Identifier: MIT
#include <osgPovMaterial/CubeMirror>

#include "MirrorPass.h"

#include <osg/Uniform>

namespace osgPovMaterial
{

namespace
{

/// Culls its node's children in the first frame only: the cube of a static scene is rendered
/// once and kept.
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

/// GL's cube map faces, each seen along its axis with the up vector that gives the face's
/// texel orientation (OpenGL 4.6 §8.13, Table 8.19).
struct Face
{
    osg::TextureCubeMap::Face face;
    osg::Vec3d axis;
    osg::Vec3d up;
};

const Face faces[] = {
    {osg::TextureCubeMap::POSITIVE_X, {1, 0, 0}, {0, -1, 0}},
    {osg::TextureCubeMap::NEGATIVE_X, {-1, 0, 0}, {0, -1, 0}},
    {osg::TextureCubeMap::POSITIVE_Y, {0, 1, 0}, {0, 0, 1}},
    {osg::TextureCubeMap::NEGATIVE_Y, {0, -1, 0}, {0, 0, -1}},
    {osg::TextureCubeMap::POSITIVE_Z, {0, 0, 1}, {0, -1, 0}},
    {osg::TextureCubeMap::NEGATIVE_Z, {0, 0, -1}, {0, -1, 0}},
};

} // namespace

CubeMirror::CubeMirror(const osg::Vec3d& centre, double nearDistance, double farDistance, int size)
    : _centre(centre)
{
    _texture = new osg::TextureCubeMap;
    _texture->setTextureSize(size, size);
    setReflectionTarget(*_texture);

    _passes = new osg::Group;
    _passes->setName("osgPovMaterial cube mirror");
    _once = new FirstFrameOnly;
    _passes->setCullCallback(_once.get());
    // Reflected rays start here: no plane to clip at or start the fog on (pov_surface.frag).
    osg::StateSet* ss = _passes->getOrCreateStateSet();
    ss->setDefine("POV_MIRROR");
    ss->addUniform(new osg::Uniform("povMirrorPlane", osg::Vec4(0.0f, 0.0f, 0.0f, -1.0f)));
    const osg::Matrixd projection = osg::Matrixd::perspective(90.0, 1.0, nearDistance, farDistance);
    for (const Face& f : faces)
    {
        osg::ref_ptr<osg::Camera> camera = new osg::Camera;
        camera->setName(mirrorPassName);
        camera->setRenderOrder(osg::Camera::PRE_RENDER);
        camera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
        camera->attach(osg::Camera::COLOR_BUFFER, _texture.get(), 0, f.face);
        camera->setViewport(0, 0, size, size);
        camera->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        camera->setClearColor(osg::Vec4(0.0f, 0.0f, 0.0f, 1.0f));
        camera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
        const osg::Matrixd view = osg::Matrixd::lookAt(centre, centre + f.axis, f.up);
        camera->setViewMatrix(view);
        camera->setProjectionMatrix(projection);
        camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
        // The shaders rebuild world positions and the eye from these.
        osg::StateSet* face = camera->getOrCreateStateSet();
        face->addUniform(new osg::Uniform("osg_ViewMatrix", osg::Matrixf(view)),
                         osg::StateAttribute::OVERRIDE | osg::StateAttribute::ON);
        face->addUniform(
            new osg::Uniform("osg_ViewMatrixInverse", osg::Matrixf(osg::Matrixd::inverse(view))),
            osg::StateAttribute::OVERRIDE | osg::StateAttribute::ON);
        _passes->addChild(camera.get());
        _cameras.push_back(camera);
    }
}

void CubeMirror::setDynamic(bool dynamic)
{
    _passes->setCullCallback(dynamic ? nullptr : _once.get());
}

void CubeMirror::setInside()
{
    _passes->getOrCreateStateSet()->setDefine("POV_CUBE_INSIDE");
    for (const osg::ref_ptr<osg::Camera>& camera : _cameras)
    {
        camera->setClearColor(osg::Vec4(0.0f, 0.0f, 0.0f, 0.0f)); // no surface: distance 0
    }
}

void CubeMirror::hideInThisMirror(osg::Node& node)
{
    std::vector<const osg::Camera*> cameras;
    for (const osg::ref_ptr<osg::Camera>& camera : _cameras)
    {
        cameras.push_back(camera.get());
    }
    node.addCullCallback(new HiddenInMirrorsCallback(cameras));
}

} // namespace osgPovMaterial
