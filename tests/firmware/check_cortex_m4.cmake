# The Cortex-M4F checks of one generated header, one CHECK per test:
#   compile   firmware_kernels.cpp (every generated function, T = float, one C symbol each) with
#             arm-none-eabi-g++ under the firmware flags below, -Werror: any diagnostic fails,
#             and the header is compiled as it is
#   symbols   the object's undefined symbols are all on the allow-list (no heap, no exceptions, no
#             double-precision helpers or libm), it has no writable static data and no static
#             constructors, and it defines every function
#   size      per function code size (nm -S) and stack use (-fstack-usage, which must be static),
#             and the flash the object takes linked against newlib, as a Markdown table in REPORT
#
#   cmake -DCHECK=<check> -DROBOT=<name> -DHEADER=<generated/x.hpp> -DSOURCE_DIR=<tests/firmware>
#         -DWORK_DIR=<dir> -DCXX=<arm-none-eabi-g++> -DNM=<arm-none-eabi-nm>
#         -DSIZE=<arm-none-eabi-size> -DREPORT=<table.md> -P check_cortex_m4.cmake
# A tool that is missing (the *-NOTFOUND of find_program) skips the test: it prints the marker
# that the test's SKIP_REGULAR_EXPRESSION matches.
cmake_minimum_required(VERSION 3.25)  # the policies of the project (IN_LIST)
foreach(required IN ITEMS CHECK ROBOT HEADER SOURCE_DIR WORK_DIR CXX NM SIZE REPORT)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "check_cortex_m4.cmake: -D${required}=... is required")
  endif()
endforeach()
# Before anything can skip: no table or object of an earlier run may stand for this one.
if(CHECK STREQUAL "compile")
  file(REMOVE_RECURSE "${WORK_DIR}")
endif()
if(CHECK MATCHES "^(compile|size)$")
  file(REMOVE "${REPORT}")
endif()
foreach(tool IN ITEMS CXX NM SIZE)
  if(NOT ${tool} OR NOT EXISTS "${${tool}}")
    message("dyngen firmware test SKIPPED: the arm-none-eabi toolchain is not installed "
            "(${tool}: ${${tool}}); Debian: gcc-arm-none-eabi libnewlib-arm-none-eabi "
            "libstdc++-arm-none-eabi-newlib")
    return()
  endif()
endforeach()

set(object "${WORK_DIR}/kernels.o")
set(stack_usage "${WORK_DIR}/kernels.su")
# The functions, as firmware_kernels.hpp names them (dyngen_fw_<function>).
set(functions forward_kinematics jacobian jacobian_dot_qd mass_matrix coriolis_matrix gravity
    friction inverse_dynamics coriolis_vector nonlinear_effects mass_matrix_and_nonlinear_effects
    regressor base_regressor base_parameters kinetic_energy potential_energy forward_dynamics
    inverse_mass_matrix mass_matrix_factor mass_matrix_solve inverse_dynamics_derivatives
    forward_dynamics_derivatives controller_terms operational_space_terms jacobian_dot trig_cycle)

# A Cortex-M4F with its single-precision FPU and the hard-float ABI.
set(cpu -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16)

if(CHECK STREQUAL "compile")
  # Built as firmware is built: no exceptions, no RTTI, optimised for size, the oldest language
  # the headers promise (C++11), and every warning that matters on a float-only FPU an error
  # (-Wdouble-promotion: a silent double operation becomes a slow software-float call there).
  set(flags ${cpu} -fno-exceptions -fno-rtti -Os -std=c++11 -Wall -Wextra -Wdouble-promotion
      -Wconversion -Werror -fstack-usage)
  file(MAKE_DIRECTORY "${WORK_DIR}")
  set(command ${CXX} ${flags} "-DDYNGEN_MODEL_HEADER=\"${HEADER}\""
      -DDYNGEN_MODEL_NAMESPACE=${ROBOT} -c "${SOURCE_DIR}/firmware_kernels.cpp" -o "${object}")
  string(REPLACE ";" " " command_text "${command}")
  message("${command_text}")
  execute_process(COMMAND ${command} WORKING_DIRECTORY "${WORK_DIR}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0 OR NOT "${out}${err}" STREQUAL "")
    message(FATAL_ERROR "${HEADER} does not compile cleanly for the Cortex-M4F "
                        "(exit status ${status}):\n${out}${err}")
  endif()
  if(NOT EXISTS "${stack_usage}")
    message(FATAL_ERROR "the compiler wrote no stack usage file ${stack_usage}")
  endif()
  message("${ROBOT}: compiled cleanly for the Cortex-M4F")
  return()
endif()

if(NOT EXISTS "${object}")
  message(FATAL_ERROR "${object} is missing: firmware.m4_compile.${ROBOT} must run (and pass) "
                      "first")
endif()

# nm_lines(<out> <nm args>...): the lines nm prints for the object with those arguments.
function(nm_lines out)
  execute_process(COMMAND ${NM} ${ARGN} "${object}" RESULT_VARIABLE status
                  OUTPUT_VARIABLE text ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${NM} ${ARGN} failed:\n${err}")
  endif()
  string(REGEX REPLACE "\n$" "" text "${text}")
  if(text STREQUAL "")
    set(${out} "" PARENT_SCOPE)
  else()
    string(REPLACE "\n" ";" lines "${text}")
    set(${out} "${lines}" PARENT_SCOPE)
  endif()
endfunction()

if(CHECK STREQUAL "symbols")
  # What the object may take from the C library. The generated code calls sin and cos unqualified
  # with float arguments, which must resolve to the float overloads (GCC may merge a pair into
  # sincosf), and exp or tanh likewise where a joint has a smooth Coulomb friction; GCC may also
  # turn a run of stores or copies into a mem* call. All of these are in newlib without any heap
  # or exception support.
  set(allowed sinf cosf sincosf expf tanhf memcpy memset memmove __aeabi_memcpy __aeabi_memcpy4
      __aeabi_memcpy8 __aeabi_memset __aeabi_memset4 __aeabi_memset8 __aeabi_memclr
      __aeabi_memclr4 __aeabi_memclr8 __aeabi_memmove __aeabi_memmove4 __aeabi_memmove8)
  # For the messages: why a symbol that is not allowed matters on a firmware target.
  set(libm_double "sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|asinh|acosh|atanh|exp|exp2|expm1"
      "|log|log2|log10|log1p|pow|sqrt|cbrt|hypot|fabs|fmod|floor|ceil|round|lround|trunc|fmin|fmax"
      "|fma|sincos|copysign|remainder|ldexp|frexp|modf|nearbyint|rint")
  string(REPLACE ";" "" libm_double "${libm_double}")
  nm_lines(lines -u)
  set(offending)
  set(undefined)
  foreach(line IN LISTS lines)
    string(STRIP "${line}" line)
    string(REGEX REPLACE "^[Uw] +" "" symbol "${line}")
    list(APPEND undefined ${symbol})
    if(symbol IN_LIST allowed)
      continue()
    endif()
    if(symbol MATCHES "^(malloc|calloc|realloc|free|aligned_alloc|posix_memalign|_?sbrk)$" OR
       symbol MATCHES "^_Z(n[wa]|d[la])")  # operator new, new[], delete, delete[]
      set(why "heap allocation")
    elseif(symbol MATCHES "^(__cxa_|_Unwind_|__gxx_personality|__aeabi_unwind|_ZSt9terminate)" OR
           symbol STREQUAL "abort")
      set(why "exception machinery")
    elseif(symbol MATCHES "^__aeabi_(d|[ilu]+2d$|f2d$)" OR symbol MATCHES "^__.*(df[0-9]|sfdf|dfsf)"
           OR symbol MATCHES "^(${libm_double})l?$")
      set(why "double precision, in software on the single-precision FPU")
    else()
      set(why "not on the allow-list")
    endif()
    list(APPEND offending "  ${symbol}: ${why}")
    message("offending undefined symbol: ${symbol} (${why})")
  endforeach()

  # Re-entrant, no start-up code: no .data/.bss (static state) and no constructors to run.
  execute_process(COMMAND ${SIZE} -A "${object}" RESULT_VARIABLE status OUTPUT_VARIABLE sections
                  ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${SIZE} -A failed:\n${err}")
  endif()
  string(REPLACE "\n" ";" sections "${sections}")
  foreach(line IN LISTS sections)
    if(line MATCHES "^(\\.data|\\.bss|\\.init_array|\\.ctors|\\.preinit_array)[^ ]* +([0-9]+)" AND
       NOT CMAKE_MATCH_2 EQUAL 0)
      list(APPEND offending
           "  section ${CMAKE_MATCH_1}: ${CMAKE_MATCH_2} bytes of static state or constructors")
    endif()
  endforeach()

  # Every function was instantiated (a wrapper the compiler dropped would measure nothing).
  nm_lines(defined --defined-only --extern-only)
  foreach(function IN LISTS functions)
    if(NOT defined MATCHES "(^|;)[0-9a-f]+ T dyngen_fw_${function}(;|$)")
      list(APPEND offending "  dyngen_fw_${function} is not defined")
    endif()
  endforeach()

  if(offending)
    string(REPLACE ";" "\n" offending "${offending}")
    message(FATAL_ERROR "${ROBOT}: the Cortex-M4F object is not firmware-clean:\n${offending}")
  endif()
  string(REPLACE ";" ", " undefined "${undefined}")
  message("${ROBOT}: every undefined symbol is allowed: ${undefined}")
  return()
endif()

if(CHECK STREQUAL "size")
  # Code size: the size nm gives each function's symbol (Thumb-2 code and its literal pools).
  nm_lines(lines -S --size-sort --defined-only)
  foreach(line IN LISTS lines)
    if(line MATCHES "^[0-9a-f]+ ([0-9a-f]+) [Tt] dyngen_fw_([a-z_]+)$")
      math(EXPR size_${CMAKE_MATCH_2} "0x${CMAKE_MATCH_1}" OUTPUT_FORMAT DECIMAL)
    endif()
  endforeach()
  # Stack use: -fstack-usage's "file:line:column:declaration<TAB>bytes<TAB>qualifier".
  file(STRINGS "${stack_usage}" su_lines)
  foreach(line IN LISTS su_lines)
    if(line MATCHES "dyngen_fw_([a-z_]+)\\(.*\t([0-9]+)\t([a-z,]+)$")
      set(stack_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
      set(stack_kind_${CMAKE_MATCH_1} ${CMAKE_MATCH_3})
    endif()
  endforeach()
  # What linking adds: the object linked alone against newlib (nano, no start files, no system
  # calls), the flash it takes (code, constants, initialised data) against the object's own. The
  # difference is libm's sinf/cosf with their argument reduction; that it links at all shows that
  # nothing else is needed.
  set(elf "${WORK_DIR}/kernels.elf")
  execute_process(COMMAND ${CXX} ${cpu} -nostartfiles -specs=nano.specs -specs=nosys.specs
                          -Wl,-e,dyngen_fw_forward_kinematics "${object}" -o "${elf}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0 OR NOT "${out}${err}" STREQUAL "")
    message(FATAL_ERROR "${ROBOT}: the object does not link alone against newlib:\n${out}${err}")
  endif()
  # flash_bytes(<out> <file>): the sizes of the sections that occupy flash, summed.
  function(flash_bytes out file)
    execute_process(COMMAND ${SIZE} -A "${file}" OUTPUT_VARIABLE sections)
    string(REPLACE "\n" ";" sections "${sections}")
    set(sum 0)
    foreach(line IN LISTS sections)
      if(line MATCHES "^\\.(text|rodata|data|ARM\\.ex)[^ ]* +([0-9]+)")
        math(EXPR sum "${sum} + ${CMAKE_MATCH_2}")
      endif()
    endforeach()
    set(${out} ${sum} PARENT_SCOPE)
  endfunction()
  flash_bytes(object_flash "${object}")
  flash_bytes(linked_flash "${elf}")
  math(EXPR libm_flash "${linked_flash} - ${object_flash}")

  execute_process(COMMAND ${CXX} --version OUTPUT_VARIABLE version)
  string(REGEX REPLACE "\n.*" "" version "${version}")

  string(CONCAT table "#### ${ROBOT}: Cortex-M4F, T = float\n\n"
      "${version}, `-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -Os`. Code: the "
      "function's symbol (literal pools included); stack: its own frame from -fstack-usage. "
      "Neither counts libm's sinf/cosf.\n\n"
      "| function | code (bytes) | stack (bytes) |\n| --- | ---: | ---: |\n")
  set(total_code 0)
  set(max_stack 0)
  set(problems)
  foreach(function IN LISTS functions)
    if(NOT DEFINED size_${function} OR NOT DEFINED stack_${function})
      list(APPEND problems "  ${function}: no symbol size or no stack usage line")
      continue()
    endif()
    # A dynamic frame (alloca, a variable-length array) has no bound known at compile time.
    if(NOT stack_kind_${function} STREQUAL "static")
      list(APPEND problems "  ${function}: stack use is ${stack_kind_${function}}, not static")
    endif()
    string(APPEND table "| ${function} | ${size_${function}} | ${stack_${function}} |\n")
    math(EXPR total_code "${total_code} + ${size_${function}}")
    if(stack_${function} GREATER max_stack)
      set(max_stack ${stack_${function}})
    endif()
  endforeach()
  list(LENGTH functions count)
  string(APPEND table "| all ${count}: sum, max | ${total_code} | ${max_stack} |\n\n"
         "Linked alone against newlib: ${linked_flash} bytes of flash, of which ${libm_flash} "
         "for sinf/cosf.\n\n")
  file(WRITE "${REPORT}" "${table}")
  message("${table}")
  if(problems)
    string(REPLACE ";" "\n" problems "${problems}")
    message(FATAL_ERROR "${ROBOT}:\n${problems}")
  endif()
  return()
endif()

message(FATAL_ERROR "check_cortex_m4.cmake: unknown CHECK=${CHECK}")
