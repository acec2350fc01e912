#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# physplan-bench split into N shards run by GNU parallel (Debian: parallel), on this machine or
# over ssh (parallel's --sshlogin), then merged:
#
#   bash bench/cluster/parallel.sh N OUT [physplan-bench flags...]
#
# Shard K writes OUT/shard-K with one worker; OUT/merged gets the merge and its report, the
# same records, run for run, as one process would write. The flags after OUT are the same for
# every shard (not --shard, --out or --workers). Extra options for parallel (e.g. "-j 4" or
# "--sshlogin 4/node1,4/node2", with OUT on a shared folder) go in $PARALLEL, which parallel
# reads itself. $PHYSPLAN_BENCH: the program (default: physplan-bench on PATH).
set -euo pipefail
n=${1:?usage: parallel.sh N OUT [physplan-bench flags...]}
out=${2:?usage: parallel.sh N OUT [physplan-bench flags...]}
shift 2
bench=${PHYSPLAN_BENCH:-physplan-bench}
command -v parallel >/dev/null || { echo "parallel.sh: GNU parallel is not installed (Debian: apt-get install parallel)" >&2; exit 2; }
mkdir -p "$out"
seq 1 "$n" | parallel --will-cite --halt now,fail=1 -q \
  "$bench" "$@" --shard "{}/$n" --workers 1 --out "$out/shard-{}"
shards=()
for k in $(seq 1 "$n"); do shards+=("$out/shard-$k"); done
"$bench" merge "${shards[@]}" --out "$out/merged"
