#!/usr/bin/env bash
# The Python benchmark end to end: installs dyngen from the build folder into a prefix, builds
# bench/python (the Panda's Python module and the C++ loop over the same functions, -O3
# -march=native) with g++ and with clang++, checks that the module's stacked inverse dynamics
# equals the C++ loop's bitwise, and prints the Markdown table of bench/RESULTS.md ("Python").
#   bench/run_python_bench.sh        env: DYNGEN_BUILD_DIR (build), DYNGEN_BENCH_COMPILERS
#                                         ("g++ clang++")
# Run it on an idle machine: the timings are wall-clock (timeit, steady_clock), best of repeats.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DYNGEN_BUILD_DIR:-$root/build}
"$root/scripts/bootstrap.sh" dyngen dyngen-plot dyngen_runtime
cmake --install "$build" --prefix "$build/package" >/dev/null
echo "| compiler | C++ inverse_dynamics (ns) | Python (ns) | binding overhead (ns) |" \
     "C++ mass_matrix (ns) | Python (ns) | C++ loop over 10^5 states (ms) |" \
     "Python, one call on the stack (ms) | ratio | states per second (10^6, Python) |" \
     "Python loop of single calls over 10^5 (ms) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for cxx in ${DYNGEN_BENCH_COMPILERS:-g++ clang++}; do
  dir="$build/bench-python-$cxx"
  cmake -S "$root/bench/python" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$build/package" >&2
  cmake --build "$dir" >&2
  python=$(sed -n 's/^Python3_EXECUTABLE:FILEPATH=//p' "$dir/CMakeCache.txt")
  version=$("$cxx" -dumpfullversion 2>/dev/null || "$cxx" -dumpversion)
  taskset -c 1 "$python" "$root/bench/python/python_bench.py" "$dir" "$cxx $version"
done
