# The documented command-line contract of dyngen, one CASE per test:
#   help        --help exits 0 and documents every option and the exit statuses
#   usage       neither -o nor --report, or --eigen without -o, is a usage error: exit 2,
#               nothing written
#   output      an output path that is a regular file: exit 3, a message naming it
#   success     a good robot: exit 0, stdout is the header's path, exactly one file written,
#               progress with stage timings and the function summary on stderr
#   select      --name, --namespace, --functions, --instantiate (what dyngen_add_model passes): the file
#               and namespace named, only the chosen functions plus friction where called;
#               bad values are usage errors naming the option, nothing written
#   report      --report alone writes only the report (planar arm: the book's c_{12}); with -o
#               both files; on a bad robot file neither
#   frames      a tree with named frames (robots/dual_arm_torso.yaml): by default every frame's
#               functions; --frames picks (in the order given), none drops them; an unknown or
#               repeated name is a usage error naming --frames and the robot's frames, nothing
#               written; so is --functions naming a frame or loop function the robot has none for
set(robot ${SOURCE_DIR}/tests/data/good/minimal.yaml)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

include(${CMAKE_CURRENT_LIST_DIR}/expect.cmake)

if(CASE STREQUAL "help")
  execute_process(COMMAND ${DYNGEN} --help RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 0")
  foreach(option -o,--output --report --symbolic-params --christoffel --eigen --overlay --templates -q,--quiet
                 --name --namespace --functions --frames --root --tip
                 --version "Exit status")
    string(FIND "${out}" "${option}" at)
    expect("NOT at EQUAL -1")
  endforeach()
elseif(CASE STREQUAL "usage")
  execute_process(COMMAND ${DYNGEN} ${robot} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${WORK_DIR})
  expect("status EQUAL 2")
  file(GLOB written ${WORK_DIR}/*)
  expect("\"${written}\" STREQUAL \"\"")
  # --eigen writes next to the header: without -o it is a usage error too.
  execute_process(COMMAND ${DYNGEN} ${robot} --report ${WORK_DIR}/r.md --eigen
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 2")
  string(FIND "${err}" "--eigen" at)
  expect("NOT at EQUAL -1")
  file(GLOB written ${WORK_DIR}/*)
  expect("\"${written}\" STREQUAL \"\"")
elseif(CASE STREQUAL "python")
  # --python writes the module's source and its type stubs next to the header, atomically with it.
  set(planar ${SOURCE_DIR}/robots/planar2.yaml)
  execute_process(COMMAND ${DYNGEN} ${planar} -o ${WORK_DIR}/out --python -q
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 0")
  file(GLOB written RELATIVE ${WORK_DIR}/out ${WORK_DIR}/out/* ${WORK_DIR}/out/.*)
  list(SORT written)
  expect("\"${written}\" STREQUAL \"planar2.hpp;planar2.pyi;planar2_python.cpp\"")
  file(READ ${WORK_DIR}/out/planar2_python.cpp source)
  foreach(part "PYBIND11_MODULE(planar2, m)" "SPDX-License-Identifier: BSD-3-Clause"
               "model::inverse_dynamics(in[0], in[1], in[2], out[0])" "dp::add_simulation")
    string(FIND "${source}" "${part}" at)
    expect("NOT at EQUAL -1")
  endforeach()
  # Without -o it is a usage error; a model named as a Python keyword cannot be imported.
  execute_process(COMMAND ${DYNGEN} ${planar} --report ${WORK_DIR}/r.md --python
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 2")
  string(FIND "${err}" "--python: needs -o" at)
  expect("NOT at EQUAL -1")
  execute_process(COMMAND ${DYNGEN} ${planar} -o ${WORK_DIR}/keyword --python --name lambda
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 2")
  string(FIND "${err}" "\"lambda\" is a Python keyword" at)
  expect("NOT at EQUAL -1")
  expect("NOT EXISTS ${WORK_DIR}/keyword/lambda.hpp")
  expect("NOT EXISTS ${WORK_DIR}/r.md")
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
elseif(CASE STREQUAL "report")
  set(planar ${SOURCE_DIR}/robots/planar2.yaml)
  execute_process(COMMAND ${DYNGEN} ${planar} --report ${WORK_DIR}/only/planar2.md -q
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 0")
  file(GLOB written ${WORK_DIR}/only/* ${WORK_DIR}/only/.*)
  expect("\"${written}\" STREQUAL \"${WORK_DIR}/only/planar2.md\"")
  file(READ ${WORK_DIR}/only/planar2.md report)
  foreach(part "# planar2" "b_{11} = " "g_{2} = 245.25 c_{12}" "C_{11} = -25 s_{2} \\dot{q}_{2}")
    string(FIND "${report}" "${part}" at)
    expect("NOT at EQUAL -1")
  endforeach()
  execute_process(COMMAND ${DYNGEN} ${planar} -o ${WORK_DIR}/both --report ${WORK_DIR}/both/r.md
                          --symbolic-params --christoffel
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 0")
  expect("EXISTS ${WORK_DIR}/both/planar2.hpp AND EXISTS ${WORK_DIR}/both/r.md")
  file(READ ${WORK_DIR}/both/r.md report)
  foreach(part "a_{1}" "Christoffel" "\\Gamma_{" "| `Ixx1` |")
    string(FIND "${report}" "${part}" at)
    expect("NOT at EQUAL -1")
  endforeach()
  file(READ ${WORK_DIR}/both/planar2.hpp header)
  string(FIND "${header}" "void christoffel_symbols(const T* params, const T* q, T* Gamma)" at)
  expect("NOT at EQUAL -1")
  execute_process(COMMAND ${DYNGEN} ${SOURCE_DIR}/tests/data/bad/axis_zero.yaml
                          -o ${WORK_DIR}/bad --report ${WORK_DIR}/bad/r.md
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 1")
  file(GLOB written ${WORK_DIR}/bad/* ${WORK_DIR}/bad/.*)
  expect("\"${written}\" STREQUAL \"\"")
elseif(CASE STREQUAL "select")
  set(planar ${SOURCE_DIR}/robots/planar2.yaml)
  execute_process(COMMAND ${DYNGEN} ${planar} -o ${WORK_DIR}/out --name arm --namespace acme::arm
                          --functions mass_matrix,inverse_dynamics --eigen -q
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 0")
  file(GLOB written RELATIVE ${WORK_DIR}/out ${WORK_DIR}/out/*)
  list(SORT written)
  expect("\"${written}\" STREQUAL \"arm.hpp;arm_eigen.hpp\"")
  file(READ ${WORK_DIR}/out/arm.hpp header)
  foreach(part "namespace acme {\nnamespace arm {\n" "}  // namespace arm\n}  // namespace acme\n"
               "void mass_matrix(" "void inverse_dynamics(" "void friction(" "kRobotName = \"arm\"")
    string(FIND "${header}" "${part}" at)
    expect("NOT at EQUAL -1")
  endforeach()
  foreach(absent "void gravity(" "void regressor(" "kNumBaseParams" "dyngen_models")
    string(FIND "${header}" "${absent}" at)
    expect("at EQUAL -1")
  endforeach()
  file(READ ${WORK_DIR}/out/arm_eigen.hpp adaptor)
  string(FIND "${adaptor}" "::acme::arm::inverse_dynamics(" at)
  expect("NOT at EQUAL -1")
  execute_process(COMMAND ${DYNGEN} ${planar} -o ${WORK_DIR}/inst --functions gravity
                          --instantiate float,double -q
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 0")
  file(READ ${WORK_DIR}/inst/planar2_instances.hpp instances)
  foreach(type float double)
    string(FIND "${instances}"
           "extern template void dyngen_models::planar2::gravity<${type}>(const ${type}* q, ${type}* g);" at)
    expect("NOT at EQUAL -1")
  endforeach()
  file(READ ${WORK_DIR}/inst/planar2_instances.cpp instances)
  string(FIND "${instances}" "\ntemplate void dyngen_models::planar2::gravity<float>(" at)
  expect("NOT at EQUAL -1")
  foreach(bad "--name;2arm" "--name;class" "--instantiate;float,long double" "--namespace;acme::" "--namespace;a::int"
              "--functions;mass_matrix,inertia")
    list(GET bad 0 option)
    execute_process(COMMAND ${DYNGEN} ${planar} -o ${WORK_DIR}/bad ${bad}
                    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    expect("status EQUAL 2")
    string(FIND "${err}" "${option}" at)
    expect("NOT at EQUAL -1")
    expect("NOT EXISTS ${WORK_DIR}/bad")
  endforeach()
elseif(CASE STREQUAL "frames")
  set(tree ${SOURCE_DIR}/robots/dual_arm_torso.yaml)
  execute_process(COMMAND ${DYNGEN} ${tree} -o ${WORK_DIR}/all -q RESULT_VARIABLE status)
  expect("status EQUAL 0")
  file(READ ${WORK_DIR}/all/dual_arm_torso.hpp header)
  foreach(text "kNumFrames = 3;" "constexpr int camera = 2;" "void frame_poses("
               "void frame_jacobians_local(" "void inverse_dynamics_with_wrenches(")
    string(FIND "${header}" "${text}" at)
    expect("NOT at EQUAL -1")
  endforeach()
  execute_process(COMMAND ${DYNGEN} ${tree} -o ${WORK_DIR}/two -q --frames camera,left_tool
                  RESULT_VARIABLE status)
  expect("status EQUAL 0")
  file(READ ${WORK_DIR}/two/dual_arm_torso.hpp header)
  string(FIND "${header}" "kFrameNames[kNumFrames] = {\"camera\", \"left_tool\"};" at)
  expect("NOT at EQUAL -1")
  execute_process(COMMAND ${DYNGEN} ${tree} -o ${WORK_DIR}/none -q --frames none
                  RESULT_VARIABLE status)
  expect("status EQUAL 0")
  file(READ ${WORK_DIR}/none/dual_arm_torso.hpp header)
  string(FIND "${header}" "frame_poses" at)
  expect("at EQUAL -1")
  foreach(bad "elbow" "camera,camera")
    execute_process(COMMAND ${DYNGEN} ${tree} -o ${WORK_DIR}/bad -q --frames ${bad}
                    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    expect("status EQUAL 2")
    string(FIND "${err}" "--frames" at)
    expect("NOT at EQUAL -1")
    expect("NOT EXISTS ${WORK_DIR}/bad/dual_arm_torso.hpp")
  endforeach()
  string(FIND "${err}" "named twice" at)
  expect("NOT at EQUAL -1")
  execute_process(COMMAND ${DYNGEN} ${tree} -o ${WORK_DIR}/bad -q --frames elbow
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(FIND "${err}" "its frames: left_tool, right_tool, camera" at)
  expect("NOT at EQUAL -1")
  # A frame or loop function asked for where there is none to emit: a usage error, not silence.
  foreach(case "${tree};--frames;none;--functions;frame_poses;none chosen"
               "${robot};--functions;frame_jacobians;has none (frames:"
               "${robot};--functions;loop_residual;needs loop closures")
    list(GET case 0 file)
    list(SUBLIST case 1 -1 rest)
    list(POP_BACK rest expected)
    execute_process(COMMAND ${DYNGEN} ${file} -o ${WORK_DIR}/bad -q ${rest}
                    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    expect("status EQUAL 2")
    string(FIND "${err}" "${expected}" at)
    expect("NOT at EQUAL -1")
    file(GLOB written ${WORK_DIR}/bad/*.hpp)
    expect("\"${written}\" STREQUAL \"\"")
  endforeach()
else()
  message(FATAL_ERROR "unknown CASE ${CASE}")
endif()
