# Builds and runs the consumer project (this folder) as a user would, one MODE per CTest test:
#   package      installs the dyngen build (DYNGEN_BUILD_DIR) into a temporary prefix, then
#                configures the consumer with find_package(dyngen CONFIG) against it
#   subdirectory the consumer add_subdirectory()s dyngen's sources (DYNGEN_SOURCE_DIR)
#   touch        (after package) touching robot/arm.yaml regenerates both models and rebuilds
#                exactly the targets that include them, not `unrelated`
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

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
file(COPY ${CMAKE_CURRENT_LIST_DIR}/ DESTINATION ${source} PATTERN run_consumer.cmake EXCLUDE)
set(configure ${CMAKE_COMMAND} -S ${source} -B ${build} -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release)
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
  list(APPEND configure -DDYNGEN_CONSUMER_MODE=package -DCMAKE_PREFIX_PATH=${prefix})
elseif(MODE STREQUAL "subdirectory")
  list(APPEND configure -DDYNGEN_CONSUMER_MODE=subdirectory -DDYNGEN_SOURCE_DIR=${DYNGEN_SOURCE_DIR})
else()
  message(FATAL_ERROR "run_consumer.cmake: unknown MODE ${MODE}")
endif()
run(COMMAND ${configure})
run(COMMAND ${CMAKE_COMMAND} --build ${build} OUTPUT out)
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
