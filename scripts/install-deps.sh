#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs what physplan needs to build, test, check and benchmark on Debian 12 (bookworm).
# Idempotent: asks dpkg which packages are missing and runs apt-get only for those, so a second
# run on a ready machine changes nothing and needs no network. Never asks a question.
#   bash scripts/install-deps.sh              # everything to build, test and benchmark
#   bash scripts/install-deps.sh --with-ompl   # also OMPL's ompl_benchmark_statistics (~140 MB),
#                                              # which turns physplan-bench's logs into a database
#   bash scripts/install-deps.sh --with-browser  # also Chromium (~300 MB), in which a test opens
#                                                # the benchmark's report page (headless)
#   bash scripts/install-deps.sh --with-fuzz   # also clang and libFuzzer, for the fuzz preset
#   bash scripts/install-deps.sh --with-ccache # also ccache, which .ci/run uses so that the fresh
#                                              # copy of the documentation test compiles once
#   bash scripts/install-deps.sh --with-docs   # also Doxygen (~19 MB), for the API reference
#                                              # (cmake --build --preset release --target docs)
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git python3   # toolchain (CMakePresets.json uses Ninja)
  libeigen3-dev libode-dev libfcl-dev libccd-dev libyaml-cpp-dev  # physics/
  libgtest-dev libgmock-dev                                  # tests/
  libbenchmark-dev libbenchmark-tools                        # bench/ (compare.py)
  libcli11-dev nlohmann-json3-dev libfmt-dev                 # tools and tutorials
  clang-format clang-tidy                                    # scripts/check-format.sh, run-clang-tidy.sh
  python3-numpy python3-scipy                                # bench/compare.sh (Google's compare.py)
  parallel                                                   # bench/cluster/parallel.sh and its test
)
for option in "$@"; do
  case "$option" in
    --with-ompl) packages+=(ompl-demos sqlite3) ;;   # ompl_benchmark_statistics (tests/bench checks our logs with it)
    --with-browser) packages+=(chromium) ;;  # tests/bench: the report page in headless Chromium
    --with-fuzz) packages+=(clang libclang-rt-14-dev) ;;  # physics/fuzz (cmake --preset fuzz)
    --with-ccache) packages+=(ccache) ;;  # .ci/run: stage 6's fresh build reuses stage 1's objects
    --with-docs) packages+=(doxygen) ;;   # the docs target: the API reference from the public headers
    *) echo "install-deps: unknown option '$option'; expected --with-ompl, --with-browser, --with-fuzz, --with-ccache or --with-docs" >&2; exit 2 ;;
  esac
done

missing=()
for package in "${packages[@]}"; do
  status="$(dpkg-query -W -f='${db:Status-Status}' "$package" 2>/dev/null || true)"
  if [[ "$status" != "installed" ]]; then
    missing+=("$package")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi

as_root=()
if [[ "$(id -u)" -ne 0 ]]; then
  if command -v sudo >/dev/null 2>&1; then
    as_root=(sudo -n)   # -n: fail rather than wait for a password nobody will type
  else
    echo "install-deps: not root and no sudo; install these yourself: ${missing[*]}" >&2
    exit 1
  fi
fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
  "${missing[@]}" </dev/null
echo "install-deps: done"
