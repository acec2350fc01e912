#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# One writer per results folder: while a physplan-bench writes --out DIR, a second one on DIR
# (fresh or --resume), and a merge into or out of DIR, are refused at once, naming the folder
# and the first one's pid. Once the first has ended, the folder can be read again.
#   one_writer.sh PHYSPLAN_BENCH WORK_DIR
set -euo pipefail
bench="$1"
out="$2/one_writer"
rm -rf "$out" "$2/one_writer_merged"
args=(--scenes paper_b --planners rrt,kpiece --runs 40 --time-limit 30 --workers 1 --out "$out")
fail() { echo "one_writer.sh: $*"; kill "$pid" 2>/dev/null || true; exit 1; }

"$bench" "${args[@]}" >"$2/one_writer_first.log" 2>&1 &
pid=$!
for _ in $(seq 1 600); do  # wait (at most 60 s) for the first to hold the folder
  [[ -s "$out/.lock" && -f "$out/config.json" ]] && break
  sleep 0.1
done

refused() {  # refused NAME EXPECTED-MESSAGE COMMAND...
  local name="$1" expected="$2"
  shift 2
  local status=0 start=$SECONDS
  "$@" >/dev/null 2>"$out.$name.log" || status=$?
  cat "$out.$name.log"
  kill -0 "$pid" 2>/dev/null || fail "the first process ended before the check '$name' (make it longer)"
  [[ $status -eq 2 ]] || fail "$name: expected exit status 2, got $status"
  grep -qF -- "$expected" "$out.$name.log" || fail "$name: expected the message '$expected'"
  (( SECONDS - start <= 10 )) || fail "$name: not refused at once"
}
message="another physplan-bench (pid $pid) is writing to $out"
refused second "--out $out: $message" "$bench" "${args[@]}"
refused resume "--out $out: $message" "$bench" "${args[@]}" --resume
refused merge_into "merge: $out: $message" "$bench" merge "$out" --out "$out" --force
refused merge_from "merge: $out: $message" "$bench" merge "$out" --out "$2/one_writer_merged"

kill -INT "$pid"
status=0
wait "$pid" || status=$?
[[ $status -eq 130 ]] || fail "expected the first to end with status 130 after SIGINT, got $status"
"$bench" merge "$out" --out "$2/one_writer_merged" >/dev/null || fail "the folder stayed locked"
echo "one writer per folder: ok"
