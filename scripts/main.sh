#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# README's "main job": configure and build the release preset, then run the paper's benchmark on
# its default settings (3 scenes x 5 planners x 10 runs, both cores) into results/. Extra
# arguments go to physplan-bench, e.g. `bash scripts/main.sh --runs 3 --out results-quick`.
# Already have results/? Add --resume to continue them, or --out to start elsewhere.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

cmake --preset release
cmake --build --preset release --target physplan-bench
./build/release/bench/paper/physplan-bench "$@"
