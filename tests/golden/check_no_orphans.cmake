# Fails when generated/ holds a file that no sample robot produces (a robot renamed or removed
# from robots/, a stray file): generated/ is exactly <robot>.hpp and reports/<robot>.md for each
# robots/<robot>.yaml. scripts/update_generated.sh removes such files.
#   cmake -DSOURCE_DIR=<dyngen's source tree> -P check_no_orphans.cmake
cmake_minimum_required(VERSION 3.25)
file(GLOB robots ${SOURCE_DIR}/robots/*.yaml)
set(expected)
foreach(robot_file IN LISTS robots)
  get_filename_component(robot ${robot_file} NAME_WE)
  list(APPEND expected ${robot}.hpp reports/${robot}.md)
endforeach()
file(GLOB_RECURSE present LIST_DIRECTORIES false RELATIVE ${SOURCE_DIR}/generated
     ${SOURCE_DIR}/generated/*)
set(orphans)
foreach(file IN LISTS present)
  if(NOT file IN_LIST expected)
    list(APPEND orphans generated/${file})
  endif()
endforeach()
if(orphans)
  list(JOIN orphans "\n  " listed)
  message(FATAL_ERROR "generated/ holds files no robot in robots/ produces:\n  ${listed}\n"
                      "Remove them with scripts/update_generated.sh (or delete them by hand).")
endif()
