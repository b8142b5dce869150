# SPDX-License-Identifier: MIT
# An application outside the project: it finds the installed node kit by its package alone.
cmake_minimum_required(VERSION 3.16)
project(osgPovMaterialConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(osgPovMaterial 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE osgPov::osgPovMaterial osgPov::osgShadowExt)
