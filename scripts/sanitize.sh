#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer, in a build directory of
# its own: installs the packages that are missing (scripts/packages.txt), configures build-asan
# with -fsanitize=address,undefined, builds, and runs CTest there. Every memory error, leak or
# undefined behaviour ends the program that has it, so the test running it fails with the report.
#
# Usage: scripts/sanitize.sh [ctest arguments...]
#   scripts/sanitize.sh                      the whole suite
#   scripts/sanitize.sh -L fast              the tests labelled fast
#   scripts/sanitize.sh -R "cli|model"       the tests matching a regular expression
# Environment:
#   DYNGEN_ASAN_BUILD_DIR  build directory (default: build-asan)
#   DYNGEN_ASAN_CXX        compiler (default: g++; clang++ works too)
#   DYNGEN_BUILD_TYPE      RelWithDebInfo (default) or Debug
#   DYNGEN_BUILD_TARGETS   what to build, space-separated (default: everything)
#   DYNGEN_BUILD_JOBS      parallel build jobs (default: the build tool's)
#   DYNGEN_TEST_JOBS       parallel tests (default: the number of cores)
#   ASAN_OPTIONS, LSAN_OPTIONS, UBSAN_OPTIONS  added after (so overriding) this script's
#                          defaults (LSAN_OPTIONS: scripts/lsan.supp, print_suppressions=0)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${DYNGEN_ASAN_BUILD_DIR:-$root/build-asan}
cxx=${DYNGEN_ASAN_CXX:-g++}

"$root/scripts/install_packages.sh"

# -fno-sanitize-recover: undefined behaviour aborts instead of printing and going on, so that a
# test sees it; _GLIBCXX_ASSERTIONS: so does an out-of-range operator[] of the standard library.
# The flags are also exported as CXXFLAGS for the builds the tests themselves configure
# (tests/consumer), which link the sanitized libraries.
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
flags+=" -D_GLIBCXX_ASSERTIONS"
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${DYNGEN_BUILD_TYPE:-RelWithDebInfo}" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$flags" >&2
# The options hold for the build too: it runs the test executables to list their tests.
export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_string_checks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
build=(cmake --build "$build_dir")
[ -z "${DYNGEN_BUILD_JOBS:-}" ] || build+=(-j "$DYNGEN_BUILD_JOBS")
if [ -n "${DYNGEN_BUILD_TARGETS:-}" ]; then
  read -r -a targets <<<"$DYNGEN_BUILD_TARGETS"
  build+=(--target "${targets[@]}")
fi
"${build[@]}" >&2

export CXXFLAGS="$flags"
cd "$build_dir"
ctest --output-on-failure -j "${DYNGEN_TEST_JOBS:-$(nproc)}" "$@"
