#!/usr/bin/env bash
# The one sanctioned way to refresh generated/: regenerate every sample robot with the current
# generator and templates (headers in generated/, Markdown reports in generated/reports/). Review
# the diff before committing.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/bootstrap.sh" dyngen
for robot in "$root"/robots/*.yaml; do
  "${DYNGEN_BUILD_DIR:-$root/build}/bin/dyngen" "$robot" -o "$root/generated" \
    --report "$root/generated/reports/$(basename "${robot%.yaml}").md" --quiet >/dev/null
done
echo "generated/ refreshed; review with: git diff --stat generated/" >&2
