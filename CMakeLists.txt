cmake_minimum_required(VERSION 3.25)
project(dyngen VERSION 0.1.0 DESCRIPTION "Symbolic code generator for closed-form robot models"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DYNGEN_BUILD_TESTS "Build the dyngen test suite" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(DyngenWarnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(runtime)
add_subdirectory(generator)

if(DYNGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Benchmarks against the peer libraries: never built by default, never CTest tests.
add_subdirectory(bench EXCLUDE_FROM_ALL)
