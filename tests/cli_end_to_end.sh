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

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
