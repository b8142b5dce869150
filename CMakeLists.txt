# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.16)
project(osgPov VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()

# Outputs where the README and the stock OSG tools expect them.
set(OSGPOV_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/osgPlugins-3.6.5)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_compile_options(-Wall -Wextra)

option(OSGPOV_FRONTEND_ONLY "Build only the OSG-free layers (scene, sdl) and their tests" OFF)
option(OSGPOV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OSGPOV_FUZZ "Also build the libFuzzer target of the SDL front end (needs clang)" OFF)
if(OSGPOV_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()
if(OSGPOV_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()
find_package(glm REQUIRED)
# Before any find_package of a subdirectory: CGAL's package declares BUILD_TESTING OFF, which would
# otherwise win on a fresh build tree and leave the suite unbuilt.
include(CTest)

if(OSGPOV_FRONTEND_ONLY)
    add_subdirectory(osgPlugins/pov)
    if(BUILD_TESTING)
        add_subdirectory(tests)
    endif()
    return()
endif()

find_package(PkgConfig REQUIRED)
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgDB osgUtil osgViewer osgGA osgShadow)
find_package(nlohmann_json 3 REQUIRED)
# OSMesa must come before any libGL on the link line (shared/docs/headless.md).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)

# OSG's headers are third-party: their warnings are not ours.
add_library(osgPov_osg INTERFACE)
target_include_directories(osgPov_osg SYSTEM INTERFACE ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(osgPov_osg INTERFACE ${OPENSCENEGRAPH_LIBRARIES})

include(cmake/EmbedShaders.cmake)

add_subdirectory(shaders)
add_subdirectory(osgPovMaterial)
add_subdirectory(osgShadowExt)
add_subdirectory(osgPlugins/pov)
add_subdirectory(examples)
include(cmake/Install.cmake)

if(BUILD_TESTING)
    add_subdirectory(tests)
endif()
