#!/usr/bin/env bash
# Prints the benchmark figures: library calls, then the wall time of the
# sweep the README promises (23 terrains x 91 slips at one load, full model).
set -eu
build=${1:-build}
"$build/terratyre_bench"
sweep() { # sweep THREADS LABEL TARGET
    local start end rows
    start=$(date +%s.%N)
    "$build/terratyre" sweep --terrain all --load 5493.6 --slip 0:0.9:0.01 --threads "$1" \
        -o "$build/bench_sweep.csv" 2>/dev/null
    end=$(date +%s.%N)
    rows=$(grep -vc '^#' "$build/bench_sweep.csv")
    printf '  %-62s %9.3f s   (%s%d rows)\n' "$2" "$(echo "$end - $start" | bc -l)" "$3" "$((rows - 1))"
}
sweep 1 "terratyre sweep --terrain all (23 x 91 slips), 1 thread" ""
sweep "$(nproc)" "terratyre sweep --terrain all, $(nproc) threads" "target <= 0.25 s on 2 cores; "
# calibration: six terrain values to the 27 measured smooth-wheel trials (the
# example's main fit; 8 starts), best of 3 runs of the fit's own clock
best=
for run in 1 2 3; do
    t=$("$build/terratyre" fit --data data/measured/single_wheel_smooth_sand.csv \
        --terrain-file data/measured/smooth_sand_start.toml --terrain "Smooth sand hand-tuned" \
        --tyre radius=0.058 --tyre width=0.05 --tyre lug_height=0 --stage wong-reece --sinkage-limit 1 \
        --columns DP_std= --fit n1,n2,kphi,c,phi,K | sed -nE 's/^converged: .*, ([0-9.e+-]+) s\)$/\1/p')
    best=$(echo "${best:-$t} $t" | awk '{print ($2 < $1) ? $2 : $1}')
done
printf '  %-62s %9.3f s   (target < 5 s)\n' "terratyre fit: 6 values to 27 wheel trials, 8 starts" "$best"
# the Python package's overhead, built against this build into a temporary folder
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd python && PYTHONDONTWRITEBYTECODE=1 TERRATYRE_BUILD_DIR=$(cd "$build" && pwd) /usr/bin/python3 setup.py -q \
    build --build-base "$tmp/b" --build-lib "$tmp/lib" 2>&1 | grep -v "byte-compiling is disabled" || true)
PYTHONDONTWRITEBYTECODE=1 PYTHONPATH=$tmp/lib /usr/bin/python3 bench/python_overhead.py
# the mobility maps' throughput, with the same package
PYTHONDONTWRITEBYTECODE=1 PYTHONPATH=$tmp/lib /usr/bin/python3 bench/maps.py 128
