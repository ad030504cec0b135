#!/usr/bin/env bash
# The one sanctioned way to refresh generated/: regenerate every sample robot with the current
# generator and templates (headers in generated/, Markdown reports in generated/reports/), and
# remove every file there that no robot in robots/ produces (the golden test
# golden.no_orphans fails on one). Review the diff before committing.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/bootstrap.sh" dyngen
declare -A produced=()
for robot in "$root"/robots/*.yaml; do
  name=$(basename "${robot%.yaml}")
  "${DYNGEN_BUILD_DIR:-$root/build}/bin/dyngen" "$robot" -o "$root/generated" \
    --report "$root/generated/reports/$name.md" --quiet >/dev/null
  produced["$name.hpp"]=1
  produced["reports/$name.md"]=1
done
while IFS= read -r -d '' file; do
  relative=${file#"$root/generated/"}
  if [ -z "${produced[$relative]:-}" ]; then
    rm -- "$file"
    echo "removed generated/$relative (no robot in robots/ produces it)" >&2
  fi
done < <(find "$root/generated" -type f -print0)
echo "generated/ refreshed; review with: git diff --stat generated/" >&2
