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
add_executable(dyngen::dyngen ALIAS dyngen)
target_link_libraries(dyngen PRIVATE dyngen_core CLI11::CLI11 dyngen_warnings)
# The executable finds its templates at <bin>/../share/dyngen/templates, in the build tree as
# after installation; no absolute path is compiled in. The copies are build outputs of their
# own, so that editing a template updates them (and regenerates the models that use them).
set_target_properties(dyngen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
file(GLOB DYNGEN_TEMPLATES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*)
set(DYNGEN_TEMPLATES ${DYNGEN_TEMPLATES} PARENT_SCOPE)
set(DYNGEN_TEMPLATE_COPIES)
foreach(template IN LISTS DYNGEN_TEMPLATES)
  get_filename_component(template_name ${template} NAME)
  set(copy ${PROJECT_BINARY_DIR}/share/dyngen/templates/${template_name})
  add_custom_command(OUTPUT ${copy}
    COMMAND ${CMAKE_COMMAND} -E copy ${template} ${copy}
    DEPENDS ${template}
    VERBATIM)
  list(APPEND DYNGEN_TEMPLATE_COPIES ${copy})
endforeach()
add_custom_target(dyngen_templates DEPENDS ${DYNGEN_TEMPLATE_COPIES})
add_dependencies(dyngen dyngen_templates)
set_property(GLOBAL PROPERTY DYNGEN_TEMPLATE_FILES ${DYNGEN_TEMPLATE_COPIES})
