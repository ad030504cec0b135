# The Python modules of sample robots (dyngen_add_python_module) and their pytest suite: every
# binding against the C++ function it wraps (bitwise, through a shared library of the explicit
# instantiations called with ctypes), stacked states against single calls, shape and dtype
# errors, the metadata, the runtime's algorithms, and the Python examples of docs/guide.md.
#
# scripts/packages.txt installs what they need, and CI runs them; without it (pybind11, the
# Python headers, NumPy, pytest, matplotlib) they are left out, the configure says so, and the
# CTest test python.missing_packages reports them as skipped.
dyngen_find_python(QUIET)
set(missing)
if(NOT TARGET Python3::NumPy OR NOT TARGET Python3::Module)
  list(APPEND missing "Python 3 with its headers and NumPy (python3-dev python3-numpy)")
elseif(NOT TARGET pybind11::module)
  list(APPEND missing "pybind11 (pybind11-dev)")
else()
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, matplotlib"
                  RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
  if(NOT status EQUAL 0)
    list(APPEND missing "pytest and matplotlib for ${Python3_EXECUTABLE} (python3-pytest "
                        "python3-matplotlib)")
  endif()
endif()
if(missing)
  list(JOIN missing "" missing)
  set(advice "Install the Debian packages listed in scripts/packages.txt (scripts/bootstrap.sh does).")
  message(WARNING "The Python tests in tests/python need ${missing}, not found. They are left "
                  "out (CTest reports python.missing_packages as skipped). ${advice}")
  add_test(NAME python.missing_packages
    COMMAND ${CMAKE_COMMAND} -E echo
            "dyngen python tests SKIPPED: not found at configure time: ${missing}. ${advice}")
  set_tests_properties(python.missing_packages PROPERTIES
    SKIP_REGULAR_EXPRESSION "dyngen python tests SKIPPED" LABELS fast)
  set(DYNGEN_PYTHON_TESTS OFF PARENT_SCOPE)
  return()
endif()
set(DYNGEN_PYTHON_TESTS ON PARENT_SCOPE)

set(python_modules ${CMAKE_BINARY_DIR}/python)

# The Panda: every function; the planar arm with a parameter vector: the `params` overloads; the
# four-bar: named frames (their stacked poses and Jacobians) and loop closures, with only some
# functions (a module of a subset compiles: no simulation, no identification, no dynamic
# manipulability).
dyngen_add_python_module(python_panda ROBOT ${PROJECT_SOURCE_DIR}/robots/panda.yaml
                         MODULE_DIR ${python_modules})
dyngen_add_python_module(python_planar2_params ROBOT ${PROJECT_SOURCE_DIR}/robots/planar2.yaml
                         NAME planar2_params SYMBOLIC_PARAMS MODULE_DIR ${python_modules})
set(four_bar_functions jacobian frame_poses frame_jacobians frame_jacobians_dot_qd loop_residual
    loop_jacobian loop_jacobian_dot_qd)
dyngen_add_python_module(python_four_bar ROBOT ${PROJECT_SOURCE_DIR}/robots/four_bar.yaml
                         FUNCTIONS ${four_bar_functions} MODULE_DIR ${python_modules})
set(python_targets python_panda python_planar2_params python_four_bar)
foreach(module IN LISTS python_targets)
  target_link_libraries(${module} PRIVATE dyngen_warnings)  # the bindings stay -Wall -Wextra clean
endforeach()
# -O0 for the modules and the reference libraries alike (the bitwise comparison wants one flag
# set: GCC folds constant sin/cos differently with optimisation): it compiles the Panda's module
# in two thirds of the -O1 time, and the tests' calls are few.
set(python_optimisation -O0)

# The C++ functions the bindings must equal: each model's explicit instantiations for double
# in a shared library, which the tests call by their mangled names.
function(dyngen_python_reference target robot name)
  dyngen_add_model(${target}_instances ROBOT ${robot} NAME ${name} SCALAR double ${ARGN})
  set_target_properties(${target}_instances PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target}_instances PRIVATE ${python_optimisation})
  add_library(${target} SHARED ${CMAKE_CURRENT_SOURCE_DIR}/reference_library.cpp)
  target_link_libraries(${target} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${target}_instances>")
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${name}_reference
                                             LIBRARY_OUTPUT_DIRECTORY ${python_modules})
endfunction()
dyngen_python_reference(python_panda_reference ${PROJECT_SOURCE_DIR}/robots/panda.yaml panda)
dyngen_python_reference(python_planar2_params_reference ${PROJECT_SOURCE_DIR}/robots/planar2.yaml
                        planar2_params SYMBOLIC_PARAMS)
dyngen_python_reference(python_four_bar_reference ${PROJECT_SOURCE_DIR}/robots/four_bar.yaml
                        four_bar FUNCTIONS ${four_bar_functions})
list(APPEND python_targets python_panda_reference python_planar2_params_reference
     python_four_bar_reference)

foreach(module IN ITEMS python_panda python_planar2_params python_four_bar)
  target_compile_options(${module} PRIVATE ${python_optimisation})
endforeach()
add_custom_target(python_modules ALL DEPENDS ${python_targets})

add_test(NAME python.pytest
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES
  ENVIRONMENT "PYTHONPATH=${python_modules};DYNGEN_PYTHON_MODULES=${python_modules};DYNGEN_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg"
  LABELS fast)
