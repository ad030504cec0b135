# Generates ROBOT's header and report twice, in two separate dyngen processes, and compares the
# bytes with each other (determinism) and with EXPECTED and EXPECTED_REPORT (the checked-in copies
# in generated/ and generated/reports/).
file(REMOVE_RECURSE ${WORK_DIR})
get_filename_component(report_name ${EXPECTED_REPORT} NAME)
foreach(run first second)
  execute_process(COMMAND ${DYNGEN} ${ROBOT} -o ${WORK_DIR}/${run}
                          --report ${WORK_DIR}/${run}/reports/${report_name} --quiet
                  RESULT_VARIABLE status ERROR_VARIABLE errors OUTPUT_QUIET)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "dyngen failed on ${ROBOT} (${status}): ${errors}")
  endif()
endforeach()
# compare(<expected> <name in the run folders>)
function(compare expected name)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/first/${name}
                          ${WORK_DIR}/second/${name} RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "two runs of dyngen on ${ROBOT} gave different bytes for ${name}: output "
                        "is not deterministic")
  endif()
  if(NOT EXISTS ${expected})
    message(FATAL_ERROR "${expected} is missing: run scripts/update_generated.sh")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${expected} ${WORK_DIR}/first/${name}
                  RESULT_VARIABLE stale)
  if(stale)
    execute_process(COMMAND diff -u ${expected} ${WORK_DIR}/first/${name} OUTPUT_VARIABLE delta)
    string(SUBSTRING "${delta}" 0 4000 delta)
    message(FATAL_ERROR "${expected} is stale (regenerate with scripts/update_generated.sh and "
                        "review the diff):\n${delta}")
  endif()
endfunction()

get_filename_component(name ${EXPECTED} NAME)
compare(${EXPECTED} ${name})
compare(${EXPECTED_REPORT} reports/${report_name})
