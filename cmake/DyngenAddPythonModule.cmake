# dyngen_add_python_module: generate a robot model at build time and build it as a Python
# extension module (pybind11, NumPy), `import <name>`.
#
#   dyngen_add_python_module(<target> ROBOT <robot.yaml|robot.urdf>
#                            [NAME <name>]          # the module and model name; default: the
#                                                   # robot file's stem
#                            [MODULE_DIR <dir>]     # where <name>.cpython-*.so goes; default:
#                                                   # ${CMAKE_CURRENT_BINARY_DIR}
#                            [NAMESPACE <ns>] [OUTPUT_DIR <dir>] [FUNCTIONS <function>...]
#                            [FRAMES <frame>...|all|none] [OVERLAY <overlay.yaml>]
#                            [SYMBOLIC_PARAMS] [OPTIONS <dyngen option>...])
#
# The model is generated as by dyngen_add_model (same arguments, which it forwards, with
# PYTHON: dyngen --python), into <target>_model; the module compiles the generated
# <name>_python.cpp against it and links dyngen::runtime, and its type stubs <name>.pyi are
# copied next to it. Put MODULE_DIR on PYTHONPATH, or
# install the target's file, and run the interpreter dyngen_find_python() chose
# (${Python3_EXECUTABLE}): the one the module is built for.
#
# dyngen_find_python([QUIET]) finds, once per directory, Python 3 with its development files and
# NumPy and pybind11 (Debian: python3-dev python3-numpy pybind11-dev): an error if one is missing,
# or with QUIET nothing (then test TARGET Python3::NumPy and TARGET pybind11::module). Unless Python3_EXECUTABLE is
# set, it takes the first of `python3` on PATH and /usr/bin/python3 that imports NumPy: a
# python3 earlier on PATH (pyenv, a virtual environment) may lack NumPy, which Debian installs
# for /usr/bin/python3.
include_guard(GLOBAL)
include("${CMAKE_CURRENT_LIST_DIR}/DyngenAddModel.cmake")

macro(dyngen_find_python)
  if("${ARGV0}" STREQUAL "QUIET")
    set(_dyngen_python_required QUIET)
  else()
    set(_dyngen_python_required REQUIRED)
  endif()
  # Each looked for unless this directory has it already: a project may have found pybind11
  # (or Python) itself, without NumPy.
  if(NOT TARGET Python3::NumPy OR NOT TARGET Python3::Module)
    if(NOT Python3_EXECUTABLE)
      # The interpreter the project gave pybind11 (its classic mode) comes first.
      find_program(_dyngen_path_python NAMES python3 NO_CACHE)
      foreach(_dyngen_python IN ITEMS ${PYTHON_EXECUTABLE} ${_dyngen_path_python} /usr/bin/python3)
        execute_process(COMMAND "${_dyngen_python}" -c "import numpy"
                        RESULT_VARIABLE _dyngen_numpy OUTPUT_QUIET ERROR_QUIET)
        if(_dyngen_numpy EQUAL 0)
          set(Python3_EXECUTABLE "${_dyngen_python}" CACHE FILEPATH
              "The Python interpreter dyngen's Python modules are built for (it has NumPy)")
          break()
        endif()
      endforeach()
      unset(_dyngen_path_python)
      unset(_dyngen_python)
      unset(_dyngen_numpy)
    endif()
    find_package(Python3 3.7 ${_dyngen_python_required}
                 COMPONENTS Interpreter Development.Module NumPy)
  endif()
  # After Python 3 only: without it pybind11 looks for Python its old way, which fails hard.
  if(NOT TARGET pybind11::module AND TARGET Python3::Module AND TARGET Python3::NumPy)
    find_package(pybind11 2.6 CONFIG ${_dyngen_python_required})
  endif()
  # A pybind11 the project found earlier in its classic mode builds for PYTHON_EXECUTABLE: the
  # module must be for the interpreter that has NumPy, or it would not import there.
  if(TARGET pybind11::module AND PYTHON_EXECUTABLE AND Python3_EXECUTABLE)
    file(REAL_PATH "${PYTHON_EXECUTABLE}" _dyngen_classic)
    file(REAL_PATH "${Python3_EXECUTABLE}" _dyngen_numpy_python)
    if(NOT _dyngen_classic STREQUAL _dyngen_numpy_python)
      message(FATAL_ERROR
              "dyngen_find_python: pybind11 was found for ${PYTHON_EXECUTABLE}, but the "
              "interpreter with NumPy is ${Python3_EXECUTABLE}; find_package(Python3 COMPONENTS "
              "Interpreter Development.Module NumPy) before pybind11, or set "
              "-DPYTHON_EXECUTABLE=${Python3_EXECUTABLE}")
    endif()
    unset(_dyngen_classic)
    unset(_dyngen_numpy_python)
  endif()
  unset(_dyngen_python_required)
endmacro()

function(dyngen_add_python_module target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "ROBOT;NAME;MODULE_DIR" "")
  if(NOT arg_ROBOT)
    message(FATAL_ERROR "dyngen_add_python_module(${target}): ROBOT <robot.yaml|robot.urdf> is "
                        "required")
  endif()
  set(name "${arg_NAME}")
  if(NOT name)
    get_filename_component(name "${arg_ROBOT}" NAME_WE)
  endif()
  dyngen_find_python()
  dyngen_add_model(${target}_model ROBOT "${arg_ROBOT}" NAME ${name} PYTHON
                   ${arg_UNPARSED_ARGUMENTS})
  get_target_property(source ${target}_model DYNGEN_PYTHON_SOURCE)
  # NO_EXTRAS: no link-time optimisation (it doubles the build of a large model for little);
  # the module still gets hidden visibility and the interpreter's extension suffix.
  pybind11_add_module(${target} MODULE NO_EXTRAS "${source}")
  target_link_libraries(${target} PRIVATE ${target}_model dyngen::runtime Python3::NumPy)
  target_compile_features(${target} PRIVATE cxx_std_17)
  set(module_dir "${arg_MODULE_DIR}")
  if(NOT module_dir)
    set(module_dir "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  get_filename_component(module_dir "${module_dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  # "$<1:...>": the folder as given, also under a multi-config generator (no <config>/ in it).
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${name}
                                             LIBRARY_OUTPUT_DIRECTORY "$<1:${module_dir}>")
  # The type stubs next to the module, where editors and type checkers look for them.
  get_target_property(stub ${target}_model DYNGEN_PYTHON_STUB)
  add_custom_command(TARGET ${target} POST_BUILD
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different "${stub}"
                             "$<TARGET_FILE_DIR:${target}>/${name}.pyi"
                     VERBATIM)
endfunction()
