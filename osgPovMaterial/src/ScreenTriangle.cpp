// SPDX-License-Identifier: MIT
#include "ScreenTriangle.h"

#include <osgPovMaterial/ParamsRecord>

namespace osgPovMaterial
{

namespace
{

struct NoBound : osg::Drawable::ComputeBoundingBoxCallback
{
    osg::BoundingBox computeBound(const osg::Drawable&) const override
    {
        return osg::BoundingBox();
    }
};

} // namespace

osg::ref_ptr<osg::Geometry> createScreenTriangle()
{
    osg::ref_ptr<osg::Geometry> triangle = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> corners = new osg::Vec3Array;
    corners->push_back(osg::Vec3(-1.0f, -1.0f, 0.0f));
    corners->push_back(osg::Vec3(3.0f, -1.0f, 0.0f));
    corners->push_back(osg::Vec3(-1.0f, 3.0f, 0.0f));
    triangle->setVertexArray(corners.get());
    triangle->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 3));
    triangle->setCullingActive(false);
    triangle->setUserValue(screenTriangleKey, true);
    triangle->setComputeBoundingBoxCallback(new NoBound);
    return triangle;
}

} // namespace osgPovMaterial
