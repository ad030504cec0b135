find_package(GTest REQUIRED)
include(GoogleTest)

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
gtest_discover_tests(test_model TEST_PREFIX "model." WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# Unit tests of the runtime (Newton-Euler checker against the seeds' closed forms).
file(GLOB DYNGEN_RUNTIME_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/runtime_*.cpp)
add_executable(test_runtime ${DYNGEN_RUNTIME_TESTS})
target_link_libraries(test_runtime PRIVATE dyngen_test_support GTest::gtest_main dyngen_warnings)
gtest_discover_tests(test_runtime TEST_PREFIX "runtime." WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# Unit tests of the symbolic layer (exact checks against the seeds).
file(GLOB DYNGEN_SYMBOLIC_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/symbolic_*.cpp)
if(DYNGEN_SYMBOLIC_TESTS)
  add_executable(test_symbolic ${DYNGEN_SYMBOLIC_TESTS})
  target_link_libraries(test_symbolic PRIVATE dyngen_test_support GTest::gtest_main dyngen_warnings)
  gtest_discover_tests(test_symbolic TEST_PREFIX "symbolic." WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endif()

# Command-line behaviour: error paths, exit codes, nothing written on failure.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()

# generated/ is current and generation is deterministic.
add_subdirectory(golden)

# Every generated function of every sample robot against the Newton-Euler checker.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/numeric/CMakeLists.txt)
  add_subdirectory(numeric)
endif()
add_subdirectory(peers)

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
