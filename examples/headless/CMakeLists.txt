# SPDX-License-Identifier: MIT
# Window-less GL contexts (OSMesa, EGL surfaceless) for povview, povcompare and the tests.
add_library(osgPov_headless STATIC HeadlessContext.cpp OffscreenRenderer.cpp)
target_include_directories(osgPov_headless PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# OSMesa first: OSG resolves GL entry points from the global scope (headless.md).
target_link_libraries(osgPov_headless PUBLIC PkgConfig::OSMESA PkgConfig::EGL osgPov_osg)
