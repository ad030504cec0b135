#!/usr/bin/env bash
# Runs the peer benchmark end to end: builds peer_bench and peer_bench_callgrind (in build-bench,
# or $DYNGEN_BENCH_BUILD_DIR), checks every implementation against dyngen (peer_bench aborts on
# disagreement), times every (robot, quantity, implementation) with Google Benchmark
# (repetitions, median aggregates), counts instructions per call with callgrind, and writes the
# Markdown tables to bench/peer_results.md (or $1) and to stdout; raw outputs (JSON, callgrind
# dumps, logs) stay in $build/bench/peer_results/.
#
#   bench/run_peer_bench.sh [OUTPUT.md]
#   env: DYNGEN_BENCH_BUILD_DIR (build-bench), DYNGEN_BENCH_REPETITIONS (10),
#        DYNGEN_BENCH_MIN_TIME (0.05 s per repetition), DYNGEN_BENCH_CALLGRIND_CALLS (2560),
#        DYNGEN_BENCH_ROBOTS (all; or a comma-separated list, e.g. yumi,panda_with_fingers for
#        the trees of issue 16: only those are timed and counted, all are still checked),
#        DYNGEN_BENCH_CXX (the compiler of a build directory configured for the first time, e.g.
#        clang++ with DYNGEN_BENCH_BUILD_DIR=build-bench-clang; an existing one keeps its own),
#        CMAKE_BUILD_PARALLEL_LEVEL (the build's jobs, e.g. 1 on a shared machine)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DYNGEN_BENCH_BUILD_DIR:-$root/build-bench}
out=${1:-$root/bench/peer_results.md}
repetitions=${DYNGEN_BENCH_REPETITIONS:-10}
min_time=${DYNGEN_BENCH_MIN_TIME:-0.05}
calls=${DYNGEN_BENCH_CALLGRIND_CALLS:-2560}
robots=${DYNGEN_BENCH_ROBOTS:-all}
work=$build/bench/peer_results  # raw outputs, kept for inspection
rm -rf "$work"
mkdir -p "$work"
filter=.
if [ "$robots" != all ]; then
  filter="^(${robots//,/|})/"
fi

# Installs what is missing (scripts/packages.txt), configures Release, builds the two targets.
if [ -n "${DYNGEN_BENCH_CXX:-}" ] && [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER="$DYNGEN_BENCH_CXX" >&2
fi
DYNGEN_BUILD_DIR="$build" DYNGEN_BUILD_TYPE=Release "$root/scripts/bootstrap.sh" peer_bench \
  peer_bench_callgrind

# DART prints warnings about the massless links while loading (harmless, see tests/peers);
# they go to the log, the agreement table to stderr.
echo "== agreement check" >&2
"$build/bench/peer_bench" --check-only 2>"$work/check.log" || {
  grep -v '^.\[1;33mWarning' "$work/check.log" >&2
  exit 1
}
grep -v '^.\[1;33mWarning' "$work/check.log" >&2

echo "== Google Benchmark ($repetitions repetitions of >= $min_time s)" >&2
"$build/bench/peer_bench" --benchmark_repetitions="$repetitions" \
  --benchmark_min_time="$min_time" --benchmark_report_aggregates_only=true \
  --benchmark_filter="$filter" \
  --benchmark_out="$work/timings.json" --benchmark_out_format=json \
  >"$work/benchmark.txt" 2>"$work/benchmark.log"

echo "== callgrind ($calls calls per kernel)" >&2
mkdir "$work/callgrind"
valgrind --tool=callgrind --instr-atstart=no \
  --callgrind-out-file="$work/callgrind/callgrind.out" \
  "$build/bench/peer_bench_callgrind" --callgrind all "$robots" all "$calls" \
  >"$work/callgrind.txt" 2>"$work/callgrind.log"

python3 "$root/bench/peer_report.py" "$work/timings.json" "$work/callgrind" >"$out"
cat "$out"
