#!/usr/bin/env bash
# No command writes onto a file it reads, under any name for it (the same
# path, ./path, a symbolic link): fit's -o, --residuals and --plot (whose
# data table is FIG.csv) against its --data and --terrain-file, sweep -o
# against its terrain file, simulate -o against its scenario, torque series
# and profile.  Each is refused before any work with exit 2, naming the
# input, and the input is unchanged.  Usage: no_output_onto_input.sh TERRATYRE SOURCE_DIR
set -u
tt=$(realpath "$1")
src=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/checks.sh"
cd "$tmp"
cp "$src/data/measured/single_wheel_smooth_sand.csv" fig.csv
cp "$src/data/measured/smooth_sand_start.toml" start.toml
cp "$src/data/terrains.toml" terrains.toml
cp "$src/examples/torque_series.toml" "$src/examples/torque_series.csv" .
printf '0,0\n1,0\n2,0.05\n3,0\n20,0\n' >profile.csv
printf '[path]\nfile = "profile.csv"\n[run]\nend_time = 1\n' >path.toml
ln -s fig.csv link.csv
md5sum fig.csv start.toml terrains.toml torque_series.toml torque_series.csv profile.csv path.toml >sums

fit=(fit --data fig.csv --terrain-file start.toml --terrain "Smooth sand hand-tuned" --tyre radius=0.058
     --tyre width=0.05 --tyre lug_height=0 --stage wong-reece --sinkage-limit 1 --columns DP_std= --fit kphi)
refused() { # NAME PATTERN -- command...: exit 2 within 10 s (no fit run first), the pattern in stderr
    local name=$1 pattern=$2
    shift 3
    SECONDS=0
    timeout 60 "$@" >out 2>err
    local rc=$?
    if [ "$rc" -eq 2 ] && grep -qE -- "$pattern" err && [ "$SECONDS" -lt 10 ]; then
        ok "$name"
    else
        bad "$name: exit $rc after $SECONDS s: $(head -2 err)"
    fi
}
refused "fit --plot whose data table is the --data file" "fig.csv is the --data file" -- "$tt" "${fit[@]}" --plot fig.png
refused "fit --residuals onto --data" "--residuals fig.csv is the --data file" -- "$tt" "${fit[@]}" --residuals fig.csv
refused "fit -o onto --data" "-o fig.csv is the --data file" -- "$tt" "${fit[@]}" -o fig.csv
refused "fit -o onto ./ the --data file" "--data file" -- "$tt" "${fit[@]}" -o ./fig.csv
refused "fit -o through a link to --data" "-o link.csv is the --data file" -- "$tt" "${fit[@]}" -o link.csv
refused "fit -o onto its --terrain-file" "-o start.toml is the --terrain-file" -- "$tt" "${fit[@]}" -o start.toml
refused "sweep -o onto its --terrain-file" "terrains.toml: it is the --terrain-file" -- \
    "$tt" sweep --terrain-file terrains.toml --terrain "LETE sand" -o terrains.toml
refused "simulate -o onto its scenario" "it is the scenario" -- "$tt" simulate torque_series.toml -o torque_series.toml
refused "simulate -o onto its torque series" "it is the \[torque\] series" -- \
    "$tt" simulate torque_series.toml -o torque_series.csv
refused "simulate -o onto its profile" "it is the \[path\] profile" -- "$tt" simulate path.toml -o profile.csv
refused "simulate --plot whose data is the scenario" "path.csv|scenario" -- "$tt" simulate path.toml --plot path.png -o path.toml
if md5sum --quiet -c sums; then ok "every input is unchanged"; else bad "an input was written"; fi
"$tt" "${fit[@]}" -o fitted.toml --residuals res.csv >/dev/null 2>err && [ -s fitted.toml ] && [ -s res.csv ] &&
    ok "the same fit to other names runs" || bad "the fit to other names: $(tail -2 err)"
finish "no output onto an input"
