# Runs every generated function of one robot in float on emulated ARM and compares it with double
# on the host (see firmware_accuracy.cpp): builds the float program with arm-linux-gnueabihf-g++
# (static, so qemu-arm needs no ARM sysroot), runs it under qemu-arm for STATES random states,
# builds the double program with the host compiler and lets it compare. Fails when a function's
# worst normwise relative error exceeds BOUND; the table goes to REPORT either way.
#
#   cmake -DROBOT=<name> -DHEADER=<generated/x.hpp> -DSOURCE_DIR=<tests/firmware>
#         -DWORK_DIR=<dir> -DTARGET_CXX=<arm-linux-gnueabihf-g++> -DQEMU=<qemu-arm>
#         -DHOST_CXX=<c++> -DSTATES=<n> -DBOUND=<b> -DREPORT=<table.md> -P check_qemu_accuracy.cmake
# A missing cross compiler or emulator skips the test (the marker that SKIP_REGULAR_EXPRESSION
# matches).
cmake_minimum_required(VERSION 3.25)  # the policies of the project (IN_LIST)
foreach(required IN ITEMS ROBOT HEADER SOURCE_DIR WORK_DIR TARGET_CXX QEMU HOST_CXX STATES BOUND
                          REPORT)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "check_qemu_accuracy.cmake: -D${required}=... is required")
  endif()
endforeach()
# Before anything can skip: no table of an earlier run may stand for this one.
file(REMOVE_RECURSE "${WORK_DIR}")
file(REMOVE "${REPORT}")
foreach(tool IN ITEMS TARGET_CXX QEMU)
  if(NOT ${tool} OR NOT EXISTS "${${tool}}")
    message("dyngen firmware test SKIPPED: ${tool} is not installed (${${tool}}); "
            "Debian: g++-arm-linux-gnueabihf qemu-user")
    return()
  endif()
endforeach()

file(MAKE_DIRECTORY "${WORK_DIR}")

# run(<what> <command>...): runs the command in WORK_DIR, fails the test with its output if it
# fails or says anything (the sources are warning-free under these flags).
function(run what)
  string(REPLACE ";" " " command_text "${ARGN}")
  message("${command_text}")
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE status
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0 OR NOT "${out}${err}" STREQUAL "")
    message(FATAL_ERROR "${what} failed (exit status ${status}):\n${out}${err}")
  endif()
endfunction()

set(model -std=c++11 -Wall -Wextra "-DDYNGEN_MODEL_HEADER=\"${HEADER}\""
    -DDYNGEN_MODEL_NAMESPACE=${ROBOT})
# The kernels as the Cortex-M4F check builds them (-Os, no exceptions, no RTTI), for the ARMv7-A
# of Debian's armhf with VFPv4: the same single-precision instructions as the M4F's fpv4-sp-d16,
# fused multiply-add included, so GCC contracts the same expressions the firmware build does.
set(target_flags -Os -mfpu=vfpv4-d16 -mfloat-abi=hard -fno-exceptions -fno-rtti ${model})
run("compiling the float kernels for ARM" ${TARGET_CXX} ${target_flags}
    -c "${SOURCE_DIR}/firmware_kernels.cpp" -o kernels_arm.o)
# The driver only draws states and writes bytes: no contraction, so that it draws exactly the
# doubles the host draws (the host checks it does).
run("compiling the ARM driver" ${TARGET_CXX} ${target_flags} -ffp-contract=off
    -DDYNGEN_FW_TARGET -c "${SOURCE_DIR}/firmware_accuracy.cpp" -o accuracy_arm.o)
run("linking the ARM program" ${TARGET_CXX} -static kernels_arm.o accuracy_arm.o
    -o firmware_accuracy_arm)
# The reference: the same kernels in double, without contraction so that it is the same on every
# host.
run("compiling the double reference" ${HOST_CXX} -O2 -ffp-contract=off ${model}
    -DDYNGEN_FW_SCALAR=double "${SOURCE_DIR}/firmware_kernels.cpp"
    "${SOURCE_DIR}/firmware_accuracy.cpp" -o firmware_accuracy_host)

message("${QEMU} firmware_accuracy_arm ${STATES} > float_outputs.bin")
execute_process(COMMAND "${QEMU}" ./firmware_accuracy_arm ${STATES} WORKING_DIRECTORY "${WORK_DIR}"
                OUTPUT_FILE "${WORK_DIR}/float_outputs.bin" RESULT_VARIABLE status
                ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the float program failed under qemu-arm (exit status ${status}):\n${err}")
endif()

execute_process(COMMAND ./firmware_accuracy_host float_outputs.bin "${REPORT}" ${BOUND}
                WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE status OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
message("${out}${err}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${ROBOT}: float on ARM is not within ${BOUND} of double (exit status "
                      "${status}); see above and ${REPORT}")
endif()
