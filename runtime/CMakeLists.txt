# dyngen_runtime: numeric algorithms over a Chain or a generated model. Eigen only, no GiNaC.
file(GLOB DYNGEN_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dyngen_runtime ${DYNGEN_RUNTIME_SOURCES})
add_library(dyngen::runtime ALIAS dyngen_runtime)
target_include_directories(dyngen_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# Its headers are C++17 (std::optional, if constexpr): so is everything that includes them.
target_compile_features(dyngen_runtime PUBLIC cxx_std_17)
target_link_libraries(dyngen_runtime PUBLIC Eigen3::Eigen
                      PRIVATE $<BUILD_INTERFACE:dyngen_warnings> $<BUILD_INTERFACE:dyngen_optimisation>)
# Eigen's headers parsed once for the library (rnea.cpp: 6.6 s, 3.8 s with the precompiled
# header).
target_precompile_headers(dyngen_runtime PRIVATE <Eigen/Dense> <string> <vector>)
set_target_properties(dyngen_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(dyngen_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)

# dyngen-plot: manipulability ellipses of a planar arm along a joint-space line, as SVG
# (dyngen/ellipse_svg.hpp). dyngen's own tool: not built by default under add_subdirectory().
if(PROJECT_IS_TOP_LEVEL)
  add_executable(dyngen-plot tools/dyngen_plot.cpp)
else()
  add_executable(dyngen-plot EXCLUDE_FROM_ALL tools/dyngen_plot.cpp)
endif()
target_link_libraries(dyngen-plot PRIVATE dyngen_runtime dyngen_warnings dyngen_optimisation)
set_target_properties(dyngen-plot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
