#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# bench/cluster/parallel.sh: 3 shards run by GNU parallel and merged hold the same records, on
# every field but the timings, as one process running the whole benchmark. Without GNU parallel
# the shards run as plain background processes (and the test says so); with CI=true a missing
# parallel is a failure, since CI installs it (scripts/install-deps.sh).
#   shards_equal_single.sh PHYSPLAN_BENCH SOURCE_DIR WORK_DIR
set -euo pipefail
bench="$1"
cluster="$2/bench/cluster"
work="$3/shards"
rm -rf "$work"
mkdir -p "$work"
flags=(--scenes paper_a --planners rrt,est --runs 3 --seed 5 --time-limit 20)

"$bench" "${flags[@]}" --workers 2 --out "$work/single" >"$work/single.log" 2>&1

if command -v parallel >/dev/null; then
  PHYSPLAN_BENCH="$bench" PARALLEL="-j 2" bash "$cluster/parallel.sh" 3 "$work/sharded" \
    "${flags[@]}" >"$work/sharded.log" 2>&1
elif [[ "${CI:-}" == "true" ]]; then
  echo "shards_equal_single.sh: GNU parallel is missing (CI installs it: scripts/install-deps.sh)"
  exit 1
else
  echo "shards_equal_single.sh: GNU parallel is missing; running the shards as background processes"
  pids=()
  for k in 1 2 3; do
    "$bench" "${flags[@]}" --shard "$k/3" --workers 1 --out "$work/sharded/shard-$k" \
      >"$work/shard-$k.log" 2>&1 &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid"; done
  "$bench" merge "$work"/sharded/shard-{1,2,3} --out "$work/sharded/merged" >"$work/merge.log" 2>&1
fi

python3 - "$work/single/results.jsonl" "$work/sharded/merged/results.jsonl" <<'PY'
import json, sys
TIMING = {"time", "propagate_seconds", "other_seconds", "wall_seconds", "best_cost_seconds",
          "robustness_seconds"}
def load(path):
    runs = {}
    for line in open(path):
        if line.strip():
            r = json.loads(line)
            runs[(r["scene"], r["planner"], r["run"])] = {k: v for k, v in r.items() if k not in TIMING}
    return runs
single, merged = load(sys.argv[1]), load(sys.argv[2])
if set(single) != set(merged):
    sys.exit(f"shards_equal_single.sh: runs differ: only single {sorted(set(single) - set(merged))}, "
             f"only merged {sorted(set(merged) - set(single))}")
for key in sorted(single):
    for field in sorted(set(single[key]) | set(merged[key])):
        if single[key].get(field) != merged[key].get(field):
            sys.exit(f"shards_equal_single.sh: {key} {field}: {single[key].get(field)!r} in one "
                     f"process, {merged[key].get(field)!r} merged from shards")
if len(single) != 6:
    sys.exit(f"shards_equal_single.sh: expected 6 runs, got {len(single)}")
print(f"shards_equal_single.sh: {len(single)} runs, merged shards equal the single run")
PY
