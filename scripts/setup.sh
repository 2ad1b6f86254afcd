#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: install what is needed, build,
# and run the main job, a slip sweep of the report's tyre and quarter-car
# load (5493.6 N) on LETE sand with the full model, to out/sweep.csv.
set -eu
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTT_BUILD_TESTS=ON >/dev/null
cmake --build build -j"$(nproc)"
mkdir -p out
build/terratyre sweep --terrain "LETE sand" -o out/sweep.csv
echo "wrote out/sweep.csv ($(grep -vc '^#' out/sweep.csv) lines: header + one row per slip)"
echo "first rows:"
grep -v '^#' out/sweep.csv | head -4 | cut -d, -f1-10
echo "try: build/terratyre --help"
