#!/usr/bin/env bash
# Fuzzes the readers (tests/fuzz): installs the packages that are missing, configures build-fuzz
# with clang++, libFuzzer, ASan and UBSan (-DDYNGEN_FUZZ=ON), builds the three fuzzers and runs
# each for the given time over a corpus seeded from the repository's robot files and test inputs.
#
# Usage: scripts/fuzz.sh [seconds-per-target]   (default: 60)
# Environment:
#   DYNGEN_FUZZ_BUILD_DIR  build directory (default: build-fuzz)
#   DYNGEN_FUZZ_TARGETS    which fuzzers, space-separated (default: "yaml urdf overlay")
#   DYNGEN_BUILD_JOBS      parallel build jobs (default: the build tool's)
#   ASAN_OPTIONS, LSAN_OPTIONS, UBSAN_OPTIONS  added after (so overriding) this script's
#                          defaults (LSAN_OPTIONS: scripts/lsan.supp, print_suppressions=0)
#
# The corpus grows in <build>/fuzz/corpus/<target>/ from run to run. A crash, hang (-timeout=20 s),
# leak or out-of-memory (-rss_limit_mb=2048) is saved under <build>/fuzz/findings/<run>/<target>/,
# never in the source tree; the script prints each reproducer and exits with status 1. Keep a
# finding for good by copying it into tests/fuzz/regressions/<target>/ (run by CTest,
# fuzz.regressions.<target>) with the fix.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${DYNGEN_FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${1:-60}
if ! [[ "$seconds" =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: scripts/fuzz.sh [seconds-per-target]   (a positive whole number, default 60)" >&2
  exit 2
fi
read -r -a targets <<<"${DYNGEN_FUZZ_TARGETS:-yaml urdf overlay}"

"$root/scripts/install_packages.sh"

# The library is instrumented for coverage (fuzzer-no-link) and checked (address, undefined) like
# the fuzzers themselves; -fsanitize=fuzzer is added to the fuzzer executables by
# tests/fuzz/CMakeLists.txt. _GLIBCXX_ASSERTIONS: an out-of-range operator[] aborts too.
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
flags+=" -fno-omit-frame-pointer -gline-tables-only -D_GLIBCXX_ASSERTIONS"
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$flags" -DDYNGEN_FUZZ=ON >&2
build=(cmake --build "$build_dir")
[ -z "${DYNGEN_BUILD_JOBS:-}" ] || build+=(-j "$DYNGEN_BUILD_JOBS")
"${build[@]}" --target "${targets[@]/%/_reader_fuzzer}" >&2

# The seeds per target: the same directories as the CTest regression tests
# (tests/fuzz/CMakeLists.txt), read in place, never copied.
declare -A seeds=(
  [yaml]="$root/robots $root/tests/data"
  [urdf]="$root/robots/urdf $root/tests/data"
  [overlay]="$root/robots $root/tests/data"
)

export ASAN_OPTIONS="detect_leaks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
run_dir="$build_dir/fuzz/findings/$(date -u +%Y%m%dT%H%M%SZ)"
failed=()
for target in "${targets[@]}"; do
  fuzzer="$build_dir/tests/fuzz/${target}_reader_fuzzer"
  corpus="$build_dir/fuzz/corpus/$target"
  findings="$run_dir/$target"
  mkdir -p "$corpus" "$findings"
  read -r -a seed_dirs <<<"${seeds[$target]}"
  echo "dyngen: fuzzing $target for $seconds s (log: $findings/fuzz.log)" >&2
  status=0
  # The first directory is the corpus libFuzzer adds to; the others are read only.
  "$fuzzer" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$findings/" \
    "$corpus" "$root/tests/fuzz/regressions/$target" "${seed_dirs[@]}" \
    >"$findings/fuzz.log" 2>&1 || status=$?
  grep -E "^#[0-9]+[[:space:]]+(INITED|DONE)|^stat::" "$findings/fuzz.log" >&2 || true
  mapfile -t reproducers < <(find "$findings" -maxdepth 1 -type f \
    \( -name 'crash-*' -o -name 'timeout-*' -o -name 'leak-*' -o -name 'oom-*' \) | sort)
  if [ "$status" -ne 0 ] || [ ${#reproducers[@]} -gt 0 ]; then
    echo "dyngen: FINDING in $target (fuzzer exit status $status); the report: $findings/fuzz.log" >&2
    for reproducer in "${reproducers[@]}"; do
      echo "  reproducer: $reproducer" >&2
      echo "    rerun: $fuzzer $reproducer" >&2
    done
    failed+=("$target")
  fi
done

if [ ${#failed[@]} -gt 0 ]; then
  echo "dyngen: fuzzing found problems in: ${failed[*]} (findings: $run_dir)" >&2
  exit 1
fi
echo "dyngen: no findings in ${targets[*]} ($seconds s each; corpus: $build_dir/fuzz/corpus)" >&2
