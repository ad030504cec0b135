# Fuzzing the readers: three fuzz targets, each an LLVMFuzzerTestOneInput over one reader and
# assemble_robot() (reading only; the symbolic derivation is not fuzzed):
#   yaml     robot.yaml text  -> parse_robot_description_yaml() -> assemble_robot()
#   urdf     URDF text        -> parse_urdf_description()       -> assemble_robot()
#   overlay  overlay text     -> apply_overlay_yaml() on a fixed robot -> assemble_robot()
# InputError is the expected outcome of bad input; anything else (another exception, a crash, a
# sanitizer report, a hang) is a finding.
#
# Always built, with any compiler: fuzz_regressions_<target>, the target with a main() that runs
# given files once (run_corpus.cpp), and the tests fuzz.regressions.<target> over
# regressions/<target>/ (every input that ever crashed or hung a reader: kept for good) and the
# seed inputs of the repository. With -DDYNGEN_FUZZ=ON (Clang only) also the libFuzzer
# executables <target>_reader_fuzzer; scripts/fuzz.sh configures a build for them (build-fuzz)
# and runs them.
option(DYNGEN_FUZZ "Build the libFuzzer executables of tests/fuzz (Clang only; scripts/fuzz.sh)"
       OFF)
if(DYNGEN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DYNGEN_FUZZ=ON needs Clang (libFuzzer, -fsanitize=fuzzer); the compiler "
                        "is ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}. Configure a separate "
                        "build directory with -DCMAKE_CXX_COMPILER=clang++, or run scripts/fuzz.sh.")
  endif()
  # The readers must be instrumented too, or the fuzzer sees the coverage of its own few lines.
  if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*fuzzer-no-link")
    message(WARNING "DYNGEN_FUZZ=ON without -fsanitize=fuzzer-no-link (and address,undefined) in "
                    "CMAKE_CXX_FLAGS: dyngen_model is not instrumented and the fuzzers run blind. "
                    "scripts/fuzz.sh sets the flags.")
  endif()
endif()

set(DYNGEN_FUZZ_REGRESSIONS ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
# The seeds, per target: directories, read recursively (a file of the wrong kind costs one run
# and is dropped from libFuzzer's corpus for adding no coverage). scripts/fuzz.sh uses the same.
set(DYNGEN_FUZZ_SEEDS_yaml ${PROJECT_SOURCE_DIR}/robots ${PROJECT_SOURCE_DIR}/tests/data)
set(DYNGEN_FUZZ_SEEDS_urdf ${PROJECT_SOURCE_DIR}/robots/urdf ${PROJECT_SOURCE_DIR}/tests/data)
set(DYNGEN_FUZZ_SEEDS_overlay ${PROJECT_SOURCE_DIR}/robots ${PROJECT_SOURCE_DIR}/tests/data)

foreach(target IN ITEMS yaml urdf overlay)
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/${target}_reader_fuzzer.cpp)

  add_executable(fuzz_regressions_${target} ${source} run_corpus.cpp)
  target_include_directories(fuzz_regressions_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_regressions_${target} PRIVATE dyngen_model dyngen_warnings)
  add_test(NAME fuzz.regressions.${target}
    COMMAND fuzz_regressions_${target} ${DYNGEN_FUZZ_REGRESSIONS}/${target}
            ${DYNGEN_FUZZ_SEEDS_${target}})
  # A hang is a failure (the inputs take milliseconds each; the slowest is printed).
  set_tests_properties(fuzz.regressions.${target} PROPERTIES TIMEOUT 60 LABELS fast)

  if(DYNGEN_FUZZ)
    add_executable(${target}_reader_fuzzer ${source})
    target_include_directories(${target}_reader_fuzzer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(${target}_reader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target}_reader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${target}_reader_fuzzer PRIVATE dyngen_model dyngen_warnings)
  endif()
endforeach()
