#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Ctrl-C, then --resume: physplan-bench is interrupted (SIGINT) once some runs are on disk; every
# finished run must survive, and --resume must finish the rest without repeating any.
#   interrupt_resume.sh PHYSPLAN_BENCH WORK_DIR
set -euo pipefail
bench="$1"
out="$2/interrupt"
rm -rf "$out"
args=(--scenes paper_a,paper_b --planners rrt,kpiece --runs 4 --time-limit 30 --workers 2 --out "$out")

"$bench" "${args[@]}" >"$2/interrupt.log" 2>&1 &
pid=$!
for _ in $(seq 1 600); do  # wait (at most 60 s) for 3 finished runs
  [[ -f "$out/results.jsonl" && $(wc -l <"$out/results.jsonl") -ge 3 ]] && break
  sleep 0.1
done
kill -INT "$pid"
status=0
wait "$pid" || status=$?
before=$(wc -l <"$out/results.jsonl")
echo "interrupted with status $status after $before runs"
if [[ $before -ge 16 ]]; then
  echo "the benchmark finished before the interrupt; nothing to resume (make it longer)"; exit 1
fi
[[ $status -eq 130 ]] || { echo "expected exit status 130 after SIGINT, got $status"; exit 1; }
grep -q -- "--resume" "$2/interrupt.log" || { echo "the interrupt message does not mention --resume"; exit 1; }

"$bench" "${args[@]}" --resume >"$2/resume.log" 2>&1
total=$(wc -l <"$out/results.jsonl")
unique=$(python3 -c 'import json,sys; print(len({(r["scene"],r["planner"],r["run"]) for r in map(json.loads, open(sys.argv[1]))}))' "$out/results.jsonl")
echo "after --resume: $total records, $unique distinct runs"
[[ $total -eq 16 && $unique -eq 16 ]] || { echo "expected 16 distinct runs, none repeated"; exit 1; }
[[ -f "$out/summary.md" ]] || { echo "no summary.md after resuming"; exit 1; }
echo "interrupt and resume: ok"
