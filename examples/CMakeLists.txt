# SPDX-License-Identifier: MIT
add_subdirectory(headless)

# Image metrics, image files, child processes and the side-by-side comparison.
add_library(osgPov_compare STATIC
    common/Comparison.cpp
    common/Flip.cpp
    common/ImageFiles.cpp
    common/ImageMetrics.cpp
    common/Process.cpp
    common/ProcessClock.cpp)
target_include_directories(osgPov_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(osgPov_compare PUBLIC osgPov_osg nlohmann_json::nlohmann_json)

add_library(osgPov_povviewOptions STATIC povview/PovviewOptions.cpp)
target_include_directories(osgPov_povviewOptions PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/povview)
target_link_libraries(osgPov_povviewOptions PUBLIC osgPov_headless osgPov_sdl)

add_executable(povview povview/main.cpp povview/RawRaster.cpp)
target_link_libraries(povview PRIVATE osgPov_headless osgPov_povviewOptions osgPov_compare
    osgPov_builder osgPov_sdl nlohmann_json::nlohmann_json)

add_executable(povcompare povcompare/main.cpp)
target_link_libraries(povcompare PRIVATE osgPov_compare osgPov_scene)
add_dependencies(povcompare povview)

# povbench: povcompare over a manifest, the report, the plots and the paper's Table 3.
add_library(osgPov_bench STATIC
    povbench/BenchReport.cpp
    povbench/BenchRun.cpp
    povbench/Manifest.cpp
    povbench/Plots.cpp
    povbench/Table3.cpp)
target_include_directories(osgPov_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/povbench)
target_link_libraries(osgPov_bench PUBLIC osgPov_compare osgPov_scene)

add_executable(povbench povbench/main.cpp)
target_link_libraries(povbench PRIVATE osgPov_bench)
add_dependencies(povbench povview)

# A scene built in C++ with the node kit alone (no .pov file), rendered headless.
add_executable(nodekit_example nodekit/main.cpp)
target_link_libraries(nodekit_example PRIVATE osgPovMaterial osgPov_headless)

# Spheres as meshes against ray-cast impostors: coverage and shading error, frame time (#4).
add_executable(impostorbench impostorbench/main.cpp)
target_link_libraries(impostorbench PRIVATE osgPov_headless)
