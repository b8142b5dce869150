# SPDX-License-Identifier: MIT
# The builder: scene model -> OSG graph, with osgPovMaterial's StateSets.
add_library(osgPov_builder STATIC
    CameraMatrices.cpp
    ClipMesh.cpp
    CsgClassify.cpp
    CsgExtent.cpp
    CsgMesh.cpp
    FunctionShader.cpp
    HeightFieldMesh.cpp
    ImplicitSurface.cpp
    JuliaFractalMesh.cpp
    MediaVolumes.cpp
    MeshCameraView.cpp
    ParametricMesh.cpp
    PolynomialMesh.cpp
    ProjectionRays.cpp
    SceneBuilder.cpp
    SphereSweepMesh.cpp
    SplineMesh.cpp
    ShapeGeometry.cpp
    Tessellate.cpp
    TextMesh.cpp)
target_link_libraries(osgPov_builder PUBLIC osgPov_scene osgPovMaterial osgShadowExt osgPov_osg)
# CGAL (header-only) computes the exact CSG booleans; only CsgMesh.cpp includes it.
find_package(CGAL REQUIRED)
target_link_libraries(osgPov_builder PRIVATE CGAL::CGAL)
