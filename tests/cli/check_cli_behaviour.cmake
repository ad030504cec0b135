# The documented command-line contract of dyngen, one CASE per test:
#   help        --help exits 0 and documents every option and the exit statuses
#   usage       a missing -o is a usage error: exit 2, nothing written
#   output      an output path that is a regular file: exit 3, a message naming it
#   success     a good robot: exit 0, stdout is the header's path, exactly one file written,
#               progress with stage timings and the function summary on stderr
set(robot ${SOURCE_DIR}/tests/data/good/minimal.yaml)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# expect(<if-condition>): fails the test, showing the run, unless the condition holds.
macro(expect condition)
  cmake_language(EVAL CODE "
    if(NOT (${condition}))
      message(FATAL_ERROR \"\${CASE}: expected ${condition}\nstatus: \${status}\nstdout: \${out}\nstderr: \${err}\")
    endif()")
endmacro()

if(CASE STREQUAL "help")
  execute_process(COMMAND ${DYNGEN} --help RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 0")
  foreach(option -o,--output --templates -q,--quiet --version "Exit status")
    string(FIND "${out}" "${option}" at)
    expect("NOT at EQUAL -1")
  endforeach()
elseif(CASE STREQUAL "usage")
  execute_process(COMMAND ${DYNGEN} ${robot} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${WORK_DIR})
  expect("status EQUAL 2")
  file(GLOB written ${WORK_DIR}/*)
  expect("\"${written}\" STREQUAL \"\"")
elseif(CASE STREQUAL "output")
  file(WRITE ${WORK_DIR}/not_a_folder "x")
  execute_process(COMMAND ${DYNGEN} ${robot} -o ${WORK_DIR}/not_a_folder
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 3")
  string(FIND "${err}" "not_a_folder" at)
  expect("NOT at EQUAL -1")
elseif(CASE STREQUAL "success")
  execute_process(COMMAND ${DYNGEN} ${robot} -o ${WORK_DIR}/out
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 0")
  file(GLOB written RELATIVE ${WORK_DIR}/out ${WORK_DIR}/out/* ${WORK_DIR}/out/.*)
  list(LENGTH written count)
  expect("count EQUAL 1")
  string(STRIP "${out}" printed)
  expect("EXISTS \"${printed}\"")
  foreach(part "parse + validate" "dynamics" " s" "mass_matrix" "ops")
    string(FIND "${err}" "${part}" at)
    expect("NOT at EQUAL -1")
  endforeach()
else()
  message(FATAL_ERROR "unknown CASE ${CASE}")
endif()
