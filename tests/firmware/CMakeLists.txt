# The checked-in generated headers on firmware targets, per robot (firmware.<check>.<robot>):
#   m4_compile     every generated function, T = float, compiles warning-free for a Cortex-M4F
#                  under firmware flags (-Werror), the header as it is
#   m4_symbols     the object needs nothing but sinf/cosf and mem* (no heap, no exceptions, no
#                  double-precision code) and has no static state or constructors
#   m4_size        code size and stack use per function, and the flash the functions take linked
#                  against newlib (a Markdown table)
#   qemu_accuracy  float on emulated ARM against double on the host, per function
# and firmware.report, which gathers the tables into firmware_report.md in this build directory.
#
# All of them are in the test tier `integration` (and labelled `firmware`).
#
# Everything runs at test time with the cross tools, on nothing but the headers: no target of the
# project is needed, so this directory also works alone (add_subdirectory it from a project of
# its own, with DYNGEN_FIRMWARE_HEADER_DIR pointing at the headers). Tools that are missing skip
# the tests that need them. Debian: gcc-arm-none-eabi libnewlib-arm-none-eabi
# libstdc++-arm-none-eabi-newlib g++-arm-linux-gnueabihf qemu-user.
set(DYNGEN_FIRMWARE_HEADER_DIR "${PROJECT_SOURCE_DIR}/generated" CACHE PATH
    "The generated headers that the firmware tests check (every *.hpp but *_eigen.hpp)")
file(GLOB DYNGEN_FIRMWARE_HEADERS CONFIGURE_DEPENDS ${DYNGEN_FIRMWARE_HEADER_DIR}/*.hpp)
# The Eigen adaptors (dyngen --eigen) are for hosts, not firmware.
list(FILTER DYNGEN_FIRMWARE_HEADERS EXCLUDE REGEX "_eigen\\.hpp$")
# For the CI's 10 minutes the iiwa 14 is left out by default: a second 7-joint serial arm, with
# the Panda's code paths, whose compile and qemu checks took 55 s of the suite's CPU time.
# -DDYNGEN_FIRMWARE_SKIP= checks every header.
set(DYNGEN_FIRMWARE_SKIP iiwa14 CACHE STRING
    "Robots (header stems) the firmware tests leave out, semicolon-separated")
foreach(skipped IN LISTS DYNGEN_FIRMWARE_SKIP)
  list(FILTER DYNGEN_FIRMWARE_HEADERS EXCLUDE REGEX "/${skipped}\\.hpp$")
endforeach()
if(NOT DYNGEN_FIRMWARE_HEADERS)
  message(WARNING "firmware tests: no headers in ${DYNGEN_FIRMWARE_HEADER_DIR}")
  return()
endif()

find_program(DYNGEN_ARM_NONE_EABI_GXX arm-none-eabi-g++)
find_program(DYNGEN_ARM_NONE_EABI_NM arm-none-eabi-nm)
find_program(DYNGEN_ARM_NONE_EABI_SIZE arm-none-eabi-size)
find_program(DYNGEN_ARM_LINUX_GXX arm-linux-gnueabihf-g++)
find_program(DYNGEN_QEMU_ARM qemu-arm)
foreach(tool IN ITEMS DYNGEN_ARM_NONE_EABI_GXX DYNGEN_ARM_LINUX_GXX DYNGEN_QEMU_ARM)
  if(NOT ${tool})
    message(STATUS "firmware tests: ${tool} not found; the tests that need it will be skipped")
  endif()
endforeach()

# Random states per robot for the accuracy test: 2000 takes a few seconds under qemu for the
# 7-joint arms, and gives the worst case a fair chance to show.
set(DYNGEN_FIRMWARE_STATES 2000)
# The bound on every function's worst error over the states, per state
# max_i |f_i - d_i| / max(max_i |d_i|, 1% of the largest max_i |d_i| over the states) (the floor
# and why: firmware_accuracy.cpp). Float's unit roundoff is 6e-8; the closed forms are sums of up
# to hundreds of rounded products, and newlib's and glibc's sinf/cosf add an ulp or so each.
# Measured on the sample robots (GCC 12, glibc 2.36): medians 1e-8 to 2e-7; the worst at the
# test's 2000 states 5.0e-6 (ur5's potential energy near a zero of it), and at 20000 states
# 1.3e-5 (puma560's Coriolis vector). 5e-5 leaves a factor of 10 over the first and 4 over the
# second for other compilers, libms and contraction choices, and still fails a formulation that
# loses three or more digits to cancellation, or code that silently drops below float.
set(DYNGEN_FIRMWARE_ERROR_BOUND 5e-5)

# A skipped test prints this (the scripts' message when a tool is missing).
set(skip_marker "dyngen firmware test SKIPPED")
set(robots)
foreach(header IN LISTS DYNGEN_FIRMWARE_HEADERS)
  get_filename_component(robot ${header} NAME_WE)
  list(APPEND robots ${robot})
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${robot})
  set(m4 -DROBOT=${robot} -DHEADER=${header} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
      -DWORK_DIR=${dir}/m4 -DCXX=${DYNGEN_ARM_NONE_EABI_GXX} -DNM=${DYNGEN_ARM_NONE_EABI_NM}
      -DSIZE=${DYNGEN_ARM_NONE_EABI_SIZE} -DREPORT=${dir}/m4_size.md)
  set(m4_script ${CMAKE_CURRENT_SOURCE_DIR}/check_cortex_m4.cmake)
  add_test(NAME firmware.m4_compile.${robot}
    COMMAND ${CMAKE_COMMAND} -DCHECK=compile ${m4} -P ${m4_script})
  add_test(NAME firmware.m4_symbols.${robot}
    COMMAND ${CMAKE_COMMAND} -DCHECK=symbols ${m4} -P ${m4_script})
  add_test(NAME firmware.m4_size.${robot}
    COMMAND ${CMAKE_COMMAND} -DCHECK=size ${m4} -P ${m4_script})
  # The object of m4_compile is the input of the other two (a fixture, so that running one alone
  # compiles first).
  set_tests_properties(firmware.m4_compile.${robot} PROPERTIES
    FIXTURES_SETUP dyngen_firmware_m4_${robot})
  set_tests_properties(firmware.m4_symbols.${robot} firmware.m4_size.${robot} PROPERTIES
    FIXTURES_REQUIRED dyngen_firmware_m4_${robot})

  add_test(NAME firmware.qemu_accuracy.${robot}
    COMMAND ${CMAKE_COMMAND} -DROBOT=${robot} -DHEADER=${header}
            -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DWORK_DIR=${dir}/qemu
            -DTARGET_CXX=${DYNGEN_ARM_LINUX_GXX} -DQEMU=${DYNGEN_QEMU_ARM}
            -DHOST_CXX=${CMAKE_CXX_COMPILER} -DSTATES=${DYNGEN_FIRMWARE_STATES}
            -DBOUND=${DYNGEN_FIRMWARE_ERROR_BOUND} -DREPORT=${dir}/qemu_accuracy.md
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_qemu_accuracy.cmake)
  set_tests_properties(firmware.qemu_accuracy.${robot} PROPERTIES TIMEOUT 300)

  set_tests_properties(firmware.m4_compile.${robot} firmware.m4_symbols.${robot}
                       firmware.m4_size.${robot} firmware.qemu_accuracy.${robot} PROPERTIES
    SKIP_REGULAR_EXPRESSION "${skip_marker}" LABELS "firmware;integration")
endforeach()

# The tables of all robots in one file, after the tests that write them (DEPENDS orders without
# requiring: a skipped robot test leaves its table out, named as missing).
string(REPLACE ";" "," robot_list "${robots}")
add_test(NAME firmware.report
  COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR} -DROBOTS=${robot_list}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/firmware_report.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/collect_report.cmake)
list(TRANSFORM robots PREPEND firmware.m4_size. OUTPUT_VARIABLE size_tests)
list(TRANSFORM robots PREPEND firmware.qemu_accuracy. OUTPUT_VARIABLE accuracy_tests)
set_tests_properties(firmware.report PROPERTIES DEPENDS "${size_tests};${accuracy_tests}"
                     LABELS "firmware;integration")
