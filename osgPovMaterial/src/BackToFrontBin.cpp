// SPDX-License-Identifier: MIT
#include "BackToFrontBin.h"

#include <osgUtil/RenderBin>
#include <osgUtil/RenderLeaf>

#include <algorithm>

namespace osgPovMaterial
{

namespace
{

/// How far a leaf's centre lies from the eye: the distance for a perspective view, the depth
/// along the view axis (its sign taken from the projection) for an orthographic one.
double distanceFromEye(const osgUtil::RenderLeaf& leaf)
{
    const osg::Vec3d centre = osg::Vec3d(leaf._drawable->getBound().center()) * *leaf._modelview;
    const osg::Matrix& projection = *leaf._projection;
    if (projection(3, 3) == 1.0)
    {
        return projection(2, 2) < 0.0 ? -centre.z() : centre.z();
    }
    return centre.length();
}

class BackToFront : public osgUtil::RenderBin::SortCallback
{
public:
    void sortImplementation(osgUtil::RenderBin* bin) override
    {
        bin->copyLeavesFromStateGraphListToRenderLeafList();
        osgUtil::RenderBin::RenderLeafList& leaves = bin->getRenderLeafList();
        for (osgUtil::RenderLeaf* leaf : leaves)
        {
            leaf->_depth = static_cast<float>(distanceFromEye(*leaf));
        }
        // Stable: the layers of one surface keep the order they were culled in.
        std::stable_sort(leaves.begin(), leaves.end(),
                         [](const osgUtil::RenderLeaf* a, const osgUtil::RenderLeaf* b)
                         { return a->_depth > b->_depth; });
    }
};

} // namespace

const char* backToFrontBinName()
{
    static const char* const name = []
    {
        osg::ref_ptr<osgUtil::RenderBin> prototype = new osgUtil::RenderBin;
        prototype->setSortCallback(new BackToFront);
        osgUtil::RenderBin::addRenderBinPrototype("povBackToFrontBin", prototype.get());
        return "povBackToFrontBin";
    }();
    return name;
}

} // namespace osgPovMaterial
