#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# physplan-bench --plugin: a plugin's planner and rule (tests/install/plugin/my_plugin.cpp) plan
# next to rrt on paper_a under --rules paper,my-rule, in the records and the report; a --resume
# without the plugin, and every bad --plugin or --rules, is refused with exit 2 and a message
# naming the flag; merge copies the shards' pictures.
#   plugin.sh PHYSPLAN_BENCH PLUGIN TAKEN_NAME_PLUGIN MISSING_SYMBOL_PLUGIN WORK_DIR
set -euo pipefail
bench="$1" plugin="$2" taken="$3" missing="$4" work="$5/plugin"
rm -rf "$work" && mkdir -p "$work"
fail() { echo "plugin.sh: $*"; exit 1; }
args=(--scenes paper_a --planners rrt,my-rrt --rules paper,my-rule --time-limit 10 --workers 2)

"$bench" --plugin "$plugin" "${args[@]}" --runs 2 --out "$work/out" 2>"$work/run.log" ||
  { cat "$work/run.log"; fail "the benchmark with the plugin failed"; }
out="$work/out"
[[ $(grep -c '"planner":"my-rrt"' "$out/results.jsonl") -eq 2 ]] || fail "expected 2 runs of my-rrt"
# Every run planned under the paper's rules and the plugin's (its count is recorded, zero or not).
[[ $(grep -c '"my-rule":' "$out/results.jsonl") -eq 4 ]] || fail "a run did not plan with my-rule"
grep -q '"rule_names": \[' "$out/config.json" && grep -q 'my-rule' "$out/config.json" ||
  fail "config.json does not record the rules"
grep -qF "\"file\": \"$(realpath "$plugin")\"" "$out/config.json" ||
  fail "config.json does not record the plugin's path"
for file in summary.md paper_a.log runs.csv figure_time.svg index.html; do
  grep -q 'my-rrt' "$out/$file" || fail "$file does not name my-rrt"
done
[[ -s "$out/pictures/tree_paper_a_my-rrt.svg" ]] || fail "no tree picture of my-rrt"

refused() {  # refused NAME EXPECTED-MESSAGE ARGUMENTS...
  local name="$1" expected="$2" status=0
  shift 2
  "$bench" "$@" >/dev/null 2>"$work/$name.log" || status=$?
  [[ $status -eq 2 ]] || { cat "$work/$name.log"; fail "$name: expected exit status 2, got $status"; }
  grep -qF -- "$expected" "$work/$name.log" ||
    { cat "$work/$name.log"; fail "$name: expected the message '$expected'"; }
  echo "refused $name: $(head -c 300 "$work/$name.log")"
}
# A resumed benchmark without its plugin: the plugin's planner is unknown (or, without it in
# --planners, the missing plugin is named): never a benchmark quietly without it.
refused resume_without_plugin "unknown planner 'my-rrt'" "${args[@]}" --runs 2 --out "$out" --resume
refused resume_other_planners "--plugin $(realpath "$plugin")" --scenes paper_a --planners rrt \
  --runs 2 --time-limit 10 --out "$out" --resume
refused missing_file "--plugin $work/nothing.so: no such file" --plugin "$work/nothing.so"
refused not_a_library "--plugin $out/config.json: " --plugin "$out/config.json"
refused missing_symbol "undefined symbol: physplan_test_symbol_nobody_defines" --plugin "$missing"
refused no_value "--plugin: expected the path of a shared library" --plugin
refused registers_nothing "registered no planner and no rule" --plugin "$plugin" --plugin "$plugin"
refused taken_name "its registration failed while it was loaded: register_planner: a planner named 'rrt' is already" \
  --plugin "$taken"
refused unknown_rule "--rules: unknown rule 'my-rule'; known: paper, axis-only, in-bounds" \
  --rules paper,my-rule
refused rules_and_no_rules "--no-rules: expected one of the two" --rules paper --no-rules

# merge: two shards' pictures, each run 0's in the folder of the shard that ran it.
for k in 1 2; do
  "$bench" --plugin "$plugin" "${args[@]}" --runs 1 --shard "$k/2" --out "$work/shard-$k" \
    2>"$work/shard-$k.log" || { cat "$work/shard-$k.log"; fail "shard $k failed"; }
done
"$bench" merge "$work/shard-1" "$work/shard-2" --out "$work/merged" >"$work/merge.log" 2>&1 ||
  { cat "$work/merge.log"; fail "merge failed"; }
for planner in rrt my-rrt; do
  cmp "$work/merged/pictures/tree_paper_a_$planner.svg" "$out/pictures/tree_paper_a_$planner.svg" ||
    fail "merge: the tree picture of $planner is not the one its shard drew"
done
echo "plugin.sh: ok"
