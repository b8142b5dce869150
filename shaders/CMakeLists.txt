# SPDX-License-Identifier: MIT
# The normal patterns' copy of the pattern code: every "pov" name becomes "povN" and every
# "POV_" define "POVN_", so that a material's normal can be another pattern than its pigment
# (GLSL has no templates). Remade whenever pov_pattern.frag changes.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_pattern.frag)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/pov_pattern.frag pattern_source)
string(REPLACE "pov" "povN" normal_source "${pattern_source}")
string(REPLACE "POV_" "POVN_" normal_source "${normal_source}")
set(normal_pattern ${CMAKE_CURRENT_BINARY_DIR}/pov_normal_pattern.frag)
file(WRITE ${normal_pattern}.new "${normal_source}")
configure_file(${normal_pattern}.new ${normal_pattern} COPYONLY)

set(OSGPOV_SHADER_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_surface.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_surface.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_common.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_light.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_impostor.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_pattern.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_normal.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_normal_tilt.frag
    ${normal_pattern}
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_transparency.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_sky.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_sky.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_sky_layer.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_projection.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_projection.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_radiosity_gather.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_media.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_media.frag
    PARENT_SCOPE)
set(OSGPOV_SHADOW_SHADER_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_shadow.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_shadow_caster.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_shadow_caster.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_shadow_distance.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_shadow_transmit.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_shadow_transmit_stubs.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_impostor.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/pov_pattern.frag
    PARENT_SCOPE)
