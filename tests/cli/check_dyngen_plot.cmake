# dyngen-plot's command-line contract (runtime/tools/dyngen_plot.cpp):
#   - success writes a well-formed SVG with one <ellipse> per step (velocity, or force with --force);
#   - bad arguments exit 2 with "dyngen-plot: error: ..." on stderr and write nothing (an existing
#     output file is left untouched);
#   - an unwritable output exits 1 with a message.
# Usage: cmake -DDYNGEN_PLOT=<path to dyngen-plot> -DWORK_DIR=<scratch dir> -P check_dyngen_plot.cmake
if(NOT DYNGEN_PLOT OR NOT WORK_DIR)
  message(FATAL_ERROR "usage: cmake -DDYNGEN_PLOT=... -DWORK_DIR=... -P check_dyngen_plot.cmake")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(OUT ${WORK_DIR}/ellipses.svg)

function(expect_success name)
  execute_process(COMMAND ${DYNGEN_PLOT} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: exit ${rc}, expected 0\n${err}")
  endif()
endfunction()

function(expect_svg name ellipses class)
  file(READ ${OUT} svg)
  string(FIND "${svg}" "<svg" start)
  if(NOT start EQUAL 0)
    message(FATAL_ERROR "${name}: the output does not start with <svg")
  endif()
  string(FIND "${svg}" "</svg>" end REVERSE)
  if(end LESS 0)
    message(FATAL_ERROR "${name}: no </svg>")
  endif()
  string(REGEX MATCHALL "<ellipse class=\"${class}" found "${svg}")
  list(LENGTH found count)
  if(NOT count EQUAL ellipses)
    message(FATAL_ERROR "${name}: ${count} <ellipse class=\"${class}...> elements, expected "
                        "${ellipses}")
  endif()
endfunction()

# Bad arguments: exit 2, the message, nothing written.
function(expect_usage_error name)
  file(REMOVE ${OUT})
  execute_process(COMMAND ${DYNGEN_PLOT} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "${name}: exit ${rc}, expected 2\n${err}")
  endif()
  string(FIND "${err}" "dyngen-plot: error: " at)
  if(at LESS 0)
    message(FATAL_ERROR "${name}: no 'dyngen-plot: error:' message on stderr:\n${err}")
  endif()
  if(EXISTS ${OUT})
    message(FATAL_ERROR "${name}: ${OUT} was written")
  endif()
endfunction()

set(GOOD --links 1,1 --from 0,0.3 --to 1.5,2.5 --steps 7)

expect_success(velocity ${GOOD} -o ${OUT})
expect_svg(velocity 7 "velocity")
expect_success(force ${GOOD} --force -o ${OUT})
expect_svg(force 7 "force")
expect_success(three_links --links 0.5,0.4,0.3 --from 0,0.5,0.5 --to 1,1.5,-0.5 --steps 3
               --scale 0.1 -o ${OUT})
expect_svg(three_links 3 "velocity")
expect_success(one_step --links 1,1 --from 0,1 --to 0,1 --steps 1 -o ${OUT})
expect_svg(one_step 1 "velocity")
expect_success(help --help)

expect_usage_error(no_arguments)
expect_usage_error(missing_links --from 0,0.3 --to 1.5,2.5 -o ${OUT})
expect_usage_error(missing_output ${GOOD})
expect_usage_error(output_without_value ${GOOD} -o)
expect_usage_error(unknown_option ${GOOD} --bogus -o ${OUT})
expect_usage_error(not_a_number --links 1,x --from 0,0.3 --to 1.5,2.5 -o ${OUT})
expect_usage_error(empty_item --links 1,,1 --from 0,0.3 --to 1.5,2.5 -o ${OUT})
expect_usage_error(trailing_comma --links 1,1, --from 0,0.3 --to 1.5,2.5 -o ${OUT})
expect_usage_error(negative_length --links 1,-1 --from 0,0.3 --to 1.5,2.5 -o ${OUT})
expect_usage_error(zero_length --links 1,0 --from 0,0.3 --to 1.5,2.5 -o ${OUT})
expect_usage_error(wrong_count --links 1,1 --from 0 --to 1.5,2.5 -o ${OUT})
expect_usage_error(infinite --links 1,1 --from 0,inf --to 1.5,2.5 -o ${OUT})
expect_usage_error(zero_steps ${GOOD} --steps 0 -o ${OUT})
expect_usage_error(fractional_steps ${GOOD} --steps 2.5 -o ${OUT})
expect_usage_error(zero_scale ${GOOD} --scale 0 -o ${OUT})

# A bad call leaves an existing output untouched.
file(WRITE ${OUT} "previous")
execute_process(COMMAND ${DYNGEN_PLOT} --links 1,x --from 0,0 --to 1,1 -o ${OUT}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
file(READ ${OUT} kept)
if(NOT rc EQUAL 2 OR NOT kept STREQUAL "previous")
  message(FATAL_ERROR "untouched_on_error: exit ${rc}, file now '${kept}'")
endif()

# Unwritable output: exit 1, a message, no temporary left behind.
execute_process(COMMAND ${DYNGEN_PLOT} ${GOOD} -o ${WORK_DIR}/missing/dir/out.svg
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "dyngen-plot: error: ")
  message(FATAL_ERROR "unwritable: exit ${rc}, expected 1 with a message\n${err}")
endif()
file(GLOB leftovers ${WORK_DIR}/.*.tmp.*)
if(leftovers)
  message(FATAL_ERROR "temporaries left behind: ${leftovers}")
endif()
