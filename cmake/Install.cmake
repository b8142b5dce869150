# SPDX-License-Identifier: MIT
# `cmake --install`: the node kits (osgPovMaterial, osgShadowExt) as a CMake package, so that an
# application can find_package(osgPovMaterial); and the osgdb_pov plugin where osgDB looks.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS osgPovMaterial osgShadowExt osgPov_osg
    EXPORT osgPovMaterialTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/osgPovMaterial/include/osgPovMaterial
                  ${PROJECT_SOURCE_DIR}/osgShadowExt/include/osgShadowExt
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS osgdb_pov
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/osgPlugins-3.6.5)
# The installed plugin finds the node kits one folder up.
set_target_properties(osgdb_pov PROPERTIES INSTALL_RPATH "$ORIGIN/..")

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/osgPovMaterial)
install(EXPORT osgPovMaterialTargets NAMESPACE osgPov:: DESTINATION ${config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/osgPovMaterialConfig.cmake.in
    ${PROJECT_BINARY_DIR}/osgPovMaterialConfig.cmake INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/osgPovMaterialConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/osgPovMaterialConfig.cmake
              ${PROJECT_BINARY_DIR}/osgPovMaterialConfigVersion.cmake
    DESTINATION ${config_dir})
