#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# A write that fails: physplan-bench under a file-size limit (ulimit -f 24: writing past 24 KB
# fails with EFBIG, as writing to a full disk fails with ENOSPC). The benchmark must stop at the
# first run record it cannot append, with a non-zero exit and a message naming results.jsonl
# and the reason; every record already on disk stays whole, and every run reported as done is
# on disk. The run-0 picture, larger than the limit, is reported and does not stop the runs;
# nor do pictures that cannot be written at all (exit status 1 once everything else is).
#   write_failure.sh PHYSPLAN_BENCH WORK_DIR
set -euo pipefail
bench="$1"
out="$2/write_failure"
log="$2/write_failure.log"
rm -rf "$out"
runs=40

status=0
(ulimit -f 24 && exec "$bench" --scenes paper_a --planners rrt --runs $runs --time-limit 30 \
  --workers 2 --out "$out") >"$log" 2>&1 || status=$?
cat "$log"
fail() { echo "write_failure.sh: $*"; exit 1; }

[[ $status -eq 2 ]] || fail "expected exit status 2 after a failed write, got $status"
grep -q "cannot append a run record to $out/results.jsonl: File too large" "$log" ||
  fail "the error does not name results.jsonl and the reason"
grep -q "the records written before it are whole" "$log" || fail "no word on the records kept"
grep -q "picture of run paper_a/rrt/0 not written" "$log" || fail "the failed picture is not reported"
[[ ! -f "$out/summary.md" ]] || fail "a report was written after the benchmark had to stop"

records=$(python3 - "$out/results.jsonl" <<'PY'
import json, sys
text = open(sys.argv[1]).read()
assert text.endswith("\n"), "the file does not end with a whole line"
keys = [(r["scene"], r["planner"], r["run"]) for r in map(json.loads, text.splitlines())]
assert len(keys) == len(set(keys)), "a run recorded twice"
print(len(keys))
PY
) || fail "results.jsonl is not whole lines of distinct records"
reported=$(grep -c "^run [0-9]*/$runs: " "$log" || true)
echo "records on disk: $records, runs reported as done: $reported"
[[ $records -ge 1 && $records -lt $runs ]] || fail "expected the limit to stop it part way"
[[ $reported -eq $records ]] || fail "runs reported as done ($reported) are not all on disk ($records)"

# Pictures that cannot be written (here: `pictures` is a file, not a folder) never stop the
# runs: every run is recorded, the report written, and the exit status is 1, naming them.
out2="$2/write_failure_pictures"
rm -rf "$out2" && mkdir -p "$out2" && touch "$out2/pictures"
status=0
"$bench" --scenes paper_a --planners kpiece --runs 2 --time-limit 30 --out "$out2" >"$log" 2>&1 ||
  status=$?
cat "$log"
[[ $status -eq 1 ]] || fail "expected exit status 1 when only pictures are missing, got $status"
grep -q "every run is recorded in $out2/results.jsonl, but some of the output could not be written" \
  "$log" || fail "the missing pictures are not reported"
grep -q "$out2/pictures: cannot create it" "$log" || fail "the pictures' folder is not named"
[[ $(wc -l <"$out2/results.jsonl") -eq 2 && -f "$out2/summary.md" ]] || fail "runs or report missing"
echo "write failure: ok"
