# For every robot in robots/ (YAML), robots/urdf/ and robots/urdf/trees/: generate its header at
# build time with the real dyngen executable, then check every generated function against the
# runtime's Newton-Euler checker.
file(GLOB DYNGEN_SAMPLE_ROBOTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/*.yaml)
file(GLOB DYNGEN_TEMPLATE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*)

# The checks are compiled once, against the model-independent description of a generated model in
# support/model_under_test.hpp (function pointers, sizes, limits, which optional functions exist);
# each robot variant adds only model_under_test.cpp, which fills that description from its header.
# OBJECT libraries: their objects are linked into every variant's executable whole, so that the
# tests they register statically are all there (a static library would drop them).
add_library(dyngen_numeric_checks OBJECT generated_model_test.cpp controller_functions_test.cpp)
add_library(dyngen_identification_checks OBJECT identification_test.cpp)
# A coupled robot's reduced model has fewer coordinates than its tree of joints: its own checks,
# against the tree's runtime model with the coupling imposed.
add_library(dyngen_coupled_checks OBJECT coupled_model_test.cpp)
# The checks of generated functions against each other alone (derivatives against dual numbers
# and finite differences, the JointTrig overloads, the fused calls): linked into both kinds.
add_library(dyngen_self_checks OBJECT derivatives_test.cpp fused_and_trig_test.cpp)
foreach(checks IN ITEMS dyngen_numeric_checks dyngen_identification_checks dyngen_coupled_checks
                       dyngen_self_checks)
  target_link_libraries(${checks} PUBLIC dyngen_test_support GTest::gtest_main
                        PRIVATE dyngen_warnings)
endforeach()

# Each robot twice: with numeric parameters (the default) and with --symbolic-params
# --christoffel, whose functions read the parameter vector from an argument; the same checks run
# on both, and the second variant's extra functions have their own.
#
# Per variant, the header is compiled once: header_compile_check<variant>_<robot> builds it
# warning-free as C++11 under the contract's strictest host flags and holds the explicit
# instantiations (dyngen --instantiate double) that everything else links;
# dyngen_model<variant>_<robot> adds the description (model_under_test.cpp, which sees the header
# through the extern templates of <robot>_instances.hpp). The _urdf and _tree variants' libraries
# are also the models of the peer cross-checks (tests/peers).
# The URDF variants' functions: every one but the frame functions and the derivatives.
set(DYNGEN_URDF_VARIANT_FUNCTIONS
  forward_kinematics jacobian jacobian_dot_qd mass_matrix coriolis_matrix gravity friction
  inverse_dynamics coriolis_vector nonlinear_effects mass_matrix_and_nonlinear_effects regressor
  base_regressor base_parameters kinetic_energy potential_energy forward_dynamics
  inverse_mass_matrix mass_matrix_factor mass_matrix_solve controller_terms
  operational_space_terms jacobian_dot)

set(DYNGEN_BIG_ARMS iiwa14 panda puma560 ur5)
# Variants of a sample arm for one feature, whose derivatives the arm's own variants check.
set(DYNGEN_NO_DERIVATIVES_ROBOTS puma560_reflected)

function(dyngen_numeric_tests robot robot_file variant)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/generated${variant})
  set(header ${dir}/${robot}.hpp)
  set(instances ${dir}/${robot}_instances.hpp ${dir}/${robot}_instances.cpp)
  set(flags)
  set(defines)
  # The instances are for double: T = float's strict warnings (-Wconversion, -Wdouble-promotion)
  # are the firmware tests' (tests/firmware: every sample robot's header, float, -Werror), and
  # inverse_dynamics<float> is instantiated by model_under_test.cpp itself, where it is checked.
  set(instantiate double)
  if(variant STREQUAL "_params")
    set(flags --symbolic-params --christoffel)
    set(defines DYNGEN_SYMBOLIC_PARAMS=1 DYNGEN_CHRISTOFFEL=1)
  endif()
  # inverse_dynamics in float is checked on each robot's default variant; the others print the
  # same arithmetic from other inputs.
  if(NOT variant STREQUAL "")
    list(APPEND defines DYNGEN_DOUBLE_ONLY=1)
  endif()
  # The YAML robots also get the Eigen adaptor (<robot>_eigen.hpp), checked against the header.
  set(eigen_header)
  if(variant STREQUAL "" OR variant STREQUAL "_params")
    list(APPEND flags --eigen)
    set(eigen_header ${dir}/${robot}_eigen.hpp)
    list(APPEND defines DYNGEN_EIGEN_HEADER="${robot}_eigen.hpp")
  endif()
  # _overlay: a URDF with the overlay <robot>_overlay.yaml next to it (motors, friction, payload).
  set(overlay)
  if(variant STREQUAL "_overlay")
    get_filename_component(robot_dir ${robot_file} DIRECTORY)
    set(overlay ${robot_dir}/${robot}_overlay.yaml)
    set(flags --overlay ${overlay})
    list(APPEND defines DYNGEN_OVERLAY_FILE="${overlay}")
  endif()
  # _urdf: the same suite on the URDFs in robots/urdf/ (read by dyngen's URDF importer). Their
  # links' frame functions (every link is a named frame) are left out: a third of each header's
  # compile time, and the frame checks run on the trees and on dual_arm_torso.yaml.
  # Nor do they get the derivatives of the dynamics (half of a 7-joint arm's header: CI time);
  # those are checked on every YAML robot, in both variants, and on the coupled ones.
  if(variant STREQUAL "_urdf" OR variant STREQUAL "_overlay")
    list(JOIN DYNGEN_URDF_VARIANT_FUNCTIONS "," functions)
    list(APPEND flags --frames none --functions ${functions})
  endif()
  # The --symbolic-params variant of the four big arms (no frames, no loops) too: its derivatives
  # are the default variant's program with parameter symbols, and the other nine robots check
  # them in both variants.
  if((variant STREQUAL "_params" AND robot IN_LIST DYNGEN_BIG_ARMS) OR
     robot IN_LIST DYNGEN_NO_DERIVATIVES_ROBOTS)
    list(JOIN DYNGEN_URDF_VARIANT_FUNCTIONS "," functions)
    list(APPEND flags --functions ${functions})
  endif()
  string(REPLACE ";" " " variant_text "${flags}")
  if(variant_text)
    set(variant_text "(${variant_text}) ")
  endif()
  # _tree: a kinematic tree of robots/urdf/trees/, read whole, with the functions of
  # DYNGEN_TREE_FUNCTIONS and, where DYNGEN_TREE_FRAMES_<robot> lists some, those frames only,
  # instantiated for double only: the checks of what is left out (C, the regressors, float) run
  # on the other robots, and the whole set would cost CI a minute for yumi alone. --name: the
  # file stem, since panda_with_fingers.urdf is <robot name="panda">.
  # _mimic: the same tree with its <mimic> couplings imposed (the default), the model functions
  # only, checked by the coupled checks; _tree reads the mimic joints as independent ones (the
  # peers' model).
  if(variant STREQUAL "_mimic")
    list(JOIN DYNGEN_MIMIC_FUNCTIONS "," functions)
    set(flags --name ${robot} --functions ${functions} --frames none)
    set(variant_text "(the model functions, mimic joints coupled) ")
    set(instantiate double)
    set(defines DYNGEN_FUNCTION_SUBSET=1 DYNGEN_DOUBLE_ONLY=1)
  endif()
  if(variant STREQUAL "_tree")
    list(JOIN DYNGEN_TREE_FUNCTIONS "," functions)
    set(flags --name ${robot} --functions ${functions} --ignore-mimic)
    set(variant_text "(the tree functions")
    if(DEFINED DYNGEN_TREE_FRAMES_${robot})
      list(JOIN DYNGEN_TREE_FRAMES_${robot} "," frames)
      list(APPEND flags --frames ${frames})
      string(APPEND variant_text ", some frames")
    endif()
    string(APPEND variant_text ") ")
    set(instantiate double)
    set(defines DYNGEN_FUNCTION_SUBSET=1 DYNGEN_DOUBLE_ONLY=1)
  endif()
  # --instantiate changes nothing in <robot>.hpp; it only adds the two instance files.
  add_custom_command(
    OUTPUT ${header} ${eigen_header} ${instances}
    COMMAND $<TARGET_FILE:dyngen> ${robot_file} -o ${dir} --quiet ${flags}
            --instantiate ${instantiate}
    DEPENDS dyngen ${robot_file} ${overlay} ${DYNGEN_TEMPLATE_FILES}
    COMMENT "dyngen: generating ${variant_text}${robot}.hpp"
    VERBATIM)
  # Included by header_compile_check.cpp, not compiled on its own.
  set_source_files_properties(${dir}/${robot}_instances.cpp PROPERTIES HEADER_FILE_ONLY ON)

  # The generated code must build warning-free as C++11 under the contract's host flags, with
  # the optimizer on (-O1: the flow-based warnings such as -Wmaybe-uninitialized need it; -O2
  # costs a third more compile time for the same warnings).
  set(check header_compile_check${variant}_${robot})
  add_library(${check} OBJECT header_compile_check.cpp ${header} ${instances})
  target_include_directories(${check} PRIVATE ${dir})
  target_compile_definitions(${check} PRIVATE
    DYNGEN_MODEL_HEADER="${robot}.hpp" DYNGEN_MODEL_INSTANCES_SOURCE="${robot}_instances.cpp"
    DYNGEN_MODEL_NAMESPACE=${robot} ${defines})
  set_target_properties(${check} PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
  target_compile_options(${check} PRIVATE -O1 -Wall -Wextra -Wpedantic -Wconversion -Werror)

  # The model as the checks see it: a static library, linked by its one entry point
  # dyngen_test::model_under_test(), which pulls in the instantiations.
  set(model dyngen_model${variant}_${robot})
  add_library(${model} STATIC model_under_test.cpp $<TARGET_OBJECTS:${check}> ${header}
                              ${instances} ${eigen_header})
  target_include_directories(${model} PRIVATE ${dir} ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${model} PRIVATE
    DYNGEN_MODEL_INSTANCES_HEADER="${robot}_instances.hpp"
    DYNGEN_MODEL_NAMESPACE=${robot}
    DYNGEN_ROBOT_FILE="${robot_file}" ${defines})
  target_link_libraries(${model} PUBLIC Eigen3::Eigen PRIVATE dyngen_runtime dyngen_warnings)
  # What it instantiates itself (T = dyngen_test::Dual, float, the JointTrig calls) is checked,
  # not timed: unoptimised, it compiles in half the time.
  target_compile_options(${model} PRIVATE -O0)

  string(REPLACE "_" "" prefix_variant "${variant}")
  if(prefix_variant)
    set(prefix_variant ".${prefix_variant}")
  endif()
  set(test test_generated${variant}_${robot})
  add_executable(${test})
  set(checks dyngen_numeric_checks)
  if(variant STREQUAL "_mimic" OR robot IN_LIST DYNGEN_COUPLED_ROBOTS)
    set(checks dyngen_coupled_checks)
  endif()
  target_link_libraries(${test} PRIVATE ${checks} dyngen_self_checks ${model})
  gtest_discover_tests(${test} TEST_PREFIX "${robot}${prefix_variant}." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS fast)

  if(NOT variant STREQUAL "_params" AND NOT variant STREQUAL "_tree" AND
     NOT checks STREQUAL "dyngen_coupled_checks")  # _tree: no regressors
    set(identification test_identification${variant}_${robot})
    add_executable(${identification})
    target_link_libraries(${identification} PRIVATE dyngen_identification_checks ${model})
    gtest_discover_tests(${identification} TEST_PREFIX "${robot}${prefix_variant}."
                         DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fast)
  endif()
endfunction()

# The robot files with couplings (a `coupling:` key).
set(DYNGEN_COUPLED_ROBOTS)
foreach(robot_file IN LISTS DYNGEN_SAMPLE_ROBOTS)
  file(STRINGS ${robot_file} coupling_lines REGEX "^ *coupling:")
  if(coupling_lines)
    get_filename_component(robot ${robot_file} NAME_WE)
    list(APPEND DYNGEN_COUPLED_ROBOTS ${robot})
  endif()
endforeach()
foreach(robot_file IN LISTS DYNGEN_SAMPLE_ROBOTS)
  get_filename_component(robot ${robot_file} NAME_WE)
  dyngen_numeric_tests(${robot} ${robot_file} "")
  dyngen_numeric_tests(${robot} ${robot_file} "_params")
endforeach()
# The rotor model of the toolboxes (rotor_model: reflected: k_r^2 I_m on b_ii alone) on the
# PUMA 560 whose motors RTB publishes.
dyngen_numeric_tests(puma560_reflected
                     ${PROJECT_SOURCE_DIR}/tests/data/rotors/puma560_reflected.yaml "")
# Smooth Coulomb friction (sigmoid and tanh) on a 3-joint arm, both variants.
dyngen_numeric_tests(smooth_friction_arm
                     ${PROJECT_SOURCE_DIR}/tests/data/friction/smooth_friction_arm.yaml "")
dyngen_numeric_tests(smooth_friction_arm
                     ${PROJECT_SOURCE_DIR}/tests/data/friction/smooth_friction_arm.yaml "_params")
# Couplings no sample robot has (offsets without rational sines, a large total degree): the
# coupled checks, with numeric parameters.
list(APPEND DYNGEN_COUPLED_ROBOTS offsets_and_degrees)
dyngen_numeric_tests(offsets_and_degrees
                     ${PROJECT_SOURCE_DIR}/tests/data/coupled/offsets_and_degrees.yaml "")
file(GLOB DYNGEN_SAMPLE_URDFS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/urdf/*.urdf)
foreach(robot_file IN LISTS DYNGEN_SAMPLE_URDFS)
  get_filename_component(robot ${robot_file} NAME_WE)
  dyngen_numeric_tests(${robot} ${robot_file} "_urdf")
  get_filename_component(robot_dir ${robot_file} DIRECTORY)
  if(EXISTS ${robot_dir}/${robot}_overlay.yaml)
    dyngen_numeric_tests(${robot} ${robot_file} "_overlay")
  endif()
endforeach()

# The kinematic trees (robots/urdf/trees/SOURCES.md): the suite of _urdf on the functions below,
# with the frame checks (frame_* against the runtime, finite differences, J^T h) and the
# structural zeros of a tree; the peer cross-checks (tests/peers) link the same model. yumi's 23
# links would double its frame functions' compile time: its frames are the base, each arm's
# first, middle and last link, each gripper's base and fingers.
# The controller functions (forward dynamics, B^-1, the factor and its solve) are checked on a
# tree by dual_arm_torso.yaml (every function, the factor's tree zeros included) and, on these
# trees with their mimic joints coupled, by the _mimic variants: left out here for CI time.
set(DYNGEN_TREE_FUNCTIONS
  forward_kinematics jacobian jacobian_dot_qd mass_matrix gravity inverse_dynamics coriolis_vector
  nonlinear_effects kinetic_energy potential_energy frame_poses frame_jacobians
  frame_jacobians_local frame_jacobians_dot_qd inverse_dynamics_with_wrenches jacobian_dot)
set(DYNGEN_TREE_FRAMES_yumi
  world yumi_body yumi_link_1_r yumi_link_4_r yumi_link_7_r gripper_r_base gripper_r_finger_r
  gripper_r_finger_l yumi_link_1_l yumi_link_4_l gripper_l_base gripper_l_finger_r
  gripper_l_finger_l)
file(GLOB DYNGEN_SAMPLE_TREES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/urdf/trees/*.urdf)
set(DYNGEN_MIMIC_FUNCTIONS
  forward_kinematics jacobian jacobian_dot_qd mass_matrix gravity inverse_dynamics coriolis_vector
  nonlinear_effects kinetic_energy potential_energy forward_dynamics inverse_mass_matrix
  jacobian_dot)
foreach(robot_file IN LISTS DYNGEN_SAMPLE_TREES)
  get_filename_component(robot ${robot_file} NAME_WE)
  dyngen_numeric_tests(${robot} ${robot_file} "_tree")
  file(STRINGS ${robot_file} mimic_lines REGEX "<mimic ")
  if(mimic_lines)
    dyngen_numeric_tests(${robot} ${robot_file} "_mimic")
  endif()
endforeach()

# A parameter set that exists only in the link-frame form (tests/data/forms/panda_visp_ros.yaml,
# kept as written with physical_consistency: false): its header against the --symbolic-params
# header at the published vector, which the test reads from the file itself (yaml-cpp). Three
# functions of each: what the comparison needs, at a fraction of the whole header's build time.
set(published_file ${PROJECT_SOURCE_DIR}/tests/data/forms/panda_visp_ros.yaml)
set(published_dir ${CMAKE_CURRENT_BINARY_DIR}/generated_published)
set(published_headers ${published_dir}/panda_visp_ros.hpp ${published_dir}/panda_visp_ros_params.hpp)
add_custom_command(
  OUTPUT ${published_headers}
  COMMAND $<TARGET_FILE:dyngen> ${published_file} -o ${published_dir} --quiet
          --functions inverse_dynamics,mass_matrix,gravity
  COMMAND $<TARGET_FILE:dyngen> ${published_file} -o ${published_dir} --quiet
          --functions inverse_dynamics,mass_matrix,gravity --symbolic-params
          --name panda_visp_ros_params
  DEPENDS dyngen ${published_file} ${DYNGEN_TEMPLATE_FILES}
  COMMENT "dyngen: generating the link-frame Panda (numeric and --symbolic-params)"
  VERBATIM)
add_executable(test_published_parameters published_parameters_test.cpp ${published_headers})
target_include_directories(test_published_parameters PRIVATE ${published_dir})
target_compile_definitions(test_published_parameters PRIVATE
  DYNGEN_PUBLISHED_FILE="${published_file}"
  DYNGEN_PUBLISHED_HEADER="${published_dir}/panda_visp_ros.hpp")
target_link_libraries(test_published_parameters PRIVATE GTest::gtest_main yaml-cpp dyngen_warnings)
gtest_discover_tests(test_published_parameters TEST_PREFIX "published." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS fast)
