#!/usr/bin/env bash
# The one sanctioned way to refresh generated/: regenerate every sample robot with the current
# generator and templates. Review the diff before committing.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/bootstrap.sh" dyngen
for robot in "$root"/robots/*.yaml; do
  "${DYNGEN_BUILD_DIR:-$root/build}/bin/dyngen" "$robot" -o "$root/generated" --quiet >/dev/null
done
echo "generated/ refreshed; review with: git diff --stat generated/" >&2
