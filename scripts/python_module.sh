#!/usr/bin/env bash
# Installs what is missing, builds the generator, and builds the Python module of a robot:
#   scripts/python_module.sh <robot.yaml|robot.urdf> -o <folder> [--name <name>] [dyngen options]
# e.g. scripts/python_module.sh robots/panda.yaml -o out/
# writes <folder>/<name>.cpython-*.so (next to the generated <name>.hpp and <name>_python.cpp it
# is compiled from) through dyngen_add_python_module, and prints its path and how to import it.
# Other options (--overlay, --symbolic-params, --functions, --frames, ...) go to dyngen.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
usage() {
  echo "usage: scripts/python_module.sh <robot.yaml|robot.urdf> -o <folder> [--name <name>]" \
       "[dyngen options]" >&2
  exit 2
}
[ $# -ge 1 ] || usage
robot=$(realpath "$1")
shift
output="" name="" overlay="" options=()
while [ $# -gt 0 ]; do
  case "$1" in
    -o|--output) [ $# -ge 2 ] || usage; output=$2; shift 2 ;;
    --name) [ $# -ge 2 ] || usage; name=$2; shift 2 ;;
    # Paths as the caller means them (dyngen runs in the module's build folder).
    --overlay) [ $# -ge 2 ] || usage; overlay=$(realpath "$2"); shift 2 ;;
    --templates) [ $# -ge 2 ] || usage; options+=("$1" "$(realpath "$2")"); shift 2 ;;
    *) options+=("$1"); shift ;;
  esac
done
[ -n "$output" ] || usage
[ -f "$robot" ] || { echo "scripts/python_module.sh: no robot file $robot" >&2; exit 2; }
[ -n "$name" ] || name=$(basename "${robot%.*}")
mkdir -p "$output"
output=$(realpath "$output")

# The generator and runtime, installed into the build folder as a CMake package.
build_dir=${DYNGEN_BUILD_DIR:-$root/build}
"$root/scripts/bootstrap.sh" dyngen dyngen-plot dyngen_runtime
cmake --install "$build_dir" --prefix "$build_dir/package" >/dev/null

# A project of one dyngen_add_python_module() call (the module optimised as in Release).
project="$build_dir/python_module/$name"
mkdir -p "$project"
cat >"$project/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.25)
project(dyngen_python_module_$name LANGUAGES CXX)
find_package(dyngen CONFIG REQUIRED)
dyngen_add_python_module(module ROBOT "$robot" NAME $name OUTPUT_DIR "$output"
                         MODULE_DIR "$output" ${overlay:+OVERLAY "$overlay"}
                         OPTIONS ${options[*]:-})
CMAKE
cmake -S "$project" -B "$project/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$build_dir/package" >&2
cmake --build "$project/build" >&2
python=$(sed -n 's/^Python3_EXECUTABLE:FILEPATH=//p' "$project/build/CMakeCache.txt")
ls "$output/$name".cpython-*.so
echo "import it with: PYTHONPATH=$output $python -c 'import $name'" >&2
