# SPDX-License-Identifier: MIT
# osgPovMaterial: POV-Ray's texture and light models as OSG StateSets, uniforms and GLSL.
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated/ShaderSources.h)
embed_shaders(${generated} ${OSGPOV_SHADER_FILES})

add_library(osgPovMaterial SHARED
    src/ActiveGlsl.cpp
    src/BackToFrontBin.cpp
    src/CubeMirror.cpp
    src/MaterialKey.cpp
    src/MaterialLibrary.cpp
    src/MaterialParams.cpp
    src/MediaShadows.cpp
    src/MediaVolume.cpp
    src/NoiseTextures.cpp
    src/NormalMapCode.cpp
    src/PigmentMapCode.cpp
    src/PlanarMirror.cpp
    src/ProgramStats.cpp
    src/ProjectionCube.cpp
    src/RadiosityGather.cpp
    src/ScreenTriangle.cpp
    src/ShaderPrefix.cpp
    src/TransparencyDraw.cpp
    ${generated})
target_include_directories(osgPovMaterial
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(osgPovMaterial PRIVATE OSGPOVMATERIAL_LIBRARY)
target_link_libraries(osgPovMaterial PUBLIC osgPov_osg PRIVATE osgPov_noise)
