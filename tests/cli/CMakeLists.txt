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

# Bad overlays (tests/data/bad_overlay/), each applied to the UR5 URDF.
file(GLOB DYNGEN_BAD_OVERLAYS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/bad_overlay/*.yaml)
foreach(input IN LISTS DYNGEN_BAD_OVERLAYS)
  get_filename_component(stem ${input} NAME_WLE)
  add_test(NAME cli_bad_input.overlay_${stem}
    COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DINPUT=${input}
            -DROBOT=${PROJECT_SOURCE_DIR}/robots/urdf/ur5.urdf
            -DWORK_DIR=${DYNGEN_CLI_WORK_DIR}/overlay_${stem} -P ${DYNGEN_CHECK_BAD_INPUT})
endforeach()

# Inputs that cannot live in the repository: they are made by the check script itself.
foreach(mode IN ITEMS missing_file directory binary_file invalid_utf8 deep_xml_nesting huge_number
                     huge_file)
  add_test(NAME cli_bad_input.${mode}
    COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DMODE=${mode}
            -DWORK_DIR=${DYNGEN_CLI_WORK_DIR}/${mode} -P ${DYNGEN_CHECK_BAD_INPUT})
endforeach()

# The rest of the command-line contract: --help, usage errors, unwritable output, success.
foreach(case IN ITEMS help usage output success select report frames python)
  add_test(NAME cli.${case}
    COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DCASE=${case}
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_behaviour.cmake)
endforeach()

# `dyngen convert` URDF -> robot.yaml gives the identical model, for every URDF in robots/urdf/
# (and with its overlay, where there is one).
file(GLOB DYNGEN_SAMPLE_URDFS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/urdf/*.urdf)
foreach(urdf IN LISTS DYNGEN_SAMPLE_URDFS)
  get_filename_component(robot ${urdf} NAME_WE)
  add_test(NAME cli.convert.${robot}
    COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DURDF=${urdf}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/convert_${robot}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_convert.cmake)
  get_filename_component(robot_dir ${urdf} DIRECTORY)
  if(EXISTS ${robot_dir}/${robot}_overlay.yaml)
    add_test(NAME cli.convert.${robot}_overlay
      COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DURDF=${urdf}
              -DOVERLAY=${robot_dir}/${robot}_overlay.yaml
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/convert_${robot}_overlay
              -P ${CMAKE_CURRENT_SOURCE_DIR}/check_convert.cmake)
  endif()
endforeach()

# Mimic joints with negative multipliers and offsets: the couplings convert writes read back.
add_test(NAME cli.convert.mimic_signs
  COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen>
          -DURDF=${PROJECT_SOURCE_DIR}/tests/data/coupled/mimic_signs.urdf
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/convert_mimic_signs
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_convert.cmake)

# The trees (robots/urdf/trees/): every joint's parent, every link's frame and the fixed joints
# between them survive the conversion (kinematics, B, g, inverse dynamics and the frame
# functions compared; the regressor's base parameters take seconds on these and add nothing).
file(GLOB DYNGEN_TREE_URDFS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/urdf/trees/*.urdf)
foreach(urdf IN LISTS DYNGEN_TREE_URDFS)
  get_filename_component(robot ${urdf} NAME_WE)
  add_test(NAME cli.convert.tree_${robot}
    COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DURDF=${urdf}
            -DFUNCTIONS=forward_kinematics,jacobian,mass_matrix,gravity,inverse_dynamics,frame_poses,frame_jacobians,inverse_dynamics_with_wrenches
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/convert_tree_${robot}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_convert.cmake)
endforeach()

# dyngen-plot (runtime/tools): manipulability ellipses of a planar arm as SVG; bad arguments exit 2.
add_test(NAME cli.dyngen_plot
  COMMAND ${CMAKE_COMMAND} -DDYNGEN_PLOT=$<TARGET_FILE:dyngen-plot>
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/dyngen_plot
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_dyngen_plot.cmake)

# Real and messy input dyngen accepts: vendor URDFs as published, kinematics-only files,
# rounded angles; and the usage and output errors around them.
foreach(case IN ITEMS vendor_kinova kinematics_only rounded_alpha chain_options output_reason)
  add_test(NAME cli.hostile.${case}
    COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DCXX=${CMAKE_CXX_COMPILER}
            -DCASE=${case} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/hostile_${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_hostile_input.cmake)
endforeach()

# All in the fast tier (tests/CMakeLists.txt).
dyngen_label_tests(fast)
