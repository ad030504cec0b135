# For every robot in robots/: generate its header at build time with the real dyngen executable,
# then check every generated function against the runtime's Newton-Euler checker.
file(GLOB DYNGEN_SAMPLE_ROBOTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/*.yaml)
file(GLOB DYNGEN_TEMPLATE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*)

# Each robot twice: with numeric parameters (the default) and with --symbolic-params
# --christoffel, whose functions read the parameter vector from an argument; the same checks run
# on both, and the second variant's extra functions have their own.
function(dyngen_numeric_tests robot robot_file variant)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/generated${variant})
  set(header ${dir}/${robot}.hpp)
  set(flags)
  set(defines)
  if(variant STREQUAL "_params")
    set(flags --symbolic-params --christoffel)
    set(defines DYNGEN_SYMBOLIC_PARAMS=1 DYNGEN_CHRISTOFFEL=1)
  endif()
  # The YAML robots also get the Eigen adaptor (<robot>_eigen.hpp), checked against the header.
  set(eigen_header)
  if(variant STREQUAL "" OR variant STREQUAL "_params")
    list(APPEND flags --eigen)
    set(eigen_header ${dir}/${robot}_eigen.hpp)
    list(APPEND defines DYNGEN_EIGEN_HEADER="${robot}_eigen.hpp")
  endif()
  # _overlay: a URDF with the overlay <robot>_overlay.yaml next to it (motors, friction, payload).
  set(overlay)
  if(variant STREQUAL "_overlay")
    get_filename_component(robot_dir ${robot_file} DIRECTORY)
    set(overlay ${robot_dir}/${robot}_overlay.yaml)
    set(flags --overlay ${overlay})
    set(defines DYNGEN_OVERLAY_FILE="${overlay}")
  endif()
  # _urdf: the same suite on the URDFs in robots/urdf/ (read by dyngen's URDF importer).
  string(REPLACE ";" " " variant_text "${flags}")
  if(variant_text)
    set(variant_text "(${variant_text}) ")
  endif()
  add_custom_command(
    OUTPUT ${header} ${eigen_header}
    COMMAND $<TARGET_FILE:dyngen> ${robot_file} -o ${dir} --quiet ${flags}
    DEPENDS dyngen ${robot_file} ${overlay} ${DYNGEN_TEMPLATE_FILES}
    COMMENT "dyngen: generating ${variant_text}${robot}.hpp"
    VERBATIM)
  set(test test_generated${variant}_${robot})
  add_executable(${test} generated_model_test.cpp ${header})
  target_include_directories(${test} PRIVATE ${dir})
  target_compile_definitions(${test} PRIVATE
    DYNGEN_MODEL_HEADER="${robot}.hpp"
    DYNGEN_MODEL_NAMESPACE=${robot}
    DYNGEN_ROBOT_FILE="${robot_file}" ${defines})
  target_link_libraries(${test} PRIVATE dyngen_test_support GTest::gtest_main)
  string(REPLACE "_" "" prefix_variant "${variant}")
  if(prefix_variant)
    set(prefix_variant ".${prefix_variant}")
  endif()
  gtest_discover_tests(${test} TEST_PREFIX "${robot}${prefix_variant}." DISCOVERY_TIMEOUT 60)

  # The generated code must build warning-free as C++11 under the contract's host flags.
  set(check header_compile_check${variant}_${robot})
  add_library(${check} OBJECT header_compile_check.cpp ${header})
  target_include_directories(${check} PRIVATE ${dir})
  target_compile_definitions(${check} PRIVATE
    DYNGEN_MODEL_HEADER="${robot}.hpp" DYNGEN_MODEL_NAMESPACE=${robot} ${defines})
  set_target_properties(${check} PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
  target_compile_options(${check} PRIVATE -O2 -Wall -Wextra -Wpedantic -Wconversion -Werror)
  add_dependencies(${test} ${check})

  if(NOT variant STREQUAL "_params")
    set(identification test_identification${variant}_${robot})
    add_executable(${identification} identification_test.cpp ${header})
    target_include_directories(${identification} PRIVATE ${dir})
    target_compile_definitions(${identification} PRIVATE
      DYNGEN_MODEL_HEADER="${robot}.hpp"
      DYNGEN_MODEL_NAMESPACE=${robot}
      DYNGEN_ROBOT_FILE="${robot_file}" ${defines})
    target_link_libraries(${identification} PRIVATE dyngen_test_support GTest::gtest_main)
    gtest_discover_tests(${identification} TEST_PREFIX "${robot}${prefix_variant}."
                         DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

foreach(robot_file IN LISTS DYNGEN_SAMPLE_ROBOTS)
  get_filename_component(robot ${robot_file} NAME_WE)
  dyngen_numeric_tests(${robot} ${robot_file} "")
  dyngen_numeric_tests(${robot} ${robot_file} "_params")
endforeach()
file(GLOB DYNGEN_SAMPLE_URDFS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/urdf/*.urdf)
foreach(robot_file IN LISTS DYNGEN_SAMPLE_URDFS)
  get_filename_component(robot ${robot_file} NAME_WE)
  dyngen_numeric_tests(${robot} ${robot_file} "_urdf")
  get_filename_component(robot_dir ${robot_file} DIRECTORY)
  if(EXISTS ${robot_dir}/${robot}_overlay.yaml)
    dyngen_numeric_tests(${robot} ${robot_file} "_overlay")
  endif()
endforeach()
