# SPDX-License-Identifier: MIT
set(OSGPOV_SHADER_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_surface.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_surface.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_common.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_pattern.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_sky.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_sky.frag
    PARENT_SCOPE)
set(OSGPOV_SHADOW_SHADER_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_shadow.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_shadow_caster.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_shadow_caster.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_shadow_transmit.frag
    PARENT_SCOPE)
