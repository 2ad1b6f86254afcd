#!/usr/bin/env bash
# Calibration on real measurements: the 27 single-wheel trials of
# data/measured/ (a smooth rigid wheel on sand, slip -1 to 0.9), fitted
# three ways from the source authors' hand-tuned soil, then a prediction
# with its uncertainty band.  docs/calibration.md discusses the results.
# Usage: bash examples/calibrate_smooth_sand.sh [OUT_DIR] [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-calibration}
tt=${2:-$here/build}/terratyre
mkdir -p "$out"
data=$here/data/measured/single_wheel_smooth_sand.csv
start=$here/data/measured/smooth_sand_start.toml
# the testbed's wheel: r 58 mm, b 50 mm, smooth, rigid, Wong-Reece stresses;
# the locked wheel sinks 0.86 r, so the sinkage limit goes to the full radius
wheel=(--tyre radius=0.058 --tyre width=0.05 --tyre lug_height=0 --stage wong-reece --sinkage-limit 1)
# DP_std= : weigh drawbar pull by the scatter of repeated trials (0.34 N), not by
# the within-trial fluctuation in the file's std column
common=(--data "$data" --terrain-file "$start" "${wheel[@]}" --columns DP_std= --cross-validate)

echo "== the source authors' hand-tuned soil in today's rigid Wong-Reece wheel (a fixed exponent), not"
echo "   fitted: the locked wheel (slip -1) at its 19.5 N; measured DP -38.8 N, sinkage 50 mm"
"$tt" sinkage --terrain-file "$start" --terrain "Smooth sand fixed exponent" "${wheel[@]}" --load 19.5 --slip -1
# phi is held at the authors' measured 29 deg (angle of repose) in the three fits
echo "== the sinkage exponent grows with slip, and at its own rate under skid (n1, n2)"
"$tt" fit "${common[@]}" --terrain "Smooth sand hand-tuned" --fit n1,n2,kphi,c,K \
    --name "Smooth sand fitted" -o "$out/fitted.toml" --plot "$out/fit.png"
echo "== one growth rate on both sides (n1)"
"$tt" fit "${common[@]}" --terrain "Smooth sand symmetric exponent" --fit n1,kphi,c,K \
    --name "Smooth sand fitted, symmetric exponent" -o "$out/fitted_symmetric.toml" --plot "$out/fit_symmetric.png"
echo "== a fixed exponent (the plain Bekker law)"
"$tt" fit "${common[@]}" --terrain "Smooth sand fixed exponent" --fit kphi,c,K \
    --name "Smooth sand fitted, fixed exponent" -o "$out/fitted_fixed.toml" --plot "$out/fit_fixed.png"
echo "== six values, phi too: what the data can and cannot tell apart"
"$tt" fit "${common[@]}" --terrain "Smooth sand hand-tuned" --fit n1,n2,kphi,c,phi,K \
    --name "Smooth sand fitted with phi" -o "$out/fitted_with_phi.toml"

echo "== prediction with its 95 % band at a load the trials did not have (30 N)"
"$tt" sweep --fitted "$out/fitted.toml" --load 30 \
    --slip -1:0.9:0.02 --uncertainty linear -o "$out/prediction_30N.csv" --plot "$out/prediction_30N.png"
echo "results in $out/"
