// SPDX-License-Identifier: MIT
#include <osgPovMaterial/CubeMirror>

#include "CubeFaces.h"
#include "MirrorPass.h"

#include <osg/Uniform>

namespace osgPovMaterial
{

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
    _plane = new osg::Uniform("povMirrorPlane", osg::Vec4(0.0f, 0.0f, 0.0f, -1.0f));
    ss->addUniform(_plane.get());
    for (const CubeFace& f : cubeFaces)
    {
        osg::ref_ptr<osg::Camera> camera =
            createCubeFaceCamera(*_texture, f, centre, nearDistance, farDistance, size);
        camera->setName(mirrorPassName);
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

void CubeMirror::setPlane(const osg::Vec4d& plane)
{
    _plane->set(osg::Vec4(plane));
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
