// SPDX-License-Identifier: MIT
#include <osgPovMaterial/PlanarMirror>

#include "MirrorPass.h"

#include <osgUtil/CullVisitor>

namespace osgPovMaterial
{

namespace
{

/// The reflection about n·p = d, as an OSG (row-vector) matrix.
osg::Matrixd reflection(const osg::Vec4d& plane)
{
    const osg::Vec3d n(plane.x(), plane.y(), plane.z());
    const double d = plane.w();
    osg::Matrixd m;
    for (int i = 0; i < 3; ++i)
    {
        for (int j = 0; j < 3; ++j)
        {
            m(i, j) = (i == j ? 1.0 : 0.0) - 2.0 * n[i] * n[j];
        }
        m(3, i) = 2.0 * d * n[i];
    }
    return m;
}

/// Before the pass is culled: its view is the main view after the reflection, and the shaders'
/// view matrix uniforms say so (they rebuild world positions and the eye from them).
class MirrorViewCallback : public osg::NodeCallback
{
public:
    MirrorViewCallback(osg::Uniform* view, osg::Uniform* inverse) : _view(view), _inverse(inverse)
    {
    }

    void operator()(osg::Node* node, osg::NodeVisitor* nv) override
    {
        auto* cv = dynamic_cast<osgUtil::CullVisitor*>(nv);
        if (cv && cv->getModelViewMatrix())
        {
            // The cull visitor has pushed the pass's own model-view matrix by now: the main
            // view after the reflection (the pass sits under the root, at world level).
            const osg::Matrixd view = *cv->getModelViewMatrix();
            _view->set(osg::Matrixf(view));
            _inverse->set(osg::Matrixf(osg::Matrixd::inverse(view)));
        }
        traverse(node, nv);
    }

private:
    osg::ref_ptr<osg::Uniform> _view;
    osg::ref_ptr<osg::Uniform> _inverse;
};

} // namespace

PlanarMirror::PlanarMirror(const osg::Vec4d& plane, int width, int height)
{
    _texture = new osg::Texture2D;
    _texture->setTextureSize(width, height);
    setReflectionTarget(*_texture);
    _texture->setResizeNonPowerOfTwoHint(false);

    _camera = new osg::Camera;
    _camera->setName(mirrorPassName);
    _camera->setRenderOrder(osg::Camera::PRE_RENDER);
    _camera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
    _camera->attach(osg::Camera::COLOR_BUFFER, _texture.get());
    _camera->setViewport(0, 0, width, height);
    _camera->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    _camera->setClearColor(osg::Vec4(0.0f, 0.0f, 0.0f, 1.0f));
    // The main view and projection, with the reflection applied first.
    const osg::Matrixd mirror = reflection(plane);
    _camera->setReferenceFrame(osg::Transform::RELATIVE_RF);
    _camera->setTransformOrder(osg::Camera::PRE_MULTIPLY);
    _camera->setViewMatrix(mirror);
    _camera->setProjectionMatrix(osg::Matrixd::identity());
    _camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);

    osg::StateSet* ss = _camera->getOrCreateStateSet();
    ss->setDefine("POV_MIRROR");
    ss->addUniform(new osg::Uniform("povMirrorPlane", osg::Vec4(plane)));
    osg::ref_ptr<osg::Uniform> view = new osg::Uniform("osg_ViewMatrix", osg::Matrixf());
    osg::ref_ptr<osg::Uniform> inverse = new osg::Uniform("osg_ViewMatrixInverse", osg::Matrixf());
    ss->addUniform(view.get(), osg::StateAttribute::OVERRIDE | osg::StateAttribute::ON);
    ss->addUniform(inverse.get(), osg::StateAttribute::OVERRIDE | osg::StateAttribute::ON);
    _camera->setCullCallback(new MirrorViewCallback(view.get(), inverse.get()));
}

void PlanarMirror::hideInMirrors(osg::Node& node)
{
    node.addCullCallback(new HiddenInMirrorsCallback);
}

void PlanarMirror::showOnlyInMirrors(osg::Node& node, osg::Node::NodeMask viewMask)
{
    node.addCullCallback(new ShownOnlyInMirrorsCallback(viewMask));
}

void PlanarMirror::hideInThisMirror(osg::Node& node)
{
    node.addCullCallback(new HiddenInMirrorsCallback({_camera.get()}));
}

} // namespace osgPovMaterial
