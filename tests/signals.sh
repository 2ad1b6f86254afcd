#!/usr/bin/env bash
# Every signal a user sends leaves no temporary behind: SIGTERM, SIGHUP and
# SIGINT in the middle of a simulate writing its rows, a sweep of every
# terrain, and a fit with a long bootstrap writing its record, residuals and
# figure.  The command ends by that signal (exit 128 + its number) and
# neither its output nor a .partial file is left.  (The map tool's own:
# tests/maps_files.py.)  Usage: signals.sh TERRATYRE SOURCE_DIR
set -u
tt=$(realpath "$1")
src=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/checks.sh"
cd "$tmp"
cp "$src/data/measured/single_wheel_smooth_sand.csv" data.csv
cp "$src/data/measured/smooth_sand_start.toml" start.toml
fit=(fit --data data.csv --terrain-file start.toml --terrain "Smooth sand hand-tuned" --tyre radius=0.058
     --tyre width=0.05 --tyre lug_height=0 --stage wong-reece --sinkage-limit 1 --columns DP_std= --fit n1,n2,kphi,c,K
     --bootstrap 5000 --allow-large -o out.toml --residuals res.csv --plot fig.png)
runs=("simulate --end 5000 --integrator rk4 --dt 0.0005 --output-interval 0.0005 --allow-large -o out.csv"
      "sweep --terrain all --load 1000,2000,3000,4000,5000,6000,7000,8000 --slip 0:0.9:0.0005 --threads 1 --allow-large -o out.csv")
for sig in TERM HUP INT; do
    for run in "${runs[@]}" FIT; do
        if [ "$run" = FIT ]; then set -- "${fit[@]}"; else read -ra args <<<"$run"; set -- "${args[@]}"; fi
        # a background job of a script starts with SIGINT ignored; a terminal's Ctrl-C does not
        /usr/bin/python3 -c 'import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL)
os.execv(sys.argv[1], sys.argv[1:])' "$tt" "$@" >/dev/null 2>&1 &
        pid=$!
        sleep 1.5
        kill -s "$sig" "$pid"
        wait "$pid"
        rc=$?
        left=$(ls -A | grep -E 'partial|^out\.|^res\.|^fig\.' | tr '\n' ' ')
        want=$((128 + $(kill -l "$sig")))
        if [ "$rc" -eq "$want" ] && [ -z "$left" ]; then
            ok "SIG$sig during $1: exit $rc, nothing left"
        else
            bad "SIG$sig during $1: exit $rc (wanted $want), left: $left"
        fi
        rm -f out.* res.* fig.* .*partial*
    done
done
finish "signals"
