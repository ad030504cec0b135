cmake_minimum_required(VERSION 3.25)
project(dyngen VERSION 0.1.0 DESCRIPTION "Symbolic code generator for closed-form robot models"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Release by default, but never impose it on a project that add_subdirectory()s dyngen.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Tests and benchmarks are dyngen's own: a project that add_subdirectory()s dyngen gets only
# the generator, the runtime and dyngen_add_model.
option(DYNGEN_BUILD_TESTS "Build the dyngen test suite" ${PROJECT_IS_TOP_LEVEL})

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(DyngenWarnings)
include(DyngenAddModel)
include(DyngenAddPythonModule)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(runtime)
add_subdirectory(generator)

if(DYNGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Benchmarks against the peer libraries: never built by default, never CTest tests.
if(PROJECT_IS_TOP_LEVEL)
  add_subdirectory(bench EXCLUDE_FROM_ALL)
endif()

# cmake --install: bin/dyngen (and bin/dyngen-plot), share/dyngen/templates, the runtime's headers and library, and
# the CMake package (lib/cmake/dyngen) with dyngen::dyngen, dyngen::runtime, dyngen_add_model.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(DYNGEN_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/dyngen)
set(DYNGEN_INSTALL_TEMPLATE_DIR ${CMAKE_INSTALL_DATADIR}/dyngen/templates)
install(TARGETS dyngen EXPORT dyngenTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(PROJECT_IS_TOP_LEVEL)
  install(TARGETS dyngen-plot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(TARGETS dyngen_runtime EXPORT dyngenTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY runtime/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES ${DYNGEN_TEMPLATES} DESTINATION ${DYNGEN_INSTALL_TEMPLATE_DIR})
install(EXPORT dyngenTargets NAMESPACE dyngen:: DESTINATION ${DYNGEN_INSTALL_CMAKE_DIR})
configure_package_config_file(cmake/dyngenConfig.cmake.in
  ${PROJECT_BINARY_DIR}/dyngenConfig.cmake
  INSTALL_DESTINATION ${DYNGEN_INSTALL_CMAKE_DIR}
  PATH_VARS DYNGEN_INSTALL_TEMPLATE_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/dyngenConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/dyngenConfig.cmake ${PROJECT_BINARY_DIR}/dyngenConfigVersion.cmake
  cmake/DyngenAddModel.cmake cmake/DyngenAddPythonModule.cmake DESTINATION ${DYNGEN_INSTALL_CMAKE_DIR})
