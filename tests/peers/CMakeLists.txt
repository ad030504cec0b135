# For every URDF in robots/urdf/ and robots/urdf/trees/: the header dyngen generates from it at
# build time (the numeric tests' _urdf or _tree variant, tests/numeric/CMakeLists.txt, generated and
# compiled once for both) against three independent dynamics libraries (MuJoCo, DART, Orocos KDL)
# that load the same URDF.
# scripts/packages.txt installs them, and CI runs these tests; without them the tests are left out,
# the configure says which are missing, and the CTest test peers.missing_libraries reports them as
# skipped.
set(DYNGEN_PEER_MISSING)

# Not find_package(mujoco): Debian's mujocoConfig.cmake lists /usr/include/libqhull_r/, which no
# package it depends on installs, as an include directory, and CMake rejects the target.
find_path(DYNGEN_PEER_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(DYNGEN_PEER_MUJOCO_LIBRARY mujoco)
if(NOT DYNGEN_PEER_MUJOCO_INCLUDE_DIR OR NOT DYNGEN_PEER_MUJOCO_LIBRARY)
  list(APPEND DYNGEN_PEER_MISSING "MuJoCo (libmujoco-dev)")
endif()
find_package(DART CONFIG QUIET COMPONENTS utils-urdf)
if(NOT DART_FOUND)
  list(APPEND DYNGEN_PEER_MISSING "DART and its URDF loader (libdart-dev libdart-utils-urdf-dev)")
endif()
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(DYNGEN_PEER_KDL QUIET IMPORTED_TARGET orocos-kdl)
  pkg_check_modules(DYNGEN_PEER_URDFDOM QUIET IMPORTED_TARGET urdfdom)
  pkg_check_modules(DYNGEN_PEER_TINYXML2 QUIET IMPORTED_TARGET tinyxml2)
else()
  list(APPEND DYNGEN_PEER_MISSING "pkg-config (pkg-config), to find the three below")
endif()
if(NOT DYNGEN_PEER_KDL_FOUND)
  list(APPEND DYNGEN_PEER_MISSING "Orocos KDL (liborocos-kdl-dev)")
endif()
if(NOT DYNGEN_PEER_URDFDOM_FOUND)
  list(APPEND DYNGEN_PEER_MISSING "urdfdom (liburdfdom-dev)")
endif()
if(NOT DYNGEN_PEER_TINYXML2_FOUND)
  list(APPEND DYNGEN_PEER_MISSING "TinyXML-2 (libtinyxml2-dev, installed with libdart-utils-urdf-dev)")
endif()
if(DYNGEN_PEER_MISSING)
  list(JOIN DYNGEN_PEER_MISSING "\n  " missing)
  set(advice "Install the Debian packages listed in scripts/packages.txt (scripts/bootstrap.sh does).")
  message(WARNING "The cross-check tests in tests/peers need these libraries, not found:\n"
                  "  ${missing}\nThey are left out (CTest reports peers.missing_libraries as "
                  "skipped). ${advice}")
  # A test that says so in every run, instead of a silent hole in the suite.
  list(JOIN DYNGEN_PEER_MISSING ", " missing)
  add_test(NAME peers.missing_libraries
    COMMAND ${CMAKE_COMMAND} -E echo
            "dyngen peer tests SKIPPED: not found at configure time: ${missing}. ${advice}")
  set_tests_properties(peers.missing_libraries PROPERTIES
    SKIP_REGULAR_EXPRESSION "dyngen peer tests SKIPPED" LABELS integration)
  return()
endif()
add_library(dyngen_peer_mujoco INTERFACE)
target_include_directories(dyngen_peer_mujoco SYSTEM INTERFACE ${DYNGEN_PEER_MUJOCO_INCLUDE_DIR})
target_link_libraries(dyngen_peer_mujoco INTERFACE ${DYNGEN_PEER_MUJOCO_LIBRARY})

# The peers do not depend on the robot: built once.
add_library(dyngen_peers STATIC robot.cpp mujoco_peer.cpp dart_peer.cpp kdl_peer.cpp)
target_include_directories(dyngen_peers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dyngen_peers
  PUBLIC Eigen3::Eigen
  PRIVATE dyngen_peer_mujoco dart dart-utils-urdf PkgConfig::DYNGEN_PEER_KDL
          PkgConfig::DYNGEN_PEER_URDFDOM PkgConfig::DYNGEN_PEER_TINYXML2 dyngen_warnings)

# The cross-check does not depend on the robot either: compiled once (OBJECT, so that its tests
# stay registered), against the model description of tests/support/model_under_test.hpp. Each
# robot's executable links it with the _urdf variant's model library of tests/numeric.
add_library(dyngen_peer_checks OBJECT peer_crosscheck_test.cpp)
target_include_directories(dyngen_peer_checks PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(dyngen_peer_checks PUBLIC dyngen_peers GTest::gtest_main
                      PRIVATE dyngen_warnings)

file(GLOB DYNGEN_PEER_URDFS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/urdf/*.urdf)
file(GLOB DYNGEN_PEER_TREES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/urdf/trees/*.urdf)
foreach(robot_file IN LISTS DYNGEN_PEER_URDFS DYNGEN_PEER_TREES)
  get_filename_component(robot ${robot_file} NAME_WE)
  get_filename_component(robot_dir ${robot_file} DIRECTORY)
  set(model dyngen_model_urdf_${robot})
  if(robot_dir MATCHES "/trees$")
    set(model dyngen_model_tree_${robot})
  endif()
  set(test test_peers_${robot})
  add_executable(${test})
  target_link_libraries(${test} PRIVATE dyngen_peer_checks ${model})
  gtest_discover_tests(${test} TEST_PREFIX "peers.${robot}." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS integration)
endforeach()
