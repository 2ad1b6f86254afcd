#!/usr/bin/env bash
# Regenerates every figure of docs/figures.md from the built-in defaults and
# the example scenarios into OUT_DIR (default docs/figures).
# Usage: bash scripts/gallery.sh [OUT_DIR] [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$here/docs/figures}
mkdir -p "$out"
out=$(cd "$out" && pwd) # the folder as given, before the cd below
build=${2:-$here/build}
tt=$(cd "$build" && pwd)/terratyre
cd "$here"
run() { echo "+ terratyre $* --figure-size paper"; "$tt" "$@" --figure-size paper; }

# the report's Figures 2 and 3: W and DP against slip, with and without return
run sweep --terrain "LETE sand" --stage front,return --sinkage 0.05 --slip 0:0.9:0.01 --plot "$out/load_and_pull_with_return.png"
# every stage of the model under the quarter-car load (the iterative model)
run sweep --terrain "LETE sand" --stage front,return,wong-reece,tread,full --load 5493.6 --plot "$out/stages_at_quarter_car_load.png"
# several terrains with the full model
run sweep --terrain "LETE sand,Dry sand,Sandy loam 4,Rubicon sandy loam,Grenville loam,Compact sand" --load 5493.6 --plot "$out/terrains_at_quarter_car_load.png"
# Figures 1 and 4: Bekker pressure with elastic return, entry and exit angles
run distribution --terrain "LETE sand" --stage return --sinkage 0.06 --slip 0.2 --plot "$out/distribution_with_return.png"
# Figure 5: two terrains, different exit angles
run distribution --terrain "LETE sand,Dry sand" --stage return --sinkage 0.06 --slip 0.2 --plot "$out/exit_angle_two_terrains.png"
# Figure 6: the Wong-Reece maximum moves forward with slip
run distribution --terrain "LETE sand,Sandy loam 4" --stage wong-reece --sinkage 0.08 --slip 0,0.3,0.6,0.9 --plot "$out/maximum_moves_with_slip.png"
# Figures 8 and 9: the pneumatic tyre's loaded profile and the rigid circle
run distribution --terrain "LETE sand" --sinkage 0.05 --slip 0.2 --profile-plot "$out/pneumatic_profile.png"
# Figure 12: the vertical loop settling
run simulate examples/vertical_loop.toml --plot "$out/vertical_loop.png"
# Figures 13 and 14: constant torque, the report's set-up
run simulate --plot "$out/constant_torque.png"
# Figure 15: a torque ramp
run simulate examples/ramp_torque.toml --plot "$out/ramp_torque.png"
# traction control holding 20 % slip
run simulate examples/traction_control.toml --plot "$out/traction_control.png"
# calibration on the measured smooth-wheel trials, and a prediction with its band
wheel=(--tyre radius=0.058 --tyre width=0.05 --tyre lug_height=0 --stage wong-reece --sinkage-limit 1)
run fit --data data/measured/single_wheel_smooth_sand.csv --terrain-file data/measured/smooth_sand_start.toml \
    --terrain "Smooth sand hand-tuned" "${wheel[@]}" --columns DP_std= --fit n1,n2,kphi,c,K --name "Smooth sand fitted" \
    --date 2026-12-15 -o "$out/fitted_smooth_sand.toml" --plot "$out/fit_smooth_sand.png" >/dev/null
run sweep --terrain-file "$out/fitted_smooth_sand.toml" --terrain "Smooth sand fitted" "${wheel[@]}" --load 30 \
    --slip -1:0.9:0.02 --uncertainty linear --plot "$out/prediction_band_smooth_sand.png"
rm -f "$out/fitted_smooth_sand.toml"
# terrain along the path: gradeability, wheels in one rut, a bump and soil patches
run gradeability --terrain all --stage wong-reece --plot "$out/gradeability.png"
run multipass --terrain "LETE sand" --stage wong-reece --exit none --passes 12 --set Au=5e10 --plot "$out/multipass.png"
run simulate examples/path_bump_and_soils.toml --plot "$out/path_bump_and_soils.png"
# steering: a steady turn and a lane change of the single-track vehicle, and the
# tyre's lateral force and friction ellipse (matplotlib, from terratyre sweep)
"$tt" simulate examples/steady_turn.toml --quiet --plot "$out/steady_turn.png" # three panels: the screen size
"$tt" simulate examples/lane_change.toml --quiet --plot "$out/lane_change.png"
run distribution --terrain "LETE sand" --sinkage 0.04 --slip 0,0.3 --slip-angle 15 --plot "$out/distribution_slip_angle.png"
/usr/bin/python3 scripts/steering_figures.py "$tt" "$out"
# Ishigami et al. (2007)'s wheel and soil (the terratyre package scripts/setup.sh installs)
/usr/bin/python3 scripts/ishigami_comparison.py "$out"
# the measured smooth wheel under slip angle, one fitted record (its example)
cal=$(mktemp -d)
bash examples/calibrate_slip_angle.sh "$cal" "$(dirname "$tt")" >/dev/null
cp "$cal/slip_angle_validation.png" "$out/slip_angle_validation.png"
rm -rf "$cal"
echo "figures in $out/"
