# SPDX-License-Identifier: MIT
# The builder: scene model -> OSG graph, with osgPovMaterial's StateSets.
add_library(osgPov_builder STATIC
    CameraMatrices.cpp
    SceneBuilder.cpp
    ShapeGeometry.cpp)
target_link_libraries(osgPov_builder PUBLIC osgPov_scene osgPovMaterial osgPov_osg)
