#!/usr/bin/env bash
# The command line as a user drives it: good runs, bad input, output files.
# Usage: cli_end_to_end.sh PATH/TO/terratyre
set -u
tt=$1
pass=0
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

check() { # check NAME EXPECTED_EXIT PATTERN_IN_STDERR_OR_STDOUT -- command...
    local name=$1 want=$2 pattern=$3
    shift 4
    "$@" >"$tmp/out" 2>"$tmp/err"
    local rc=$?
    if [ "$rc" -eq "$want" ] && grep -qE -- "$pattern" "$tmp/out" "$tmp/err"; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1))
        echo "FAIL: $name (exit $rc, wanted $want; pattern '$pattern')"
        sed 's/^/    /' "$tmp/err" | head -5
    fi
}

# good runs
check "help" 0 "commands:" -- "$tt" --help
for c in terrains contact sinkage sweep distribution; do
    check "$c --help" 0 "usage: terratyre $c" -- "$tt" "$c" --help
done
check "terrains" 0 "Snow 3" -- "$tt" terrains
check "terrains show" 0 "assumed" -- "$tt" terrains --show "loose sand"
check "contact" 0 "drawbar pull" -- "$tt" contact --sinkage 0.05 --slip 0.2
check "contact csv" 0 "^\"LETE sand\",full," -- "$tt" contact --sinkage 0.05 --slip 0.2 --csv
check "sinkage" 0 "status +ok" -- "$tt" sinkage --load 5000 --slip 0.1
check "immobilised" 1 "immobilised" -- "$tt" sinkage --terrain "Sandy loam 6" --load 5493.6
check "sweep" 0 "^\"Dry sand\",front,.*,ok," -- "$tt" sweep --terrain "dry sand" --stage front,return --sinkage 0.05 --slip 0:0.9:0.1
check "distribution" 0 "theta_deg" -- "$tt" distribution --sinkage 0.06 --slip 0,0.3,0.6
check "override" 0 "K=0.02\(override\)" -- "$tt" contact --sinkage 0.05 --set K=0.02 --csv

# switch combinations: what the header says is what was computed, or a refusal naming the conflict
check "front + lambda refused" 2 "exit = lambda sets a rear contact, but pressure = bekker-front" -- \
    "$tt" contact --sinkage 0.05 --pressure bekker-front --exit lambda --lambda 0.9
check "front header" 0 "pressure=bekker-front tread" -- "$tt" contact --sinkage 0.05 --pressure bekker-front --csv
check "fixed exit angle" 0 "exit=angle \(10 deg\)" -- "$tt" contact --sinkage 0.05 --theta-r 10 --csv
check "fixed theta_m" 0 "max-stress angle +7.5000 deg" -- "$tt" contact --sinkage 0.05 --theta-m 7.5
check "skid is a slip" 0 "^slip +-0.2$" -- "$tt" contact --sinkage 0.05 --skid 0.25 --braking towed
check "capped exit said" 0 "capped at the entry angle" -- "$tt" contact --sinkage 0.01 --stage return

# terratyre check: every shipped file is valid; a bad one is named at file:line:column
for f in "$(dirname "$0")"/../data/*.toml "$(dirname "$0")"/../examples/*.toml; do
    check "check $(basename "$f")" 0 "valid" -- "$tt" check "$f"
done
printf '[[terrain]]\nname = "x"\nv = {a = 1}\n' >"$tmp/inline.toml"
check "check names an unsupported TOML feature" 2 "inline.toml:3:5: this TOML feature is not supported: inline tables" -- \
    "$tt" check "$tmp/inline.toml"
printf "[[terrain]]\nname = 'Lit'\nunits = 'SI'\nn = 1.1\nkc = 990\nkphi = 1_528_400\nc = 1040\nphi = 28\nK = 0.025\n" \
    >"$tmp/literal.toml"
check "literal strings and digit separators" 0 "kphi=1.5284e\+06" -- "$tt" check "$tmp/literal.toml"

# inputs for reproducing papers
check "show gives SI beside the file's units" 0 "^  k1 +20 lb/in\^2 +137895.15 Pa +measured" -- \
    "$tt" terrains --show "compact sand"
check "set law" 0 "law wong-reece; n=0.79 k1=10000\(override\)" -- \
    "$tt" contact --sinkage 0.05 --set k1=1e4 --set law=wong-reece --set k2=5e5 --csv
check "set law needs its values" 2 "has no value for k1" -- "$tt" contact --sinkage 0.05 --set law=wong-reece
check "the sinkage limit is a setting" 1 "sinkage_limit = 0.5 of the radius, which can be raised" -- \
    "$tt" sinkage --terrain "Sandy loam 6" --load 5493.6

# the thread count never changes a sweep: byte-identical at 1, 2, 4 and 7 threads
for n in 1 2 4 7; do
    "$tt" sweep --terrain all --stage tread,full --load 3000,5493.6 --slip 0:0.9:0.05 --threads "$n" \
        -o "$tmp/threads_$n.csv" 2>/dev/null
done
for n in 2 4 7; do
    if [ -s "$tmp/threads_1.csv" ] && cmp -s "$tmp/threads_1.csv" "$tmp/threads_$n.csv"; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1))
        echo "FAIL: sweep at $n threads differs from 1 thread"
    fi
done
check "threads 0" 2 "--threads.*outside|--threads.*must" -- "$tt" sweep --threads 0
check "a list where one number goes" 2 "--slip '0.1,0.2' is a list or a range, and --slip takes one number: .terratyre sweep. takes lists" -- "$tt" contact --sinkage 0.05 --slip 0.1,0.2
check "a step longer than the output interval names both options" 2 "step = 0.1 s \\(\\[run\\] step, --dt\\) is longer than output_interval = 0.01 s \\(\\[run\\] output_interval, --output-interval\\)" -- "$tt" simulate --dt 0.1
check "MATLAB's start:step:stop" 2 "--slip 0:0.01:0.9 is FROM:TO:STEP, from 0 to 0.01 in steps of 0.9: that is the one value 0. For MATLAB's start:step:stop write 0:0.9:0.01" -- "$tt" sweep --slip 0:0.01:0.9
check "skid and slip together" 2 "give --slip \\(a driven wheel\\) or --skid \\(a towed one\\), not both" -- "$tt" contact --sinkage 0.05 --skid 0.5 --slip 0.2
check "threads fraction" 2 "--threads 2.5 must be a whole number in \[1, 1024\]" -- "$tt" sweep --threads 2.5

# a sweep to a file is complete: 91 data rows for one terrain, no partial file left
"$tt" sweep --terrain "LETE sand" -o "$tmp/sweep.csv" 2>/dev/null
rows=$(grep -vc '^#' "$tmp/sweep.csv")
if [ "$rows" -eq 92 ] && [ ! -e "$tmp/sweep.csv.partial" ] && ! grep -qi nan "$tmp/sweep.csv"; then
    pass=$((pass + 1))
else
    fail=$((fail + 1)); echo "FAIL: sweep file has $rows lines"
fi

# bad input: exit 2, a message naming the value
check "unknown command" 2 "unknown command 'fly'" -- "$tt" fly
check "unknown terrain" 2 "unknown terrain 'moon dust'" -- "$tt" contact --terrain "moon dust" --sinkage 0.05
check "negative width" 2 "width = -0.3 m" -- "$tt" contact --sinkage 0.05 --tyre width=-0.3
check "nan slip" 2 "--slip 'nan' is not a decimal number" -- "$tt" contact --sinkage 0.05 --slip nan
check "slip range" 2 "outside the allowed range \[-1, 1\]" -- "$tt" contact --sinkage 0.05 --slip 1.5
check "garbage number" 2 "trailing characters" -- "$tt" contact --sinkage 0.05x
check "sinkage too deep" 2 "z0 = 0.9 m is outside" -- "$tt" contact --sinkage 0.9
check "missing sinkage" 2 "needs --sinkage" -- "$tt" contact
check "bad stage" 2 "--stage 'soup'" -- "$tt" sweep --stage soup
check "bad override" 2 "phi = 95 deg" -- "$tt" contact --sinkage 0.05 --set phi=95
check "unknown option" 2 "unknown option '--speed'" -- "$tt" contact --speed 3
check "negative load" 2 "--load -5 is outside" -- "$tt" sinkage --load -5
check "missing file" 2 "cannot open" -- "$tt" terrains --terrain-file "$tmp/none.toml"
printf '[[terrain]]\nname = "X"\nunits = "SI"\nn = 0.79x\n' >"$tmp/bad.toml"
check "malformed file" 2 "bad.toml:4:5: n = 0.79x" -- "$tt" terrains --terrain-file "$tmp/bad.toml"
check "nodes" 2 "nodes = 500" -- "$tt" contact --sinkage 0.05 --nodes 500

# a failed run leaves no output file behind
"$tt" sweep --terrain "moon dust" -o "$tmp/never.csv" 2>/dev/null
if [ ! -e "$tmp/never.csv" ] && [ ! -e "$tmp/never.csv.partial" ]; then
    pass=$((pass + 1))
else
    fail=$((fail + 1)); echo "FAIL: a failed sweep left a file"
fi

# simulate: the default scenario, bad scenarios, immobilisation
check "simulate help" 0 "usage: terratyre simulate" -- "$tt" simulate --help
check "simulate default" 0 "end time reached" -- "$tt" simulate --end 0.5 -o "$tmp/sim.csv"
check "simulate immobilised" 1 "immobilised at t = 0\.[0-9]+ s" -- "$tt" simulate --terrain "Sandy loam 6" -o "$tmp/imm.csv"
if grep -q "^# status: immobilised" "$tmp/imm.csv" && ! grep -qi nan "$tmp/imm.csv"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: immobilised CSV lacks its status line"; fi
check "simulate bad terrain" 2 "unknown terrain 'mud'" -- "$tt" simulate --terrain mud
check "simulate bad end" 2 "--end 'x' is not a decimal number" -- "$tt" simulate --end x
check "simulate bad mode" 2 "--mode 'sideways'" -- "$tt" simulate --mode sideways
check "simulate missing file" 2 "cannot open" -- "$tt" simulate "$tmp/none.toml"
printf '[vehicle]\nbody_mass = -5\n' >"$tmp/s1.toml"
check "scenario range" 2 "s1.toml:2:1: body_mass = -5 kg is outside" -- "$tt" simulate "$tmp/s1.toml"
printf '[vehicle]\nbody_mas = 5\n' >"$tmp/s2.toml"
check "scenario unknown key" 2 "s2.toml:2:1: unknown key body_mas in \[vehicle\]" -- "$tt" simulate "$tmp/s2.toml"
printf '[torque]\nkind = "warp"\n' >"$tmp/s3.toml"
check "scenario bad choice" 2 "s3.toml:2:1: kind must be one of" -- "$tt" simulate "$tmp/s3.toml"
printf '[run]\nend_time = 1e999\n' >"$tmp/s4.toml"
check "scenario inf" 2 "s4.toml:2:12: .*not a finite number" -- "$tt" simulate "$tmp/s4.toml"
printf '[torque]\nkind = "series"\nfile = "t.csv"\n' >"$tmp/s5.toml"
printf '0,0\n1,5\n1,7\n' >"$tmp/t.csv"
check "series not increasing" 2 "t.csv:3: time 1 s does not increase" -- "$tt" simulate "$tmp/s5.toml"
printf '[terrain]\nname = "LETE sand"\nphi = 95\n' >"$tmp/s6.toml"
check "scenario terrain override" 2 "s6.toml:3:1: phi = 95 deg" -- "$tt" simulate "$tmp/s6.toml"

# every library terrain with the default vehicle ends with a stated status, never NaN
while IFS= read -r name; do
    "$tt" simulate --terrain "$name" --end 1.5 -o "$tmp/t.csv" 2>"$tmp/err"
    rc=$?
    if { [ "$rc" -eq 0 ] && grep -q "^# status: end time reached" "$tmp/t.csv"; } ||
       { [ "$rc" -eq 1 ] && grep -q "^# status: immobilised" "$tmp/t.csv"; } &&
       ! grep -qi nan "$tmp/t.csv"; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1)); echo "FAIL: simulate on $name (exit $rc)"; cat "$tmp/err"
    fi
done < <("$tt" terrains --csv | grep -v '^#' | tail -n +2 | cut -d'"' -f2)

# one angle convention: the command line and its files take degrees; a phi that looks like radians is warned of
"$tt" sinkage --load 3000 --set phi=0.5 --csv >"$tmp/out" 2>"$tmp/err"
if grep -q 'phi = 0.5 deg is below 1.6 deg: was it given in radians' "$tmp/err" &&
   "$tt" sinkage --load 3000 --set phi=30 --csv 2>&1 >/dev/null | { ! grep -q warning; }; then
    pass=$((pass + 1))
else
    fail=$((fail + 1)); echo "FAIL: phi = 0.5 (radians?) is warned of, phi = 30 is not"; cat "$tmp/err"
fi
printf '[terrain]\nname = "LETE sand"\nphi = 0.52\n' >"$tmp/rad.toml"
if "$tt" check "$tmp/rad.toml" 2>&1 >/dev/null | grep -q 'phi = 0.52 deg is below 1.6 deg'; then
    pass=$((pass + 1))
else
    fail=$((fail + 1)); echo "FAIL: a scenario's [terrain] phi = 0.52 is warned of by check"
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
