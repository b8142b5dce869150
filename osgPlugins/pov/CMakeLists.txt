# SPDX-License-Identifier: MIT
# osgdb_pov: a thin ReaderWriter over the layers sdl -> scene -> builder.
add_subdirectory(scene)
add_subdirectory(sdl)
if(OSGPOV_FRONTEND_ONLY)
    return()
endif()
add_subdirectory(builder)
add_subdirectory(writer)

add_library(osgdb_pov MODULE
    ReaderWriterPOV.cpp
    ReadOptions.cpp)
target_link_libraries(osgdb_pov PRIVATE osgPov_builder osgPov_sdl osgPov_writer)
set_target_properties(osgdb_pov PROPERTIES
    PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${OSGPOV_PLUGIN_DIR})
