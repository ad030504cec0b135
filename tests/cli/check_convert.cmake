# `dyngen convert` keeps the model: converts URDF (with OVERLAY, if given) to robot.yaml, generates
# the header from both, and requires them identical apart from the banner's first line (which
# names the source file). Also runs the converted file's own checks by generating from it.
foreach(required IN ITEMS DYNGEN URDF WORK_DIR)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "check_convert.cmake: -D${required}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/from_urdf" "${WORK_DIR}/from_yaml")
get_filename_component(robot ${URDF} NAME_WE)
set(overlay_args)
if(DEFINED OVERLAY)
  set(overlay_args --overlay ${OVERLAY})
endif()
# -DFUNCTIONS=a,b: generate only these (a large tree's full set takes seconds per header).
set(function_args)
if(DEFINED FUNCTIONS)
  set(function_args --functions ${FUNCTIONS})
endif()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status STREQUAL "0")
    string(REPLACE ";" " " shown "${ARGN}")
    message(FATAL_ERROR "${shown} failed (${status}):\n${out}${err}")
  endif()
endfunction()

run(${DYNGEN} convert ${URDF} -o ${WORK_DIR}/${robot}.yaml ${overlay_args})
run(${DYNGEN} ${URDF} -o ${WORK_DIR}/from_urdf --quiet ${overlay_args} ${function_args})
run(${DYNGEN} ${WORK_DIR}/${robot}.yaml -o ${WORK_DIR}/from_yaml --quiet ${function_args})

# The header is named after the robot's name, which need not be the file's stem.
file(GLOB header RELATIVE ${WORK_DIR}/from_urdf ${WORK_DIR}/from_urdf/*.hpp)
file(READ ${WORK_DIR}/from_urdf/${header} from_urdf)
file(READ ${WORK_DIR}/from_yaml/${header} from_yaml)
foreach(text IN ITEMS from_urdf from_yaml)
  string(FIND "${${text}}" "\n" end_of_banner)
  string(SUBSTRING "${${text}}" ${end_of_banner} -1 ${text})
endforeach()
if(NOT from_urdf STREQUAL from_yaml)
  execute_process(COMMAND diff ${WORK_DIR}/from_urdf/${header} ${WORK_DIR}/from_yaml/${header}
                  OUTPUT_VARIABLE difference)
  string(SUBSTRING "${difference}" 0 3000 difference)
  message(FATAL_ERROR "the model of ${WORK_DIR}/${robot}.yaml differs from ${URDF}'s:\n${difference}")
endif()
