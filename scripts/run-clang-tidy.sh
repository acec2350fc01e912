#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Runs clang-tidy (checks in .clang-tidy) over the library sources, every warning an error.
#   bash scripts/run-clang-tidy.sh [build dir]     # default build/release; configure it first
# Uses <build dir>/compile_commands.json; only .cpp files listed there are checked, and only
# headers of the project's own modules are reported.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root="$(pwd)"

build_dir="${1:-build/release}"
database="$build_dir/compile_commands.json"
if [[ ! -f "$database" ]]; then
  echo "run-clang-tidy: no $database; run 'cmake --preset release' (or pass a build dir)" >&2
  exit 2
fi
clang_tidy="${CLANG_TIDY:-clang-tidy}"
command -v "$clang_tidy" >/dev/null 2>&1 || {
  echo "run-clang-tidy: $clang_tidy not found (bash scripts/install-deps.sh installs it)" >&2
  exit 2
}

folders=(lib planners physics knowledge metrics)
# The .cpp files of those folders that the build compiles, from the compilation database.
mapfile -t files < <(python3 - "$database" "$root" "${folders[@]}" <<'PY'
import json, os, sys
database, root, folders = sys.argv[1], sys.argv[2], sys.argv[3:]
seen = set()
for entry in json.load(open(database)):
    path = os.path.normpath(os.path.join(entry["directory"], entry["file"]))
    rel = os.path.relpath(path, root)
    if rel.endswith(".cpp") and rel.split(os.sep)[0] in folders and path not in seen:
        seen.add(path)
        print(path)
PY
)
if [[ ${#files[@]} -eq 0 ]]; then
  echo "run-clang-tidy: $database lists no .cpp file under ${folders[*]}" >&2
  exit 2
fi

escaped_root="$(printf '%s' "$root" | sed 's/[][\.*^$+?(){}|]/\\&/g')"
header_filter="^${escaped_root}/($(IFS='|'; echo "${folders[*]}"))/"

echo "run-clang-tidy: ${#files[@]} files, 2 at a time"
# --extra-arg: the compile commands hold g++-only flags (-Wno-restrict) that clang does not know,
# an error under -Werror (CI=true).
status=0
printf '%s\0' "${files[@]}" |
  xargs -0 -n 1 -P 2 "$clang_tidy" -p "$build_dir" --quiet \
        "--header-filter=$header_filter" "--warnings-as-errors=*" \
        --extra-arg=-Wno-unknown-warning-option 2>&1 |
  { grep -vE '^[0-9]+ (warnings?|errors?)( and [0-9]+ errors?)? generated\.$' || true; } ||
  status=$?
if [[ $status -ne 0 ]]; then
  echo "run-clang-tidy: clang-tidy reported the problems above (checks: .clang-tidy)" >&2
  exit 1
fi
echo "run-clang-tidy: no warnings in ${#files[@]} files"
