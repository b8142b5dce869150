# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
include(GoogleTest)

# osgpov_test(NAME SOURCES... LIBS libs...): one GoogleTest executable per layer.
function(osgpov_test name)
    cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
        OSGPOV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        OSGPOV_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(${name}
        PROPERTIES ENVIRONMENT "OSG_LIBRARY_PATH=${PROJECT_BINARY_DIR}/lib;OSG_NOTIFY_LEVEL=WARN"
        DISCOVERY_TIMEOUT 60)
endfunction()

osgpov_test(osgPov_scene_tests
    SOURCES scene/CameraTest.cpp scene/InternalFunctionsTest.cpp scene/IntersectTest.cpp scene/NoiseTest.cpp scene/NumberTextTest.cpp scene/OvusTest.cpp
            scene/OutputEncodingTest.cpp scene/PatternTest.cpp scene/PolynomialTest.cpp scene/PolynomialShapeTest.cpp
            scene/TransformTest.cpp scene/ImageFileTest.cpp scene/NormalPerturbationTest.cpp
    LIBS osgPov_scene)

osgpov_test(osgPov_sdl_tests
    SOURCES sdl/BuiltinFunctionsTest.cpp sdl/CameraRayTest.cpp sdl/DirectivesTest.cpp sdl/FogParseTest.cpp sdl/TextureLayerParseTest.cpp sdl/InteriorParseTest.cpp sdl/MediaParseTest.cpp sdl/MeshCameraRayTest.cpp sdl/FuzzRegressionTest.cpp sdl/PolynomialParseTest.cpp sdl/SweepParseTest.cpp
            sdl/GenericStatementTest.cpp sdl/LexerTest.cpp sdl/MeshTest.cpp
            sdl/LightSourceTest.cpp sdl/NormalParseTest.cpp sdl/PatternParseTest.cpp sdl/ObjectStatementTest.cpp
            sdl/ParserTest.cpp sdl/ReflectionParseTest.cpp sdl/TraceTest.cpp sdl/UserFunctionTest.cpp
    LIBS osgPov_sdl)

# A libFuzzer target for the front end; seeds in fuzz/seeds, crashes found become files in
# fuzz/regressions, which the sdl tests parse (FuzzRegressions).
if(OSGPOV_FUZZ)
    add_executable(osgPov_sdl_fuzzer fuzz/SdlFuzzer.cpp)
    target_link_libraries(osgPov_sdl_fuzzer PRIVATE osgPov_sdl)
    target_link_options(osgPov_sdl_fuzzer PRIVATE -fsanitize=fuzzer)
endif()

if(OSGPOV_FRONTEND_ONLY)
    return()
endif()

osgpov_test(osgPov_builder_tests
    SOURCES builder/CameraMatricesTest.cpp builder/CsgMeshTest.cpp builder/SceneBuilderTest.cpp
            builder/TessellateTest.cpp builder/TextMeshTest.cpp builder/ImplicitSurfaceTest.cpp builder/SplineMeshTest.cpp
            builder/SweepMeshTest.cpp
    LIBS osgPov_builder osgPov_sdl)

osgpov_test(osgPov_material_tests
    SOURCES material/CubeMirrorTest.cpp material/MaterialKeyTest.cpp material/MaterialLibraryTest.cpp
    LIBS osgPovMaterial)

# The node kit from C++ alone, rendered headless.
osgpov_test(osgPov_nodekit_tests
    SOURCES material/NodeKitRenderTest.cpp
    LIBS osgPovMaterial osgPov_headless)
add_test(NAME nodekit.exampleRendersHeadless
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/nodekit_example_test.sh
            $<TARGET_FILE:nodekit_example> ${CMAKE_CURRENT_BINARY_DIR}/nodekit)
# cmake --install, then an application that find_package(osgPovMaterial)s it builds and runs.
add_test(NAME package.findPackageAfterInstall
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer ${CMAKE_CURRENT_BINARY_DIR}/package)
set_tests_properties(package.findPackageAfterInstall PROPERTIES TIMEOUT 300)

osgpov_test(osgPov_compare_tests
    SOURCES compare/FlipTest.cpp compare/ImageMetricsTest.cpp compare/PovviewOptionsTest.cpp
    LIBS osgPov_compare osgPov_povviewOptions)
osgpov_test(osgPov_bench_tests
    SOURCES compare/ManifestTest.cpp
    LIBS osgPov_bench)

osgpov_test(osgPov_plugin_tests
    SOURCES plugin/ReaderWriterTest.cpp
    LIBS osgPov_osg)
add_dependencies(osgPov_plugin_tests osgdb_pov)

# The writer: its parts, then scenes read and written again and stock graphs against POV-Ray.
osgpov_test(osgPov_writer_tests
    SOURCES writer/WriterUnitTest.cpp writer/WriterRenderTest.cpp
    LIBS osgPov_writer osgPov_compare osgPov_headless)
add_dependencies(osgPov_writer_tests osgdb_pov)

# Image tests: each scene rendered by POV-Ray and by osgPov at 160×120, PSNR against a bound.
osgpov_test(osgPov_image_tests
    SOURCES image/CameraImageTest.cpp image/CrandImageTest.cpp image/FogImageTest.cpp image/ImageTest.cpp image/NormalImageTest.cpp
            image/MediaImageTest.cpp image/PatternImageTest.cpp image/RadiosityImageTest.cpp
            image/ReflectionImageTest.cpp
            image/ShadowImageTest.cpp
            image/ShapeMaskTest.cpp
            image/StabilityTest.cpp
            image/TransparencyImageTest.cpp
    LIBS osgPov_compare)
add_dependencies(osgPov_image_tests povview)
target_compile_definitions(osgPov_image_tests PRIVATE
    OSGPOV_POVVIEW="$<TARGET_FILE:povview>")

# povview as a command: exit codes, diagnostics, stats, both option spellings, EGL = OSMesa.
add_test(NAME povview.commandLine
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/povview_test.sh $<TARGET_FILE:povview>
            ${CMAKE_CURRENT_SOURCE_DIR}/image/scenes ${CMAKE_CURRENT_BINARY_DIR}/povview)

# povbench over a manifest with one scene of each status, a knob and a small --table3.
add_test(NAME povbench.reportsEveryStatus
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/povbench_test.sh $<TARGET_FILE:povbench>
            ${CMAKE_CURRENT_SOURCE_DIR}/image/scenes ${CMAKE_CURRENT_BINARY_DIR}/povbench)

# The stock tools with our plugin.
add_test(NAME osgconv.writesGraph
    COMMAND ${CMAKE_COMMAND} -E env OSG_LIBRARY_PATH=${PROJECT_BINARY_DIR}/lib
            ${CMAKE_CURRENT_SOURCE_DIR}/plugin/osgconv_test.sh
            ${PROJECT_SOURCE_DIR}/examples/scenes/showcase.pov ${CMAKE_CURRENT_BINARY_DIR}/osgconv)
add_test(NAME osgviewer.showsSceneUnderXvfb
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer/osgviewer_test.sh
            ${PROJECT_BINARY_DIR}/lib ${CMAKE_CURRENT_SOURCE_DIR}/viewer/colours.pov
            ${CMAKE_CURRENT_BINARY_DIR}/osgviewer)
set_tests_properties(osgviewer.showsSceneUnderXvfb PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)

# Every sample scene of povray-examples parses completely or stops with a diagnostic.
add_test(NAME corpus.sampleScenesParseOrStopWithADiagnostic
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus/corpus_test.sh $<TARGET_FILE:povview>
            ${CMAKE_CURRENT_BINARY_DIR}/corpus)
set_tests_properties(corpus.sampleScenesParseOrStopWithADiagnostic PROPERTIES TIMEOUT 900)

# Layering and formatting rules, checked as tests so CI enforces them.
add_test(NAME layering.noOsgInSdlOrScene
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checks/layering.sh ${PROJECT_SOURCE_DIR})
add_test(NAME format.clangFormatClean
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checks/format.sh ${PROJECT_SOURCE_DIR})

# osgShadowExt: area grids, and the atlas technique rendered headless.
osgpov_test(osgPov_shadow_tests
    SOURCES shadow/AreaSamplesTest.cpp shadow/ShadowAtlasTest.cpp shadow/ShadowTilesTest.cpp
    LIBS osgShadowExt osgPov_builder osgPov_sdl osgPov_headless)
target_include_directories(osgPov_shadow_tests PRIVATE ${PROJECT_SOURCE_DIR}/osgShadowExt/src)
