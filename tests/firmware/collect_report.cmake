# Concatenates the per-robot tables of the firmware tests (m4_size.md, qemu_accuracy.md in
# BINARY_DIR/<robot>/) into OUTPUT, ready to paste into bench/RESULTS.md. Each test deletes its
# table before it starts, so a table that a skipped or failed test did not write is named as
# missing, not taken from an earlier run (only a test left out of this run keeps its old table).
#
#   cmake -DBINARY_DIR=<dir> -DROBOTS=<a,b,...> -DOUTPUT=<report.md> -P collect_report.cmake
cmake_minimum_required(VERSION 3.25)  # the policies of the project (IN_LIST)
foreach(required IN ITEMS BINARY_DIR ROBOTS OUTPUT)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "collect_report.cmake: -D${required}=... is required")
  endif()
endforeach()
string(REPLACE "," ";" ROBOTS "${ROBOTS}")
string(CONCAT report "## Generated code on firmware targets\n\n"
    "Written by the CTest tests firmware.* (tests/firmware/).\n\n")
set(missing)
foreach(part IN ITEMS m4_size qemu_accuracy)
  if(part STREQUAL "m4_size")
    string(APPEND report "### Code size and stack use on a Cortex-M4F\n\n")
  else()
    string(CONCAT intro "### Float accuracy on emulated ARM\n\n"
           "Float: the same wrappers built with arm-linux-gnueabihf-g++ `-Os -mfpu=vfpv4-d16 "
           "-mfloat-abi=hard` (the M4F's single-precision instructions, fused multiply-add "
           "included), static glibc's sinf/cosf, run under qemu-arm. Double: the host compiler, "
           "`-O2 -ffp-contract=off`, at the very float inputs.\n\n")
    string(APPEND report "${intro}")
  endif()
  foreach(robot IN LISTS ROBOTS)
    set(table "${BINARY_DIR}/${robot}/${part}.md")
    if(EXISTS "${table}")
      file(READ "${table}" text)
      string(APPEND report "${text}")
    else()
      string(APPEND report
             "#### ${robot}: no table (firmware.${part}.${robot} skipped, failed or not run)\n\n")
      list(APPEND missing "${part}.${robot}")
    endif()
  endforeach()
endforeach()
file(WRITE "${OUTPUT}" "${report}")
message("wrote ${OUTPUT}")
if(missing)
  message("tables missing (their tests were skipped or failed): ${missing}")
endif()
