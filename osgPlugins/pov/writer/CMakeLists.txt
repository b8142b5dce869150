# SPDX-License-Identifier: MIT
# The writer: an OSG graph -> POV-Ray SDL text (docs/writer.md).
add_library(osgPov_writer STATIC
    CameraExport.cpp
    LightExport.cpp
    MeshExport.cpp
    SceneExport.cpp
    SdlText.cpp
    TextureExport.cpp
    WriteOptions.cpp)
target_include_directories(osgPov_writer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(osgPov_writer PUBLIC osgPovMaterial osgShadowExt osgPov_osg)
