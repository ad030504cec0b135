# The generator: robot files -> exact symbolic model -> C++ headers. GiNaC lives here only.
# One library per layer, each linking only the layers below it, so that an upward call does not
# link (the readers' fuzzers link the model layer alone):
#   dyngen_model     robot files -> exact RobotModel (YAML, URDF, checks, exact 3x3 algebra)
#   dyngen_symbolic  RobotModel -> symbols, programs, closed forms (the Derivation)
#   dyngen_emit      Derivation -> header, Eigen adaptor, instantiations, report
#   dyngen (cli/)    the command line
# cmake/DyngenLayers.cmake also refuses an #include of a higher layer at configure time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac cln)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)

include(DyngenLayers)
dyngen_check_layers(${CMAKE_CURRENT_SOURCE_DIR} model symbolic emit cli)

function(dyngen_generator_layer name directory)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${directory}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PUBLIC DYNGEN_VERSION="${PROJECT_VERSION}")
  target_link_libraries(${name} PRIVATE dyngen_warnings dyngen_optimisation)
  # GiNaC's and fmt's headers are a third of a generator file's compile time: parsed once per
  # library (kinematics.cpp: 3.1 s, 1.8 s with the precompiled header).
  target_precompile_headers(${name} PRIVATE <ginac/ginac.h> <fmt/format.h> <map> <string>
                            <vector>)
endfunction()

dyngen_generator_layer(dyngen_model model)
target_link_libraries(dyngen_model PUBLIC PkgConfig::GINAC fmt::fmt yaml-cpp PRIVATE PkgConfig::URDFDOM)
dyngen_generator_layer(dyngen_symbolic symbolic)
target_link_libraries(dyngen_symbolic PUBLIC dyngen_model)
dyngen_generator_layer(dyngen_emit emit)
target_link_libraries(dyngen_emit PUBLIC dyngen_symbolic)
# Everything but the command line, for the tests.
add_library(dyngen_core INTERFACE)
target_link_libraries(dyngen_core INTERFACE dyngen_emit)

add_executable(dyngen cli/main.cpp)
add_executable(dyngen::dyngen ALIAS dyngen)
target_link_libraries(dyngen PRIVATE dyngen_emit CLI11::CLI11 dyngen_warnings dyngen_optimisation)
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
