#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Configure, build and test one preset of CMakePresets.json (default: release), in build/<preset>.
#   bash scripts/test.sh                 # release
#   bash scripts/test.sh sanitize        # ASan + UBSan
#   bash scripts/test.sh debug -L install   # anything after the preset goes to ctest
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

preset="${1:-release}"
shift || true

echo "test.sh: configure ($preset)"
cmake --preset "$preset"
echo "test.sh: build ($preset)"
cmake --build --preset "$preset"
echo "test.sh: test ($preset)"
ctest --preset "$preset" "$@"
