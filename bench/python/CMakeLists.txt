# The Python benchmark's two builds of the Panda (bench/run_python_bench.sh configures this
# project against an installed dyngen): the Python module, and a C++ program that times the same
# generated functions in a loop. Both -O3 -march=native, with the compiler the project is
# configured with.
cmake_minimum_required(VERSION 3.25)
project(dyngen_python_bench LANGUAGES CXX)
find_package(dyngen CONFIG REQUIRED)
set(robot ${CMAKE_CURRENT_SOURCE_DIR}/../../robots/panda.yaml)
dyngen_add_python_module(panda_module ROBOT ${robot} NAME panda MODULE_DIR ${CMAKE_BINARY_DIR})
dyngen_add_model(panda_model ROBOT ${robot} NAME panda)
add_executable(cpp_loop cpp_loop.cpp)
target_link_libraries(cpp_loop PRIVATE panda_model)
target_compile_features(cpp_loop PRIVATE cxx_std_17)
foreach(target IN ITEMS panda_module cpp_loop)
  target_compile_options(${target} PRIVATE -O3 -march=native)
endforeach()
