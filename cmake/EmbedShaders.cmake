# SPDX-License-Identifier: MIT
# embed_shaders(OUT_FILE FILES...): generates, at build time, a C++ header that holds each GLSL
# file as a raw string constant named after the file (pov_surface.frag -> pov_surface_frag), so
# the libraries carry their shaders and need no files at run time.
function(embed_shaders out_file)
    string(REPLACE ";" "|" files "${ARGN}")
    add_custom_command(
        OUTPUT ${out_file}
        COMMAND ${CMAKE_COMMAND} -DOUT=${out_file} "-DFILES=${files}"
                -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
        DEPENDS ${ARGN} ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
        COMMENT "Embedding GLSL chunks into ${out_file}"
        VERBATIM)
endfunction()
