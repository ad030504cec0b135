#!/usr/bin/env bash
# Installs what is missing, builds the generator, and runs it: scripts/dyngen.sh <args of dyngen>
# e.g. scripts/dyngen.sh robots/panda.yaml -o out/   (prints the path of the generated header)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/bootstrap.sh" dyngen
exec "${DYNGEN_BUILD_DIR:-$root/build}/bin/dyngen" "$@"
