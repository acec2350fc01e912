#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Checks every C++ file git knows of (tracked, or new and not ignored) against .clang-format.
# Exits 1 and lists the files that clang-format would change; fix one with `clang-format -i FILE`.
#   bash scripts/check-format.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

clang_format="${CLANG_FORMAT:-clang-format}"
if ! command -v "$clang_format" >/dev/null 2>&1; then
  echo "check-format: $clang_format not found (bash scripts/install-deps.sh installs it)" >&2
  exit 2
fi
version="$("$clang_format" --version)"
if [[ "$version" != *" 14."* ]]; then
  echo "check-format: warning: .clang-format is checked with clang-format 14; this is: $version" >&2
fi

listed="$(git ls-files --cached --others --exclude-standard -- '*.cpp' '*.hpp')" || {
  echo "check-format: git ls-files failed: run this inside the physplan git checkout" >&2
  exit 2
}
mapfile -t files < <(printf '%s\n' "$listed" | grep -v -e '^build' -e '^$' | sort -u)
if [[ ${#files[@]} -eq 0 ]]; then
  echo "check-format: git lists no .cpp or .hpp file" >&2
  exit 2
fi
bad=()
for file in "${files[@]}"; do
  [[ -f "$file" ]] || continue   # deleted but not yet staged
  if ! "$clang_format" --dry-run --Werror "$file" >/dev/null 2>&1; then
    bad+=("$file")
  fi
done

if [[ ${#bad[@]} -ne 0 ]]; then
  echo "check-format: ${#bad[@]} of ${#files[@]} files are not formatted as .clang-format says:"
  printf '  %s\n' "${bad[@]}"
  echo "fix with: clang-format -i ${bad[*]}"
  exit 1
fi
echo "check-format: ${#files[@]} files are formatted"
