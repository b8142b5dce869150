# SPDX-License-Identifier: MIT
# osgShadowExt: shadows for POV-Ray's lights, as an osgShadow technique (shadow-map atlas).
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated/ShadowShaderSources.h)
embed_shaders(${generated} ${OSGPOV_SHADOW_SHADER_FILES})
add_library(osgShadowExt SHARED
    src/AreaSamples.cpp
    src/ShadowAtlas.cpp
    src/ShadowSettings.cpp
    src/ShadowTiles.cpp
    ${generated})
target_include_directories(osgShadowExt
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(osgShadowExt PUBLIC osgPov_osg)
