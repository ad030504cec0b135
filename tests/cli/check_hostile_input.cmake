# Real and messy input that dyngen accepts, one CASE per test (the refused kind is in
# check_bad_input.cmake, one data file per message):
#   vendor_kinova      Kinova's Gen3 URDF as published (rounded angles, name not an identifier):
#                      exit 0 with a warning per snapped angle, header named and namespaced as an
#                      identifier, which compiles as C++11
#   kinematics_only    a URDF without <inertial>: the kinematic functions generate and compile;
#                      convert writes a robot.yaml whose inertial fields are left to fill in (~),
#                      and loading it before they are filled names the first one; <dynamics> is
#                      read as friction
#   rounded_alpha      robot.yaml with alpha: 1.5708: snapped to pi/2 with a warning; with
#                      --snap-tolerance 0 kept, with the warning that it makes generation slower
#   chain_options      --root/--tip on a robot.yaml and --templates without model.hpp.in: usage
#                      errors (exit 2) naming the option, nothing written
#   output_reason      an output file name too long for the file system: exit 3 with the reason
foreach(required IN ITEMS DYNGEN CXX SOURCE_DIR WORK_DIR CASE)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "check_hostile_input.cmake: -D${required}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(data ${SOURCE_DIR}/tests/data)

include(${CMAKE_CURRENT_LIST_DIR}/expect.cmake)
macro(expect_in text part)
  string(FIND "${${text}}" "${part}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${CASE}: expected \"${part}\" in ${text}\nstatus: ${status}\nstdout: ${out}\nstderr: ${err}")
  endif()
endmacro()
# The header compiles on its own as C++11 with every function instantiated for double.
macro(expect_compiles header namespace)
  file(WRITE ${WORK_DIR}/compile.cpp "#include \"${header}\"\nint main() {\n  double q[${namespace}::kDof] = {}, pose[16];\n  ${namespace}::forward_kinematics(q, pose);\n  return pose[15] == 1.0 ? 0 : 1;\n}\n")
  execute_process(COMMAND ${CXX} -std=c++11 -Wall -Wextra -Werror -fsyntax-only ${WORK_DIR}/compile.cpp
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 0")
endmacro()

if(CASE STREQUAL "vendor_kinova")
  execute_process(COMMAND ${DYNGEN} ${data}/vendor/kinova_gen3_7dof.urdf -o ${WORK_DIR}/out
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  expect("status EQUAL 0")
  expect_in(err "warning: robot.name: \"GEN3-7DOF-NOVISION_FOR_URDF_ARM_V12\" is not a C++ identifier")
  expect_in(err "angle 1.5708 taken as pi/2")
  expect_in(err "angle 3.1416 taken as pi")
  set(header ${WORK_DIR}/out/GEN3_7DOF_NOVISION_FOR_URDF_ARM_V12.hpp)
  expect("EXISTS ${header}")
  file(READ ${header} text)
  expect_in(text "namespace GEN3_7DOF_NOVISION_FOR_URDF_ARM_V12 {")
  expect_compiles(${header} dyngen_models::GEN3_7DOF_NOVISION_FOR_URDF_ARM_V12)
elseif(CASE STREQUAL "kinematics_only")
  set(robot ${data}/good/kinematics_only.urdf)
  execute_process(COMMAND ${DYNGEN} ${robot} -o ${WORK_DIR}/out
                  --functions forward_kinematics,jacobian,jacobian_dot_qd
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  expect("status EQUAL 0")
  expect_in(err "warning: robot.name: \"my-arm\" is not a C++ identifier: the model is named my_arm")
  expect_in(err "angle 1.5708 taken as pi/2")
  expect_compiles(${WORK_DIR}/out/my_arm.hpp dyngen_models::my_arm)
  # Without --functions every function is wanted: the first missing <inertial> is named.
  execute_process(COMMAND ${DYNGEN} ${robot} -o ${WORK_DIR}/all
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  expect("status EQUAL 1")
  expect_in(err "kinematics_only.urdf:5:3: error: link[l1]: missing <inertial>")
  expect("NOT EXISTS ${WORK_DIR}/all/my_arm.hpp")
  # convert: the fields to fill in, and <dynamics> as friction.
  execute_process(COMMAND ${DYNGEN} convert ${robot} -o ${WORK_DIR}/my_arm.yaml
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  expect("status EQUAL 0")
  file(READ ${WORK_DIR}/my_arm.yaml text)
  expect_in(text "name: my_arm")
  expect_in(text "link: {mass: ~, com: [~, ~, ~], inertia: {xx: ~, yy: ~, zz: ~}}")
  expect_in(text "friction: {viscous: 0.5, coulomb: 0.1}")
  execute_process(COMMAND ${DYNGEN} ${WORK_DIR}/my_arm.yaml -o ${WORK_DIR}/from_yaml
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  expect("status EQUAL 1")
  expect_in(err "error: joints[0].link.mass: expected a number")
elseif(CASE STREQUAL "rounded_alpha")
  set(robot ${data}/good/rounded_alpha.yaml)
  execute_process(COMMAND ${DYNGEN} ${robot} -o ${WORK_DIR}/snapped --quiet
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  expect("status EQUAL 0")
  expect_in(err "rounded_alpha.yaml:8:23: warning: joints[0].dh.alpha: angle 1.5708 taken as pi/2")
  execute_process(COMMAND ${DYNGEN} ${data}/good/minimal.yaml -o ${WORK_DIR}/exact --quiet
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  expect("\"${err}\" STREQUAL \"\"")  # an exact file: no warning
  execute_process(COMMAND ${DYNGEN} ${robot} -o ${WORK_DIR}/kept --snap-tolerance 0 --quiet
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  expect("status EQUAL 0")
  expect_in(err "angle 1.5708 kept as written")
  file(SHA256 ${WORK_DIR}/snapped/rounded.hpp snapped)
  file(SHA256 ${WORK_DIR}/kept/rounded.hpp kept)
  expect("NOT snapped STREQUAL kept")
elseif(CASE STREQUAL "chain_options")
  foreach(option --root --tip)
    execute_process(COMMAND ${DYNGEN} ${data}/good/minimal.yaml -o ${WORK_DIR}/out ${option} base
                    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    expect("status EQUAL 2")
    expect_in(err "${option}: chooses a chain in a URDF")
  endforeach()
  execute_process(COMMAND ${DYNGEN} ${data}/good/minimal.yaml -o ${WORK_DIR}/out
                  --templates ${WORK_DIR}/no_such_folder
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 2")
  expect_in(err "--templates: expected a folder holding model.hpp.in")
  expect("NOT EXISTS ${WORK_DIR}/out")
elseif(CASE STREQUAL "output_reason")
  string(REPEAT "a" 300 long_name)
  execute_process(COMMAND ${DYNGEN} ${data}/good/minimal.yaml -o ${WORK_DIR}/out --name ${long_name}
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("status EQUAL 3")
  expect_in(err "File name too long")
else()
  message(FATAL_ERROR "check_hostile_input.cmake: unknown CASE ${CASE}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
