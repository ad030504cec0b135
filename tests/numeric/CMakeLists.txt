# For every robot in robots/: generate its header at build time with the real dyngen executable,
# then check every generated function against the runtime's Newton-Euler checker.
file(GLOB DYNGEN_SAMPLE_ROBOTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/*.yaml)
file(GLOB DYNGEN_TEMPLATE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*)
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)

foreach(robot_file IN LISTS DYNGEN_SAMPLE_ROBOTS)
  get_filename_component(robot ${robot_file} NAME_WE)
  set(header ${generated_dir}/${robot}.hpp)
  add_custom_command(
    OUTPUT ${header}
    COMMAND $<TARGET_FILE:dyngen> ${robot_file} -o ${generated_dir} --quiet
    DEPENDS dyngen ${robot_file} ${DYNGEN_TEMPLATE_FILES}
    COMMENT "dyngen: generating ${robot}.hpp"
    VERBATIM)
  add_executable(test_generated_${robot} generated_model_test.cpp ${header})
  target_include_directories(test_generated_${robot} PRIVATE ${generated_dir})
  target_compile_definitions(test_generated_${robot} PRIVATE
    DYNGEN_MODEL_HEADER="${robot}.hpp"
    DYNGEN_MODEL_NAMESPACE=${robot}
    DYNGEN_ROBOT_FILE="${robot_file}")
  target_link_libraries(test_generated_${robot} PRIVATE dyngen_test_support GTest::gtest_main)
  gtest_discover_tests(test_generated_${robot} TEST_PREFIX "${robot}." DISCOVERY_TIMEOUT 60)

  # The generated code must build warning-free as C++11 under the contract's host flags.
  add_library(header_compile_check_${robot} OBJECT header_compile_check.cpp ${header})
  target_include_directories(header_compile_check_${robot} PRIVATE ${generated_dir})
  target_compile_definitions(header_compile_check_${robot} PRIVATE
    DYNGEN_MODEL_HEADER="${robot}.hpp" DYNGEN_MODEL_NAMESPACE=${robot})
  set_target_properties(header_compile_check_${robot} PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
  target_compile_options(header_compile_check_${robot} PRIVATE
    -O2 -Wall -Wextra -Wpedantic -Wconversion -Werror)
  add_dependencies(test_generated_${robot} header_compile_check_${robot})
endforeach()
