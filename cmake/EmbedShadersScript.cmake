# SPDX-License-Identifier: MIT
# Run by embed_shaders() at build time: turns each file of FILES into a constant of OUT.
set(text "// Generated from shaders/ by cmake/EmbedShadersScript.cmake; do not edit.\n#pragma once\n\nnamespace osgPovMaterial::shaders\n{\n")
string(REPLACE "|" ";" files "${FILES}")
foreach(src ${files})
    get_filename_component(name ${src} NAME)
    string(REPLACE "." "_" ident ${name})
    file(READ ${src} body)
    string(APPEND text "inline constexpr const char* ${ident} = R\"glsl(${body})glsl\";\n")
endforeach()
string(APPEND text "} // namespace osgPovMaterial::shaders\n")
file(WRITE ${OUT}.tmp "${text}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OUT}.tmp ${OUT})
