# The generator: robot files -> exact symbolic model -> C++ headers. GiNaC lives here only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac cln)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)

file(GLOB DYNGEN_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/symbolic/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/emit/*.cpp)
add_library(dyngen_core STATIC ${DYNGEN_CORE_SOURCES})
target_include_directories(dyngen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dyngen_core PUBLIC PkgConfig::GINAC fmt::fmt yaml-cpp PRIVATE PkgConfig::URDFDOM dyngen_warnings)
target_compile_definitions(dyngen_core PUBLIC DYNGEN_VERSION="${PROJECT_VERSION}")

add_executable(dyngen cli/main.cpp)
target_link_libraries(dyngen PRIVATE dyngen_core CLI11::CLI11 dyngen_warnings)
# The executable finds its templates at <bin>/../share/dyngen/templates, in the build tree as
# after installation; no absolute path is compiled in.
set_target_properties(dyngen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(DYNGEN_TEMPLATE_BUILD_DIR ${CMAKE_BINARY_DIR}/share/dyngen/templates)
file(GLOB DYNGEN_TEMPLATES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*)
add_custom_command(TARGET dyngen POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${DYNGEN_TEMPLATE_BUILD_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${DYNGEN_TEMPLATES} ${DYNGEN_TEMPLATE_BUILD_DIR}
  VERBATIM)

include(GNUInstallDirs)
install(TARGETS dyngen RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${DYNGEN_TEMPLATES} DESTINATION ${CMAKE_INSTALL_DATADIR}/dyngen/templates)
