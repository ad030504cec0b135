# Command-line behaviour on bad input: for every file in tests/data/bad/ (YAML) and
# tests/data/bad_urdf/ (URDF) the real `dyngen`
# executable must fail cleanly - exit status 1, the located message on stderr, nothing written.
set(DYNGEN_CHECK_BAD_INPUT ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_input.cmake)
set(DYNGEN_CLI_WORK_DIR ${CMAKE_CURRENT_BINARY_DIR}/bad_input)

file(GLOB DYNGEN_BAD_INPUTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/bad/*.yaml
     ${PROJECT_SOURCE_DIR}/tests/data/bad_urdf/*.urdf)
foreach(input IN LISTS DYNGEN_BAD_INPUTS)
  get_filename_component(stem ${input} NAME_WLE)
  get_filename_component(extension ${input} LAST_EXT)
  if(extension STREQUAL ".urdf")
    set(stem urdf_${stem})
  endif()
  add_test(NAME cli_bad_input.${stem}
    COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DINPUT=${input}
            -DWORK_DIR=${DYNGEN_CLI_WORK_DIR}/${stem} -P ${DYNGEN_CHECK_BAD_INPUT})
endforeach()

# Inputs that cannot live in the repository: they are made by the check script itself.
foreach(mode IN ITEMS missing_file directory binary_file invalid_utf8)
  add_test(NAME cli_bad_input.${mode}
    COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DMODE=${mode}
            -DWORK_DIR=${DYNGEN_CLI_WORK_DIR}/${mode} -P ${DYNGEN_CHECK_BAD_INPUT})
endforeach()

# The rest of the command-line contract: --help, usage errors, unwritable output, success.
foreach(case IN ITEMS help usage output success report)
  add_test(NAME cli.${case}
    COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DCASE=${case}
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_behaviour.cmake)
endforeach()
