# Generates ROBOT twice, in two separate dyngen processes, and compares the bytes with each other
# (determinism) and with EXPECTED (the checked-in copy in generated/).
file(REMOVE_RECURSE ${WORK_DIR})
foreach(run first second)
  execute_process(COMMAND ${DYNGEN} ${ROBOT} -o ${WORK_DIR}/${run} --quiet
                  RESULT_VARIABLE status ERROR_VARIABLE errors OUTPUT_QUIET)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "dyngen failed on ${ROBOT} (${status}): ${errors}")
  endif()
endforeach()
get_filename_component(name ${EXPECTED} NAME)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/first/${name}
                        ${WORK_DIR}/second/${name} RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "two runs of dyngen on ${ROBOT} gave different bytes: output is not deterministic")
endif()
if(NOT EXISTS ${EXPECTED})
  message(FATAL_ERROR "${EXPECTED} is missing: run scripts/update_generated.sh")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${EXPECTED} ${WORK_DIR}/first/${name}
                RESULT_VARIABLE stale)
if(stale)
  execute_process(COMMAND diff -u ${EXPECTED} ${WORK_DIR}/first/${name} OUTPUT_VARIABLE delta)
  string(SUBSTRING "${delta}" 0 4000 delta)
  message(FATAL_ERROR "${EXPECTED} is stale (regenerate with scripts/update_generated.sh and "
                      "review the diff):\n${delta}")
endif()
