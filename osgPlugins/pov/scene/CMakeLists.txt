# SPDX-License-Identifier: MIT
# The scene model: plain C++ values, GLM maths, no OSG.
add_library(osgPov_scene STATIC
    Camera.cpp
    Diagnostics.cpp
    GenericItem.cpp
    Intersect.cpp
    Math.cpp
    Object.cpp
    ObjectBounds.cpp
    NumberText.cpp
    OutputEncoding.cpp
    Pattern.cpp
    Polynomial.cpp
    SourceManager.cpp
    TextLayout.cpp
    Utf8.cpp)
target_include_directories(osgPov_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(osgPov_scene PUBLIC glm::glm)
# FreeType reads the glyphs of text {} (TextLayout.cpp).
find_package(Freetype REQUIRED)
target_link_libraries(osgPov_scene PRIVATE Freetype::Freetype)
