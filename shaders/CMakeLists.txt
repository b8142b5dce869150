# SPDX-License-Identifier: MIT
set(OSGPOV_SHADER_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_surface.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_surface.frag
    PARENT_SCOPE)
