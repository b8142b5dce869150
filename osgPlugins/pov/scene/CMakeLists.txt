# SPDX-License-Identifier: MIT
# POV-Ray's noise on its own: the scene model and osgPovMaterial's noise textures share it.
add_library(osgPov_noise STATIC Noise.cpp)
target_include_directories(osgPov_noise PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(osgPov_noise PUBLIC glm::glm)

# The scene model: plain C++ values, GLM maths, no OSG.
add_library(osgPov_scene STATIC
    BezierPatch.cpp
    Camera.cpp
    CameraRay.cpp
    NormalPerturbation.cpp
    MeshCameraFit.cpp
    MeshCameraRays.cpp
    CracklePattern.cpp
    FractalPattern.cpp
    Diagnostics.cpp
    Function.cpp
    GenericItem.cpp
    HeightFieldShape.cpp
    HeightGrid.cpp
    ImageMap.cpp
    Interior.cpp
    InternalFunctions.cpp
    Intersect.cpp
    JuliaFractal.cpp
    Math.cpp
    Media.cpp
    Object.cpp
    ObjectBounds.cpp
    Ovus.cpp
    NumberText.cpp
    OutputEncoding.cpp
    NoisePattern.cpp
    Pattern.cpp
    PngFile.cpp
    GifFile.cpp
    ImageFile.cpp
    NetpbmFile.cpp
    TgaFile.cpp
    Polynomial.cpp
    PolynomialShape.cpp
    RasterImage.cpp
    Spline2.cpp
    SphereSweep.cpp
    SplineInside.cpp
    SlopePattern.cpp
    SourceManager.cpp
    TextLayout.cpp
    Utf8.cpp)
target_include_directories(osgPov_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(osgPov_scene PUBLIC glm::glm osgPov_noise)
# libpng, libjpeg and giflib read the images of height fields and image maps (ImageFile.cpp,
# HeightGrid.cpp).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(GIF REQUIRED)
target_link_libraries(osgPov_scene PRIVATE PNG::PNG JPEG::JPEG GIF::GIF)
# FreeType reads the glyphs of text {} (TextLayout.cpp).
find_package(Freetype REQUIRED)
target_link_libraries(osgPov_scene PRIVATE Freetype::Freetype)
