#!/usr/bin/env bash
# A fitted record reproduces its own set-up: terratyre fit -o writes the
# tyre and model of its wheel rows beside the terrain, and --fitted FILE
# gives contact, sinkage, sweep and simulate exactly the rows of the same
# set-up repeated by hand; command-line options change it; records that
# cannot say their set-up are refused by name.
# Usage: fitted_record.sh TERRATYRE SOURCE_DIR
set -u
tt=$1
src=$2
source "$(dirname "$0")/checks.sh"
dir=$tmp
rows() { grep -v '^#' "$1"; }

# same NAME ARGS_A -- ARGS_B: the two commands' result rows are identical
same() {
    local name=$1 a=() b=()
    shift
    while [ "$1" != "--" ]; do a+=("$1"); shift; done
    shift
    b=("$@")
    if "$tt" "${a[@]}" >"$dir/a" 2>"$dir/a.err" && "$tt" "${b[@]}" >"$dir/b" 2>"$dir/b.err" &&
        cmp -s <(rows "$dir/a") <(rows "$dir/b") && [ -s "$dir/a" ]; then
        ok "$name"
    else
        bad "$name: $(cat "$dir/a.err" "$dir/b.err" | head -c 300); $(diff <(rows "$dir/a") <(rows "$dir/b") | head -4)"
    fi
}

# the smooth testbed wheel: every value away from the defaults, so a set-up
# not carried over shows in every row
wheel=(--tyre radius=0.058 --tyre width=0.05 --tyre lug_height=0 --tyre lug_friction=0.3 --stage wong-reece
       --sinkage-limit 1 --nodes 24 --exit lambda --lambda 0.2)
record=$dir/fitted.toml
if "$tt" fit --data "$src/data/measured/single_wheel_smooth_sand.csv" --terrain-file "$src/data/measured/smooth_sand_start.toml" \
    --terrain "Smooth sand hand-tuned" "${wheel[@]}" --columns DP_std= --fit kphi,c --name "Smooth sand fitted" \
    -o "$record" >"$dir/fit.out" 2>&1; then
    ok "fit writes a record"
else
    bad "fit: $(tail -3 "$dir/fit.out")"
fi
grep -q '^\[tyre\]' "$record" && grep -q '^\[model\]' "$record" && grep -q '^lug_friction = 0.29999999999999999$' "$record" &&
    grep -q '^stage = "wong-reece"$' "$record" && grep -q '^lambda = 0.20000000000000001$' "$record" &&
    grep -q '^nodes = 24$' "$record" && ok "the record carries the tyre and model" || bad "the record's set-up: $(tail -30 "$record")"

by_hand=(--terrain-file "$record" --terrain "Smooth sand fitted" "${wheel[@]}")
same "contact --fitted" contact --fitted "$record" --sinkage 0.012 --slip 0.4 --csv -- contact "${by_hand[@]}" --sinkage 0.012 --slip 0.4 --csv
same "sinkage --fitted" sinkage --fitted "$record" --load 21 --slip -0.3 --csv -- sinkage "${by_hand[@]}" --load 21 --slip -0.3 --csv
same "sweep --fitted" sweep --fitted "$record" --load 18,24 --slip -1:0.9:0.1 -- sweep "${by_hand[@]}" --load 18,24 --slip -1:0.9:0.1
# the testbed's carriage: a 2 kg wheel load on a 58 mm wheel at 10 mm/s
cat >"$dir/testbed.toml" <<'TOML'
[vehicle]
body_mass = 1.5
wheel_mass = 0.5
spring = 20000
damper = 200
inertia = 0.001
frontal_area = 0
[initial]
speed = 0.01
omega = 0.19
[torque]
value = 0.05
TOML
same "simulate --fitted" simulate "$dir/testbed.toml" --fitted "$record" --end 0.5 -- simulate "$dir/testbed.toml" "${by_hand[@]}" --end 0.5
# the test can fail: the same call without the set-up gives other rows
"$tt" sinkage --terrain-file "$record" --terrain "Smooth sand fitted" --load 21 --slip -0.3 --csv >"$dir/plain" 2>&1
"$tt" sinkage --fitted "$record" --load 21 --slip -0.3 --csv >"$dir/fitted" 2>&1
cmp -s <(rows "$dir/plain") <(rows "$dir/fitted") && bad "--fitted changes nothing against the defaults" || ok "--fitted differs from the default set-up"

over=(--tyre lug_height=0.005 --tread on --set gamma=15000 --slip-angle 30)
same "--fitted with a tyre, a switch and a terrain value changed" sinkage --fitted "$record" "${over[@]}" --load 20 --slip 0.2 --csv -- \
    sinkage "${by_hand[@]}" "${over[@]}" --load 20 --slip 0.2 --csv
same "--fitted with another stage" contact --fitted "$record" --stage full --sinkage 0.01 --csv -- \
    contact --terrain-file "$record" --terrain "Smooth sand fitted" --tyre radius=0.058 --tyre width=0.05 --tyre lug_height=0 \
    --tyre lug_friction=0.3 --stage full --sinkage 0.01 --csv
same "--fitted with a library terrain" contact --fitted "$record" --terrain "LETE sand" --sinkage 0.01 --csv -- \
    contact --terrain "LETE sand" "${wheel[@]}" --sinkage 0.01 --csv
same "the record is still a terrain file" contact --terrain-file "$record" --terrain "Smooth sand fitted" --sinkage 0.01 --csv -- \
    contact --terrain-file "$record" --terrain "smooth_sand_fitted" --sinkage 0.01 --csv

expect_error "a plain terrain file" "smooth_sand_start.toml: a fitted record holds one \[\[terrain\]\] record, this file 3" \
    contact --fitted "$src/data/measured/smooth_sand_start.toml" --sinkage 0.01
sed '/^\[tyre\]/,$d' "$record" >"$dir/old.toml"
expect_error "a record without its set-up" "old.toml:1:1: not a fitted record with its set-up: no \[tyre\] section" \
    contact --fitted "$dir/old.toml" --sinkage 0.01
sed 's/^tread = false/treads = false/' "$record" >"$dir/typo.toml"
expect_error "a misspelt model key" "typo.toml:[0-9]+:1: unknown key treads in \[model\]" contact --fitted "$dir/typo.toml" --sinkage 0.01
sed 's/^radius = .*/radius = -1/' "$record" >"$dir/neg.toml"
expect_error "a tyre value out of range" "neg.toml:[0-9]+:[0-9]+: radius" contact --fitted "$dir/neg.toml" --sinkage 0.01
sed 's/^exit = .*/exit = "sideways"/' "$record" >"$dir/exit.toml"
expect_error "an unknown switch value" "exit.toml:[0-9]+:[0-9]+: exit must be one of" contact --fitted "$dir/exit.toml" --sinkage 0.01
expect_error "--fitted with --terrain-file" "--fitted .* and --terrain-file .* both name the terrain file" \
    contact --fitted "$record" --terrain-file "$record" --sinkage 0.01
expect_error "a missing record" "nothing.toml" contact --fitted "$dir/nothing.toml" --sinkage 0.01

finish fitted_record
