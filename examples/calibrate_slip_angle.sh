#!/usr/bin/env bash
# Calibration under slip angle: the 162 smooth-wheel trials of
# data/measured/ (slip angles 0-75 deg, slip -1 to 0.9) fitted as one
# record for all slip angles, with the structure docs/steering.md found
# best (the exponent reads the total slip and grows with the lateral slip,
# ny; the maximum-stress coefficients grow with the slip angle, c1b and c2b;
# the side wall is mobilised by its travel into the soil and the wedge it
# pushes slides along it), cross-validated leaving each slip angle out; then
# the validation figure: F_x, F_y and sinkage against the wheel-frame slip,
# one column of panels per slip angle, the measured trials against the
# model at the mean load.
# Usage: bash examples/calibrate_slip_angle.sh [OUT_DIR] [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-calibration}
tt=${2:-$here/build}/terratyre
mkdir -p "$out"
data=$here/data/measured/single_wheel_smooth_sand_slip_angle.csv
start=$here/data/measured/smooth_sand_start.toml
# the testbed's wheel (r 58 mm, b 50 mm, smooth, rigid, Wong-Reece stresses);
# gamma from the authors' measured density, 1330 kg/m^3 x 9.81 m/s^2
setup=(--terrain-file "$start" --terrain "Smooth sand hand-tuned" --set gamma=13047 --set ny=0.1 --set c1b=0 --set c2b=0
       --tyre radius=0.058 --tyre width=0.05 --tyre lug_height=0 --stage wong-reece --sinkage-limit 1
       --slip-sinkage total --bulldozing wall-travel --wall-friction soil)
record=$out/fitted_slip_angle.toml
echo "== one record for all slip angles: F_x (as DP), F_y and sinkage, sigmas from the repeats"
"$tt" fit --data "$data" "${setup[@]}" --columns DP_std=,Fy_std= --fit n1,n2,ny,c1b,c2b,kphi,c,K \
    --cross-validate-by slip_angle --name "Smooth sand fitted, slip angle" -o "$record" | tee "$out/fit_slip_angle.txt"

echo "== the model at each slip angle's mean load, against the wheel-frame slip"
curves=$out/slip_angle_model.csv
points=$out/slip_angle_measured.csv
# measured: wheel-frame slip from the speeds (docs/calibration.md), by commanded angle
awk -F, 'BEGIN { OFS = ","; print "angle_deg,slip,Fx_N,Fy_N,sinkage_mm,load_N" }
    /^#/ || $1 == "trial" { next }
    { b = $3 * 3.141592653589793 / 180; v = $12 * cos(b); w = $13
      s = (w >= v) ? (w > 0 ? 1 - v / w : 0) : w / v - 1
      print $2, s, $8, $10, $7 * 1000, $5 }' "$data" >"$points"
: >"$curves.tmp"
for angle in 0 15 30 45 60 75; do
    load=$(awk -F, -v a="$angle" 'NR > 1 && $1 == a { s += $6; n++ } END { printf "%.4f", s / n }' "$points")
    "$tt" sweep --fitted "$record" --load "$load" --slip -1:0.95:0.025 --slip-angle "$angle" -o "$out/sweep_$angle.csv" \
        2>>"$out/slip_angle_sweeps.log" || true  # exit 1: some slips immobilise the wheel (rows kept, empty)
    # (the terrain's name is quoted and holds a comma: replaced before splitting)
    awk -F, -v a="$angle" '/^#/ { next } { sub(/^"[^"]*"/, "terrain") } !h { for (k = 1; k <= NF; ++k) c[$k] = k; h = 1; next }
        $(c["status"]) == "ok" { print a "," $(c["slip"]) "," $(c["DP_N"]) "," $(c["Fy_N"]) "," 1000 * $(c["z0_m"]) }' \
        "$out/sweep_$angle.csv" >>"$curves.tmp"
    rm -f "$out/sweep_$angle.csv"
done
{ echo "angle_deg,slip,Fx_N,Fy_N,sinkage_mm"; cat "$curves.tmp"; } >"$curves"
rm -f "$curves.tmp"

echo "== the validation figure"
cat >"$out/slip_angle_validation.gp" <<'GP'
# F_x, F_y and sinkage against slip, one column per slip angle: measured
# trials (points) against the fitted record at the mean load (lines).
set terminal pngcairo size 1500,900 font ",10"
set output OUT
set datafile separator ","
set multiplot layout 3,6 margins 0.06,0.99,0.07,0.93 spacing 0.012,0.03 \
    title "Smooth wheel on sand under slip angle: one fitted record (".NAME.") against 162 trials" noenhanced
angles = "0 15 30 45 60 75"
labels = "F_x [N]|F_y [N]|sinkage [mm]"
cols = "3 4 5"
set xrange [-1.05:1]
set grid
do for [row = 1:3] {
    do for [k = 1:6] {
        a = word(angles, k) + 0
        c = word(cols, row) + 0
        set title (row == 1 ? sprintf("%d deg", a) : "")
        set xlabel (row == 3 ? "slip i [-]" : "")
        set format x (row == 3 ? "%g" : "")
        set ylabel (k == 1 ? (row == 1 ? "F_x [N]" : row == 2 ? "F_y [N]" : "sinkage [mm]") : "")
        set format y (k == 1 ? "%g" : "")
        if (row == 1) { set yrange [-45:10] }
        if (row == 2) { set yrange [-40:5] }
        if (row == 3) { set yrange [0:65] }
        plot MEAS using ($1 == a ? $2 : NaN):(column(c)) with points pt 7 ps 0.6 lc rgb "#0072B2" \
                 title (k == 1 && row == 1 ? "measured" : ""), \
             MODEL using ($1 == a ? $2 : NaN):(column(c)) with lines lw 2 lc rgb "#D55E00" \
                 title (k == 1 && row == 1 ? "model, mean load" : "")
    }
}
unset multiplot
GP
gnuplot -e "OUT='$out/slip_angle_validation.png'; MEAS='$points'; MODEL='$curves'; NAME='fitted_slip_angle.toml'" \
    "$out/slip_angle_validation.gp"
echo "results in $out/ (the record $record, the figure $out/slip_angle_validation.png)"
