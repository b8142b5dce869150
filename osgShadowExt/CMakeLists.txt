# SPDX-License-Identifier: MIT
# osgShadowExt: shadows for POV-Ray's lights (techniques arrive with issue #6).
add_library(osgShadowExt SHARED src/ShadowSettings.cpp)
target_include_directories(osgShadowExt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(osgShadowExt PUBLIC osgPov_osg)
