// SPDX-License-Identifier: MIT
#pragma once

// GLM (scene model) → OSG conversions, in one place.

#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <osg/Matrixd>
#include <osg/Vec3>
#include <osg/Vec3d>

namespace osgPov::builder
{

inline osg::Vec3 toOsg(const glm::dvec3& v)
{
    return osg::Vec3(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z));
}

inline osg::Vec3d toOsgd(const glm::dvec3& v)
{
    return osg::Vec3d(v.x, v.y, v.z);
}

/// GLM's column-vector matrix → OSG's row-vector matrix: the same 16 numbers, since OSG's row i
/// is GLM's column i (translation lands in OSG's row 3).
inline osg::Matrixd toOsg(const glm::dmat4& m)
{
    return osg::Matrixd(glm::value_ptr(m));
}

} // namespace osgPov::builder
