# peer_bench: dyngen's generated code against its runtime Newton-Euler, Orocos KDL, DART and
# MuJoCo on the URDF robots and the kinematic trees of robots/urdf/trees/ (see peer_bench.cpp;
# bench/run_peer_bench.sh runs it). Excluded from
# the default build (the top-level CMakeLists.txt adds this directory EXCLUDE_FROM_ALL) and not a
# CTest test: `ninja peer_bench peer_bench_callgrind` builds it.
#
# It reuses the tests' support library (the runtime chain from a URDF) and the tests/peers
# loaders, so it needs the test build with the peer libraries found, and Google Benchmark;
# without them it is skipped.
if(NOT TARGET dyngen_test_support OR NOT TARGET dyngen_peer_mujoco)
  message(STATUS "bench: peer_bench needs DYNGEN_BUILD_TESTS=ON and the peer libraries "
                 "(tests/peers: MuJoCo, DART, KDL); skipped")
  return()
endif()
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "bench: Google Benchmark not found (Debian: libbenchmark-dev); peer_bench skipped")
  return()
endif()
if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  message(WARNING "bench: peer_bench timings are meant for CMAKE_BUILD_TYPE=Release")
endif()

# The peer libraries, as tests/peers finds them (its imported targets are local to its directory;
# dyngen_peer_mujoco exists only when tests/peers found them all).
find_package(DART CONFIG REQUIRED COMPONENTS utils-urdf)
find_package(PkgConfig REQUIRED)
pkg_check_modules(DYNGEN_BENCH_KDL REQUIRED IMPORTED_TARGET orocos-kdl)
pkg_check_modules(DYNGEN_BENCH_URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(DYNGEN_BENCH_TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)

# The headers, generated at build time by the real dyngen, exactly as tests/peers does.
set(DYNGEN_BENCH_ROBOTS puma560 ur5 panda iiwa14)
set(DYNGEN_BENCH_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(GLOB DYNGEN_BENCH_TEMPLATE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*)
foreach(robot IN LISTS DYNGEN_BENCH_ROBOTS)
  set(urdf ${PROJECT_SOURCE_DIR}/robots/urdf/${robot}.urdf)
  add_custom_command(
    OUTPUT ${DYNGEN_BENCH_GENERATED}/${robot}.hpp
    COMMAND $<TARGET_FILE:dyngen> ${urdf} -o ${DYNGEN_BENCH_GENERATED} --quiet
    DEPENDS dyngen ${urdf} ${DYNGEN_BENCH_TEMPLATE_FILES}
    COMMENT "dyngen: generating ${robot}.hpp for the peer benchmark"
    VERBATIM)
endforeach()

# The kinematic trees of robots/urdf/trees/ (issue 16), read whole, with the functions
# tree_kernels.cpp times and the one named frame (a URDF link) whose pose and Jacobian it times:
# frame_poses and frame_jacobians then compute that frame alone, as each peer's call does.
# --name: panda_with_fingers.urdf's <robot name="panda"> would clash with the serial panda.
# --ignore-mimic: the peers drive the mimic fingers as independent joints, so the timed models
# have every joint (the coupled model is smaller still).
set(DYNGEN_BENCH_TREES yumi panda_with_fingers)
set(DYNGEN_BENCH_TREE_FRAME_yumi yumi_link_7_r)
set(DYNGEN_BENCH_TREE_FRAME_panda_with_fingers panda_hand)
set(DYNGEN_BENCH_TREE_FUNCTIONS inverse_dynamics,mass_matrix,gravity,frame_poses,frame_jacobians)
foreach(robot IN LISTS DYNGEN_BENCH_TREES)
  set(urdf ${PROJECT_SOURCE_DIR}/robots/urdf/trees/${robot}.urdf)
  add_custom_command(
    OUTPUT ${DYNGEN_BENCH_GENERATED}/${robot}.hpp
    COMMAND $<TARGET_FILE:dyngen> ${urdf} -o ${DYNGEN_BENCH_GENERATED} --quiet --name ${robot}
            --ignore-mimic --functions ${DYNGEN_BENCH_TREE_FUNCTIONS} --frames ${DYNGEN_BENCH_TREE_FRAME_${robot}}
    DEPENDS dyngen ${urdf} ${DYNGEN_BENCH_TEMPLATE_FILES}
    COMMENT "dyngen: generating ${robot}.hpp (tree) for the peer benchmark"
    VERBATIM)
endforeach()

# One executable per instruction set: `peer_bench` is timed, compiled for this machine;
# `peer_bench_callgrind` is the same code without AVX-512, which valgrind cannot execute, for the
# instruction counts. Both -O3 (CMake's Release) plus the given flags, for the generated code, the
# kernels and the inline Eigen/DART/KDL code they instantiate. The libraries themselves (dyngen's
# runtime, Debian's KDL, DART and MuJoCo) keep the flags they were built with.
# EIGEN_MAX_ALIGN_BYTES=16 and EIGEN_MALLOC_ALREADY_ALIGNED=1 keep Eigen's ABI that of those
# generic x86-64 builds: with AVX, Eigen's default alignment would change the layout of DART's
# classes, and Eigen would free with its own aligned allocator vectors that KDL and DART
# allocated with malloc (a crash). The generated code does not use Eigen.
function(dyngen_add_peer_bench target)
  set(flags ${ARGN})
  set(definitions EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1)
  set(objects)
  foreach(robot IN LISTS DYNGEN_BENCH_ROBOTS DYNGEN_BENCH_TREES)
    set(lib ${target}_${robot})
    if(robot IN_LIST DYNGEN_BENCH_TREES)
      set(kernels tree_kernels.cpp)
      set(urdf ${PROJECT_SOURCE_DIR}/robots/urdf/trees/${robot}.urdf)
    else()
      set(kernels generated_kernels.cpp)
      set(urdf ${PROJECT_SOURCE_DIR}/robots/urdf/${robot}.urdf)
    endif()
    add_library(${lib} OBJECT ${kernels} ${DYNGEN_BENCH_GENERATED}/${robot}.hpp)
    target_include_directories(${lib} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_include_directories(${lib} SYSTEM PRIVATE ${DYNGEN_BENCH_GENERATED})
    target_compile_definitions(${lib} PRIVATE
      DYNGEN_MODEL_HEADER="${robot}.hpp"
      DYNGEN_MODEL_NAMESPACE=${robot}
      DYNGEN_URDF_FILE="${urdf}"
      ${definitions})
    target_compile_options(${lib} PRIVATE ${flags})
    target_link_libraries(${lib} PRIVATE Eigen3::Eigen benchmark::benchmark dyngen_warnings)
    list(APPEND objects $<TARGET_OBJECTS:${lib}>)
  endforeach()
  add_executable(${target}
    peer_bench.cpp peer_kernels.cpp ${objects})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                               ${PROJECT_SOURCE_DIR}/tests/peers)
  target_compile_options(${target} PRIVATE ${flags})
  target_compile_definitions(${target} PRIVATE ${definitions})
  target_link_libraries(${target} PRIVATE
    dyngen_peers dyngen_test_support dyngen_runtime dyngen_peer_mujoco dart dart-utils-urdf
    PkgConfig::DYNGEN_BENCH_KDL PkgConfig::DYNGEN_BENCH_URDFDOM PkgConfig::DYNGEN_BENCH_TINYXML2
    benchmark::benchmark Eigen3::Eigen dyngen_warnings)
endfunction()

dyngen_add_peer_bench(peer_bench -march=native)
dyngen_add_peer_bench(peer_bench_callgrind -march=native -mno-avx512f)
