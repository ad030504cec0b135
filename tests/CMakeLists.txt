find_package(GTest REQUIRED)
include(GoogleTest)

# The tests' own code (test executables and test-only libraries, everything defined under tests/)
# is compiled at -O1 in the optimizing configurations: it compiles about three times faster than
# at the -O3 of Release and runs fast enough, while the code under test keeps its flags (the
# runtime and the generator are defined outside tests/, bench/ too, and a target's own -O, such as
# the -O2 of the header checks in numeric/, comes after this one and wins). The firmware checks
# compile with their own cross flags at test time.
add_compile_options(
  "$<$<AND:$<CXX_COMPILER_ID:GNU,Clang>,$<CONFIG:Release,RelWithDebInfo,MinSizeRel>>:-O1>")

# Every test is in one of two tiers: `ctest -L fast` (unit, numeric, golden, command line, guide,
# style, fuzz regressions) and `ctest -L integration` (consumer projects, firmware, peers).
# gtest_discover_tests() calls pass PROPERTIES LABELS; dyngen_label_tests(<label>), called at the
# end of a directory, gives <label> to its add_test() tests that have neither tier yet.
function(dyngen_label_tests label)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(test IN LISTS tests)
    get_test_property(${test} LABELS labels)
    if(NOT labels MATCHES "(^|;)(fast|integration)(;|$)")
      set_property(TEST ${test} APPEND PROPERTY LABELS ${label})
    endif()
  endforeach()
endfunction()

# Shared test helpers (e.g. converting an exact RobotModel into the runtime's numeric Chain).
file(GLOB DYNGEN_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(dyngen_test_support STATIC ${DYNGEN_TEST_SUPPORT_SOURCES})
target_include_directories(dyngen_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dyngen_test_support PUBLIC dyngen_core dyngen_runtime GTest::gtest PRIVATE dyngen_warnings)
target_compile_definitions(dyngen_test_support PUBLIC DYNGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Unit tests of the generator's model layer (parsing, validation, geometry).
file(GLOB DYNGEN_MODEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/model_*.cpp)
add_executable(test_model ${DYNGEN_MODEL_TESTS})
target_link_libraries(test_model PRIVATE dyngen_test_support GTest::gtest_main dyngen_warnings)
gtest_discover_tests(test_model TEST_PREFIX "model." WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS fast)

# Unit tests of the runtime (Newton-Euler checker against the book's closed forms, Siciliano et al., Ch. 7).
file(GLOB DYNGEN_RUNTIME_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/runtime_*.cpp)
add_executable(test_runtime ${DYNGEN_RUNTIME_TESTS})
target_link_libraries(test_runtime PRIVATE dyngen_test_support GTest::gtest_main dyngen_warnings)
gtest_discover_tests(test_runtime TEST_PREFIX "runtime." WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS fast)

# The runtime's algorithms over a model (dyngen/model.hpp), one executable per file
# (unit/algorithms_<topic>_test.cpp): they need only the runtime and the checked-in generated
# headers (#include "generated/panda.hpp"), not the generator.
file(GLOB DYNGEN_ALGORITHM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/algorithms_*_test.cpp)
foreach(test_source IN LISTS DYNGEN_ALGORITHM_TESTS)
  get_filename_component(test_name ${test_source} NAME_WE)
  string(REGEX REPLACE "^algorithms_(.*)_test$" "\\1" topic ${test_name})
  add_executable(test_algorithms_${topic} ${test_source})
  target_include_directories(test_algorithms_${topic} PRIVATE ${PROJECT_SOURCE_DIR}
                             ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_algorithms_${topic} PRIVATE dyngen_runtime GTest::gtest_main
                        dyngen_warnings)
  gtest_discover_tests(test_algorithms_${topic} TEST_PREFIX "algorithms.${topic}."
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS fast)
endforeach()

# The guide's examples (examples/*.cpp, shown verbatim in docs/guide.md): built against the
# runtime and the checked-in generated headers, run (each exits non-zero if its result is wrong),
# and compared with the copies in the guide.
file(GLOB DYNGEN_EXAMPLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.cpp)
foreach(example IN LISTS DYNGEN_EXAMPLES)
  get_filename_component(example_name ${example} NAME_WE)
  add_executable(example_${example_name} ${example})
  target_include_directories(example_${example_name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(example_${example_name} PRIVATE dyngen_runtime dyngen_warnings)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/guide)
  add_test(NAME guide.example.${example_name} COMMAND example_${example_name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/guide)
endforeach()
add_test(NAME guide.examples_match_the_guide
  COMMAND ${CMAKE_COMMAND} -DGUIDE=${PROJECT_SOURCE_DIR}/docs/guide.md -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/guide/check_guide_examples.cmake)

# Unit tests of the symbolic layer (exact checks against the book's worked models).
file(GLOB DYNGEN_SYMBOLIC_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/symbolic_*.cpp)
if(DYNGEN_SYMBOLIC_TESTS)
  add_executable(test_symbolic ${DYNGEN_SYMBOLIC_TESTS})
  target_link_libraries(test_symbolic PRIVATE dyngen_test_support GTest::gtest_main dyngen_warnings)
  gtest_discover_tests(test_symbolic TEST_PREFIX "symbolic." WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS fast)
endif()

# Command-line behaviour: error paths, exit codes, nothing written on failure.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()

# generated/ is current and generation is deterministic.
add_subdirectory(golden)
add_subdirectory(python)

# dyngen used from another CMake project (tests/consumer/): through an installed package, as a
# subdirectory, and regeneration when the robot file is touched.
set(DYNGEN_CONSUMER_ARGS -DDYNGEN_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
add_test(NAME consumer.find_package
  COMMAND ${CMAKE_COMMAND} -DMODE=package -DDYNGEN_BUILD_DIR=${PROJECT_BINARY_DIR}
          -DPYTHON=${DYNGEN_PYTHON_TESTS}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_package ${DYNGEN_CONSUMER_ARGS})
add_test(NAME consumer.touch_robot_regenerates
  COMMAND ${CMAKE_COMMAND} -DMODE=touch -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_package
          ${DYNGEN_CONSUMER_ARGS})
add_test(NAME consumer.bad_usage
  COMMAND ${CMAKE_COMMAND} -DMODE=bad_usage -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_package
          ${DYNGEN_CONSUMER_ARGS})
add_test(NAME consumer.add_subdirectory
  COMMAND ${CMAKE_COMMAND} -DMODE=subdirectory
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_subdirectory ${DYNGEN_CONSUMER_ARGS})
set_tests_properties(consumer.find_package PROPERTIES FIXTURES_SETUP consumer_package)
set_tests_properties(consumer.touch_robot_regenerates consumer.bad_usage PROPERTIES
  FIXTURES_REQUIRED consumer_package)
# The subdirectory build compiles the generator again (without flags, as a project that sets no
# build type does: see run_consumer.cmake).
# The longest test: COST makes CTest start it first, also on a fresh build without cost data,
# so that the others run beside it.
set_tests_properties(consumer.add_subdirectory PROPERTIES TIMEOUT 1500 COST 10000)
set_tests_properties(consumer.find_package consumer.touch_robot_regenerates consumer.bad_usage
                     consumer.add_subdirectory PROPERTIES LABELS integration)

# Every generated function of every sample robot against the Newton-Euler checker.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/numeric/CMakeLists.txt)
  add_subdirectory(numeric)
endif()
# The _urdf and _tree models of numeric/ against MuJoCo, DART and KDL (left out, and reported as
# skipped, without the libraries).
add_subdirectory(peers)

# The generated headers on firmware targets: Cortex-M4F compile, symbols, size and stack; float
# accuracy on emulated ARM (skipped, saying so, without the cross tools).
add_subdirectory(firmware)

# Sources follow .clang-format (generated/ is printed by dyngen's own printer and exempt).
find_program(DYNGEN_CLANG_FORMAT clang-format)
if(DYNGEN_CLANG_FORMAT)
  file(GLOB_RECURSE DYNGEN_FORMATTED_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/generator/*.cpp ${PROJECT_SOURCE_DIR}/generator/*.hpp
    ${PROJECT_SOURCE_DIR}/runtime/*.cpp ${PROJECT_SOURCE_DIR}/runtime/*.hpp
    ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp)
  add_test(NAME style.clang_format
    COMMAND ${DYNGEN_CLANG_FORMAT} --dry-run --Werror ${DYNGEN_FORMATTED_SOURCES})
endif()
add_subdirectory(fuzz)

# No test outside the two tiers (the placeholders of executables not built yet aside, which fail
# on their own): `ctest -N -LE` lists the tests with neither label.
add_test(NAME style.every_test_has_a_tier
  COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${PROJECT_BINARY_DIR} -N -LE "^(fast|integration)$"
          -E "_NOT_BUILT$")
set_tests_properties(style.every_test_has_a_tier PROPERTIES
  PASS_REGULAR_EXPRESSION "Total Tests: 0\n" LABELS fast)
dyngen_label_tests(fast)
