# generated/ holds the checked-in models of the sample robots (and generated/reports/ their
# Markdown reports). These tests regenerate them with
# the current generator and templates and fail with a diff when they are stale (refresh with
# scripts/update_generated.sh), and check that generation is deterministic across processes.
file(GLOB DYNGEN_SAMPLE_ROBOTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/*.yaml)
foreach(robot_file IN LISTS DYNGEN_SAMPLE_ROBOTS)
  get_filename_component(robot ${robot_file} NAME_WE)
  add_test(NAME golden.generated_is_current.${robot}
    COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DROBOT=${robot_file}
            -DEXPECTED=${PROJECT_SOURCE_DIR}/generated/${robot}.hpp
            -DEXPECTED_REPORT=${PROJECT_SOURCE_DIR}/generated/reports/${robot}.md
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${robot}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.cmake)
endforeach()

# The same robot in another of robot.yaml's mass-property forms (tests/data/forms/<robot>_<form>.yaml:
# about the link-frame origin, the standard parameter vector) gives the checked-in header of
# robots/<robot>.yaml, byte for byte but for the banner line naming the source.
file(GLOB DYNGEN_FORM_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/forms/*_link_frame.yaml
     ${PROJECT_SOURCE_DIR}/tests/data/forms/*_parameters.yaml)
foreach(form_file IN LISTS DYNGEN_FORM_FILES)
  get_filename_component(stem ${form_file} NAME_WE)
  string(REGEX REPLACE "_(link_frame|parameters)$" "" robot ${stem})
  add_test(NAME golden.same_model_in_another_form.${stem}
    COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DROBOT=${form_file}
            -DEXPECTED=${PROJECT_SOURCE_DIR}/generated/${robot}.hpp
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/forms/${stem}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_same_model.cmake)
endforeach()

# Nothing in generated/ that no robot produces (a renamed or removed robot's files).
add_test(NAME golden.no_orphans
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_orphans.cmake)

# All in the fast tier (tests/CMakeLists.txt).
dyngen_label_tests(fast)
