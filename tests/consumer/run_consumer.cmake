# Builds and runs the consumer project (this folder) as a user would, one MODE per CTest test:
#   package      installs the dyngen build (DYNGEN_BUILD_DIR) into a temporary prefix, then
#                configures the consumer with find_package(dyngen CONFIG) against it
#   subdirectory the consumer add_subdirectory()s dyngen's sources (DYNGEN_SOURCE_DIR),
#                configured without a build type, and builds its own targets
#   touch        (after package) touching robot/arm.yaml regenerates both models and rebuilds
#                exactly the targets that include them, not `unrelated`
#   bad_usage    (after package) wrong dyngen_add_model calls fail at configure time with a
#                message naming the problem; a bad robot file fails the build with dyngen's
#                located message and leaves no header
# Each builds in WORK_DIR from a copy of this folder (so that the test may touch its robot
# file), runs check_model and check_compiled, and fails with the build's or program's output.
cmake_minimum_required(VERSION 3.25)
foreach(variable MODE WORK_DIR DYNGEN_SOURCE_DIR GENERATOR)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "run_consumer.cmake: -D${variable}=... is required")
  endif()
endforeach()
set(source ${WORK_DIR}/src)
set(build ${WORK_DIR}/build)
set(prefix ${WORK_DIR}/prefix)

function(run)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "OUTPUT" "COMMAND")
  execute_process(COMMAND ${arg_COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE out)
  if(NOT status EQUAL 0)
    list(JOIN arg_COMMAND " " shown)
    message(FATAL_ERROR "${MODE}: `${shown}` failed (${status}):\n${out}")
  endif()
  if(arg_OUTPUT)
    set(${arg_OUTPUT} "${out}" PARENT_SCOPE)
  endif()
endfunction()

function(run_checks)
  foreach(program check_model check_compiled)
    run(COMMAND ${build}/${program} OUTPUT out)
    message(STATUS "${out}")
  endforeach()
  if(EXISTS ${build}/python_interpreter.txt)  # the Python module was built (package mode)
    file(READ ${build}/python_interpreter.txt python)
    run(COMMAND ${python} ${source}/check_python.py ${build}/python OUTPUT out)
    message(STATUS "${out}")
  endif()
endfunction()

if(MODE STREQUAL "touch")
  if(NOT EXISTS ${build}/check_model)
    message(FATAL_ERROR "touch: no consumer build in ${build} (the package test makes it)")
  endif()
  run(COMMAND ${CMAKE_COMMAND} --build ${build} OUTPUT out)
  if(out MATCHES "dyngen: generating|Building CXX")
    message(FATAL_ERROR "touch: an up-to-date build did work:\n${out}")
  endif()
  # File times have a resolution of a second or better on the file systems the build uses; wait
  # so that the touched file is strictly newer than the outputs.
  execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
  file(TOUCH ${source}/robot/arm.yaml)
  run(COMMAND ${CMAKE_COMMAND} --build ${build} OUTPUT out)
  foreach(expected "dyngen: generating arm.hpp" "dyngen: generating arm_compiled.hpp"
                   "check_model.cpp.o" "check_compiled.cpp.o" "arm_compiled_instances.cpp.o")
    string(FIND "${out}" "${expected}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "touch: after touching robot/arm.yaml the build did not do "
                          "\"${expected}\":\n${out}")
    endif()
  endforeach()
  if(out MATCHES "unrelated")
    message(FATAL_ERROR "touch: `unrelated` (no model) was rebuilt:\n${out}")
  endif()
  run_checks()
  return()
endif()

if(MODE STREQUAL "bad_usage")
  if(NOT EXISTS ${prefix}/lib/cmake/dyngen/dyngenConfig.cmake)
    message(FATAL_ERROR "bad_usage: no installed dyngen in ${prefix} (the package test makes it)")
  endif()
  set(robot ${CMAKE_CURRENT_LIST_DIR}/robot/arm.yaml)
  set(find "find_package(dyngen CONFIG REQUIRED)")
  # case name | the project's calls | what the configure error must say
  set(cases
    "no_robot|${find}\ndyngen_add_model(m NAME arm)|ROBOT <robot.yaml|robot.urdf> is required"
    "missing_robot|${find}\ndyngen_add_model(m ROBOT nowhere.yaml)|nowhere.yaml does not exist"
    "bad_name|${find}\ndyngen_add_model(m ROBOT ${robot} NAME 2arm)|\"2arm\" is not a C++ identifier"
    "stem_not_identifier|${find}\nfile(COPY_FILE ${robot} \${CMAKE_CURRENT_SOURCE_DIR}/my-arm.yaml)\ndyngen_add_model(m ROBOT my-arm.yaml)|pass NAME <identifier>"
    "output_in_sources|${find}\ndyngen_add_model(m ROBOT ${robot} OUTPUT_DIR \${CMAKE_CURRENT_SOURCE_DIR}/gen)|is in the source tree"
    "unknown_argument|${find}\ndyngen_add_model(m ROBOT ${robot} SCALARS float)|unknown arguments SCALARS"
    "no_package|include(${prefix}/lib/cmake/dyngen/DyngenAddModel.cmake)\ndyngen_add_model(m ROBOT ${robot})|no dyngen::dyngen executable target")
  foreach(case IN LISTS cases)
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 calls)
    list(SUBLIST parts 2 -1 expected)
    list(JOIN expected "|" expected)
    set(dir ${WORK_DIR}/bad_usage/${name})
    file(REMOVE_RECURSE ${dir})
    string(REPLACE "\\n" "\n" calls "${calls}")
    file(WRITE ${dir}/src/CMakeLists.txt
         "cmake_minimum_required(VERSION 3.25)\nproject(bad LANGUAGES CXX)\n${calls}\n")
    execute_process(COMMAND ${CMAKE_COMMAND} -S ${dir}/src -B ${dir}/build -G ${GENERATOR}
                            -DCMAKE_PREFIX_PATH=${prefix}
                    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
    # CMake wraps long messages: compare with runs of white space as one space.
    string(REGEX REPLACE "[ \t\r\n]+" " " flat "${out}")
    string(FIND "${flat}" "${expected}" at)
    if(status EQUAL 0 OR at EQUAL -1)
      message(FATAL_ERROR "bad_usage.${name}: expected the configure to fail saying "
                          "\"${expected}\" (status ${status}):\n${out}")
    endif()
  endforeach()

  # A robot file with an error: configuring works, the build fails with the located message.
  set(dir ${WORK_DIR}/bad_usage/bad_robot)
  file(REMOVE_RECURSE ${dir})
  file(READ ${robot} text)
  string(REPLACE "mass: 10" "mass: -10" text "${text}")
  file(WRITE ${dir}/src/arm.yaml "${text}")
  file(WRITE ${dir}/src/main.cpp "#include \"arm.hpp\"\nint main() { return 0; }\n")
  file(WRITE ${dir}/src/CMakeLists.txt "cmake_minimum_required(VERSION 3.25)
project(bad LANGUAGES CXX)
${find}
dyngen_add_model(m ROBOT arm.yaml)
add_executable(main main.cpp)
target_link_libraries(main PRIVATE m)
")
  run(COMMAND ${CMAKE_COMMAND} -S ${dir}/src -B ${dir}/build -G ${GENERATOR}
              -DCMAKE_PREFIX_PATH=${prefix})
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${dir}/build
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(status EQUAL 0 OR NOT out MATCHES "arm\\.yaml:[0-9]+:[0-9]+: error: joints\\[1\\]\\.link\\.mass")
    message(FATAL_ERROR "bad_usage.bad_robot: expected the build to fail with dyngen's message "
                        "(status ${status}):\n${out}")
  endif()
  file(GLOB_RECURSE written ${dir}/build/dyngen/*)
  if(written)
    message(FATAL_ERROR "bad_usage.bad_robot: a failed generation left files: ${written}")
  endif()
  return()
endif()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
file(COPY ${CMAKE_CURRENT_LIST_DIR}/ DESTINATION ${source} PATTERN run_consumer.cmake EXCLUDE)
set(configure ${CMAKE_COMMAND} -S ${source} -B ${build} -G ${GENERATOR})
# What a plain `cmake --build` makes, or in subdirectory mode the consumer's own targets (which
# pull in the generator and the runtime they need).
set(build_targets)
if(MODE STREQUAL "package")
  if(NOT DEFINED DYNGEN_BUILD_DIR)
    message(FATAL_ERROR "package: -DDYNGEN_BUILD_DIR=... is required")
  endif()
  run(COMMAND ${CMAKE_COMMAND} --install ${DYNGEN_BUILD_DIR} --prefix ${prefix})
  foreach(installed bin/dyngen share/dyngen/templates/model.hpp.in include/dyngen/rnea.hpp
                    lib/cmake/dyngen/dyngenConfig.cmake lib/cmake/dyngen/dyngenConfigVersion.cmake)
    if(NOT EXISTS ${prefix}/${installed})
      message(FATAL_ERROR "package: cmake --install did not install ${installed}")
    endif()
  endforeach()
  # Only the prefix: the consumer must not see dyngen's build or source tree.
  # PYTHON: tests/python found what a Python module needs (the consumer then builds one).
  list(APPEND configure -DCMAKE_BUILD_TYPE=Release -DDYNGEN_CONSUMER_MODE=package
       -DCMAKE_PREFIX_PATH=${prefix} -DDYNGEN_CONSUMER_PYTHON=${PYTHON})
elseif(MODE STREQUAL "subdirectory")
  # The generator is compiled again here, as part of the consumer. A project that sets no build
  # type is a real configuration (dyngen must not impose Release on it: see the top-level
  # CMakeLists.txt) and compiles it without flags, several times faster than at Release's -O3,
  # which the package test covers already.
  list(APPEND configure -DCMAKE_BUILD_TYPE= -DDYNGEN_CONSUMER_MODE=subdirectory
       -DDYNGEN_SOURCE_DIR=${DYNGEN_SOURCE_DIR})
  set(build_targets --target check_model check_compiled)
else()
  message(FATAL_ERROR "run_consumer.cmake: unknown MODE ${MODE}")
endif()
run(COMMAND ${configure})
run(COMMAND ${CMAKE_COMMAND} --build ${build} ${build_targets} OUTPUT out)
if(MODE STREQUAL "package" AND PYTHON)
  run(COMMAND ${CMAKE_COMMAND} --build ${build} --target arm_python)
endif()
# The model is generated under the consumer's binary dir, never into its sources.
foreach(header ${build}/dyngen/arm_model/arm.hpp ${build}/dyngen/arm_model/arm_eigen.hpp
               ${build}/dyngen/arm_compiled/arm_compiled_instances.hpp)
  if(NOT EXISTS ${header})
    message(FATAL_ERROR "${MODE}: ${header} was not generated:\n${out}")
  endif()
endforeach()
file(GLOB_RECURSE in_sources ${source}/*.hpp)
list(FILTER in_sources EXCLUDE REGEX "/arm_chain\\.hpp$")
if(in_sources)
  message(FATAL_ERROR "${MODE}: generated files in the consumer's sources: ${in_sources}")
endif()
run_checks()
