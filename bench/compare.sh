#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Compares two Google Benchmark JSON results (e.g. before and after a change) with Google's
# compare.py from Debian's libbenchmark-tools. Prints, for every benchmark present in both, the
# relative change of its time (negative = B is faster) and, with repetitions, a Mann-Whitney U
# test saying whether the difference is significant.
#
#   bench/compare.sh [compare.py options] A.json B.json
#   bench/compare.sh -a before.json after.json          # aggregates (mean, median, ...) only
#
# Options are passed to compare.py before its "benchmarks" mode: -a, --no-color, --no-utest,
# --alpha A, -d OUT.json. See docs/benchmarking.md for producing A.json and B.json.
set -euo pipefail

usage() {
  echo "usage: $0 [compare.py options] A.json B.json" >&2
  exit 2
}
[[ $# -ge 2 ]] || usage
a="${*: -2:1}"
b="${*: -1:1}"
options=("${@:1:$#-2}")
for f in "$a" "$b"; do
  [[ -f "$f" ]] || { echo "$0: no such file: $f" >&2; exit 2; }
  grep -q '"benchmarks"' "$f" || {
    echo "$0: $f is not Google Benchmark JSON (write it with --benchmark_format=json" \
         "--benchmark_out=FILE)" >&2
    exit 2
  }
done

# compare.py ships in libbenchmark-tools (/usr/share/benchmark/compare.py on Debian 12).
compare=""
if command -v dpkg >/dev/null 2>&1; then
  compare="$(dpkg -L libbenchmark-tools 2>/dev/null | grep '/compare\.py$' | head -n 1 || true)"
fi
[[ -n "$compare" ]] || compare=/usr/share/benchmark/compare.py
if [[ ! -f "$compare" ]]; then
  echo "$0: Google's compare.py was not found; install it with:" >&2
  echo "    sudo apt-get install libbenchmark-tools" >&2
  exit 3
fi

# compare.py imports scipy and numpy. Debian packages them for its own /usr/bin/python3; a
# python3 earlier in PATH (pyenv, a virtualenv) may not have them, so try Debian's first.
python=""
for candidate in /usr/bin/python3 python3; do
  if command -v "$candidate" >/dev/null 2>&1 &&
     "$candidate" -c 'import scipy.stats, numpy' >/dev/null 2>&1; then
    python="$candidate"
    break
  fi
done
if [[ -z "$python" ]]; then
  echo "$0: compare.py needs the Python packages scipy and numpy, which are missing." >&2
  echo "    On Debian 12 install them with: sudo apt-get install python3-scipy python3-numpy" >&2
  exit 3
fi

exec "$python" "$compare" "${options[@]}" benchmarks "$a" "$b"
