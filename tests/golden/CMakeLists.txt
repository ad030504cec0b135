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

# Nothing in generated/ that no robot produces (a renamed or removed robot's files).
add_test(NAME golden.no_orphans
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_orphans.cmake)

# All in the fast tier (tests/CMakeLists.txt).
dyngen_label_tests(fast)
