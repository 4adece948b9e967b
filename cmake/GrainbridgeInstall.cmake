# Install rules: `cmake --install BUILD --prefix DIR` gives
#   DIR/include/grainbridge/<module>/*.hpp   the public headers (packages/<module>/include)
#   DIR/<libdir>/libgrainbridge_<module>.a   the libraries (static, or shared with BUILD_SHARED_LIBS)
#   DIR/bin/grainbridge                      the executable
#   DIR/<libdir>/cmake/grainbridge/          grainbridgeConfig.cmake, its version file and the
#                                            exported targets grainbridge::<module> and
#                                            grainbridge::trilinos
# (<libdir> is GNUInstallDirs' CMAKE_INSTALL_LIBDIR). Tests and benchmarks are not installed.
# Another project: find_package(grainbridge REQUIRED) and
# target_link_libraries(app PRIVATE grainbridge::coupling grainbridge::solvers); see
# tests/install/consumer and docs/user-guide.md, section 8.
include(CMakePackageConfigHelpers)

set(GB_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/grainbridge)

get_property(GB_PACKAGES GLOBAL PROPERTY GRAINBRIDGE_PACKAGES)
set(GB_PACKAGE_TARGETS)
foreach(name IN LISTS GB_PACKAGES)
  list(APPEND GB_PACKAGE_TARGETS grainbridge_${name})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/packages/${name}/include/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()

# gb_trilinos (EXPORT_NAME trilinos) carries Trilinos and MPI for every module.
install(TARGETS ${GB_PACKAGE_TARGETS} gb_trilinos EXPORT grainbridgeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS grainbridge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(EXPORT grainbridgeTargets NAMESPACE grainbridge:: DESTINATION ${GB_INSTALL_CMAKEDIR})

# The config file re-finds what the exported targets link: MPI (C++), Trilinos with
# GB_TRILINOS_COMPONENTS, LAPACK (cmake/GrainbridgeDependencies.cmake).
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/grainbridgeConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/grainbridgeConfig.cmake
  INSTALL_DESTINATION ${GB_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/grainbridgeConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/grainbridgeConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/grainbridgeConfigVersion.cmake
        DESTINATION ${GB_INSTALL_CMAKEDIR})
