# A project that uses dyngen the way its users do: it generates a model at build time with
# dyngen_add_model and checks it against dyngen's runtime Newton-Euler. tests/consumer/
# CMakeLists.txt of dyngen runs it twice: against an installed dyngen (find_package) and with
# dyngen as a subdirectory.
cmake_minimum_required(VERSION 3.25)
project(dyngen_consumer LANGUAGES CXX)

set(DYNGEN_CONSUMER_MODE "package" CACHE STRING "How to get dyngen: package or subdirectory")
if(DYNGEN_CONSUMER_MODE STREQUAL "subdirectory")
  # DYNGEN_SOURCE_DIR: dyngen's source tree.
  add_subdirectory(${DYNGEN_SOURCE_DIR} dyngen)
else()
  find_package(dyngen 0.1 CONFIG REQUIRED)
endif()

# The whole model, header only, with the Eigen adaptor, in a namespace of our own.
dyngen_add_model(arm_model ROBOT robot/arm.yaml NAME arm NAMESPACE consumer::arm EIGEN)
add_executable(check_model check_model.cpp)
target_link_libraries(check_model PRIVATE arm_model dyngen::runtime)
target_compile_features(check_model PRIVATE cxx_std_17)

# Three functions compiled once for float and double in a static library.
dyngen_add_model(arm_compiled ROBOT robot/arm.yaml NAME arm_compiled SCALAR float double
                 FUNCTIONS mass_matrix gravity inverse_dynamics)
add_executable(check_compiled check_compiled.cpp)
target_link_libraries(check_compiled PRIVATE arm_compiled dyngen::runtime)
target_compile_features(check_compiled PRIVATE cxx_std_17)

# The model as a Python module, through the package's dyngen_add_python_module (package mode:
# run_consumer.cmake sets DYNGEN_CONSUMER_PYTHON; check_python.py tests it).
if(DYNGEN_CONSUMER_PYTHON)
  dyngen_add_python_module(arm_python ROBOT robot/arm.yaml NAME arm_py
                           MODULE_DIR ${CMAKE_BINARY_DIR}/python)
  # Built by its own target (run_consumer.cmake): the touch test's rebuilds leave it out, which
  # keeps 10 s of compiling out of CI (its regeneration is the models' mechanism, tested there).
  set_target_properties(arm_python PROPERTIES EXCLUDE_FROM_ALL ON)
  file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/python_interpreter.txt CONTENT "${Python3_EXECUTABLE}")
endif()

# Depends on no model: editing the robot file must not rebuild it.
add_executable(unrelated unrelated.cpp)

enable_testing()
add_test(NAME check_model COMMAND check_model)
add_test(NAME check_compiled COMMAND check_compiled)
