#!/usr/bin/env bash
# Prints the benchmark figures: library calls, then the wall time of the
# sweep the README promises (23 terrains x 91 slips at one load, full model).
set -eu
build=${1:-build}
"$build/terratyre_bench"
start=$(date +%s.%N)
"$build/terratyre" sweep --terrain all --load 5493.6 --slip 0:0.9:0.01 -o "$build/bench_sweep.csv" 2>/dev/null
end=$(date +%s.%N)
rows=$(grep -vc '^#' "$build/bench_sweep.csv")
printf '  %-62s %9.3f s   (target <= 2 s; %d rows)\n' "terratyre sweep --terrain all (23 x 91 slips, full model)" \
    "$(echo "$end - $start" | bc -l)" "$((rows - 1))"
