# For every URDF in robots/urdf/: generate its header at build time with the real dyngen executable,
# then check it against three independent dynamics libraries (MuJoCo, DART, Orocos KDL) that load
# the same URDF. The peers are required: scripts/packages.txt installs them.
# Every missing peer is listed in one message, with its Debian package.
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
find_package(PkgConfig REQUIRED)
pkg_check_modules(DYNGEN_PEER_KDL QUIET IMPORTED_TARGET orocos-kdl)
if(NOT DYNGEN_PEER_KDL_FOUND)
  list(APPEND DYNGEN_PEER_MISSING "Orocos KDL (liborocos-kdl-dev)")
endif()
pkg_check_modules(DYNGEN_PEER_URDFDOM QUIET IMPORTED_TARGET urdfdom)
if(NOT DYNGEN_PEER_URDFDOM_FOUND)
  list(APPEND DYNGEN_PEER_MISSING "urdfdom (liburdfdom-dev)")
endif()
pkg_check_modules(DYNGEN_PEER_TINYXML2 QUIET IMPORTED_TARGET tinyxml2)
if(NOT DYNGEN_PEER_TINYXML2_FOUND)
  list(APPEND DYNGEN_PEER_MISSING "TinyXML-2 (libtinyxml2-dev, installed with libdart-utils-urdf-dev)")
endif()
if(DYNGEN_PEER_MISSING)
  list(JOIN DYNGEN_PEER_MISSING "\n  " missing)
  message(FATAL_ERROR
    "The cross-check tests in tests/peers need these libraries, not found:\n  ${missing}\n"
    "Install the Debian packages listed in scripts/packages.txt (scripts/bootstrap.sh does), or "
    "configure with -DDYNGEN_BUILD_TESTS=OFF to build without the tests.")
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

file(GLOB DYNGEN_PEER_URDFS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/urdf/*.urdf)
file(GLOB DYNGEN_TEMPLATE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*)
foreach(robot_file IN LISTS DYNGEN_PEER_URDFS)
  get_filename_component(robot ${robot_file} NAME_WE)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(header ${dir}/${robot}.hpp)
  add_custom_command(
    OUTPUT ${header}
    COMMAND $<TARGET_FILE:dyngen> ${robot_file} -o ${dir} --quiet
    DEPENDS dyngen ${robot_file} ${DYNGEN_TEMPLATE_FILES}
    COMMENT "dyngen: generating ${robot}.hpp for the peer cross-check"
    VERBATIM)
  set(test test_peers_${robot})
  add_executable(${test} peer_crosscheck_test.cpp ${header})
  target_include_directories(${test} PRIVATE ${dir})
  target_compile_definitions(${test} PRIVATE
    DYNGEN_MODEL_HEADER="${robot}.hpp"
    DYNGEN_MODEL_NAMESPACE=${robot}
    DYNGEN_URDF_FILE="${robot_file}")
  target_link_libraries(${test} PRIVATE dyngen_peers GTest::gtest_main dyngen_warnings)
  gtest_discover_tests(${test} TEST_PREFIX "peers.${robot}." DISCOVERY_TIMEOUT 60)
endforeach()
