#!/usr/bin/env bash
# Slopes from the command line: level ground (--slope 0) is the level model
# byte for byte; the gradeability agrees with a quarter-car run at that
# slope (within 0.05 deg it holds its speed: faster just below, slower just
# above); bad slopes are refused.  Usage: slope_cli.sh TERRATYRE
set -u
tt=$1
source "$(dirname "$0")/checks.sh"
dir=$tmp

# level ground: the same bytes
"$tt" sweep --terrain "LETE sand,Dry sand" --load 4000 --slip 0:0.9:0.3 -o "$dir/a.csv"
"$tt" sweep --terrain "LETE sand,Dry sand" --load 4000 --slip 0:0.9:0.3 --slope 0 -o "$dir/b.csv"
if cmp -s <(grep -v '^#' "$dir/a.csv" | cut -d, -f1-23) <(grep -v '^#' "$dir/b.csv" | cut -d, -f1-23); then
    ok "sweep --slope 0 gives the level sweep's columns byte for byte"
else
    bad "sweep --slope 0 differs from the level sweep"
fi
"$tt" simulate --end 2 -o "$dir/s0.csv" 2>/dev/null
"$tt" simulate --end 2 --slope 0 -o "$dir/s1.csv" 2>/dev/null
cmp -s "$dir/s0.csv" "$dir/s1.csv" && ok "simulate --slope 0 is the level run byte for byte" ||
    bad "simulate --slope 0 differs from the level run"

printf '[run]\nend_time = 2\n[path]\nprofile = "flat"\n' >"$dir/flat.toml"
"$tt" simulate "$dir/flat.toml" -o "$dir/s2.csv" 2>/dev/null
if cmp -s <(grep -v '^#' "$dir/s0.csv" | cut -d, -f1-22) <(grep -v '^#' "$dir/s2.csv" | cut -d, -f1-22); then
    ok "a flat [path] profile is the level run byte for byte (its extra columns aside)"
else
    bad "a flat [path] profile differs from the level run"
fi

# the sections in either order: a torque series read after a profile table
# leaves the table in place (it was freed, and read after free)
printf '0,0\n1,0\n2,0.05\n3,0\n20,0\n' >"$dir/profile.csv"
printf '0,300\n10,300\n' >"$dir/series.csv"
path='[path]\nfile = "profile.csv"\n'
torque='[torque]\nkind = "series"\nfile = "series.csv"\n'
printf "$path$torque[run]\nend_time = 3\n" >"$dir/path_first.toml"
printf "$torque$path[run]\nend_time = 3\n" >"$dir/torque_first.toml"
"$tt" simulate "$dir/path_first.toml" -q -o "$dir/p1.csv"
"$tt" simulate "$dir/torque_first.toml" -q -o "$dir/p2.csv"
if [ -s "$dir/p1.csv" ] && cmp -s <(grep -v '^#' "$dir/p1.csv") <(grep -v '^#' "$dir/p2.csv") &&
    [ "$(grep -v '^#' "$dir/p1.csv" | awk -F, 'NR > 1 && $23 + 0 > 0' | wc -l)" -gt 0 ]; then
    ok "a [path] table then a [torque] series runs as the other order does, over the bump"
else
    bad "a [path] table followed by a [torque] series loses the table"
fi

# on a slope: the soil carries W cos(alpha), the net pull is DP - W sin(alpha)
row=$("$tt" sinkage --load 5000 --slip 0.4 --slope 20 --csv | grep -v '^#')
if /usr/bin/python3 -c "
import csv, io, math, sys
f = {k: float(v) for k, v in next(csv.DictReader(io.StringIO(sys.argv[1]))).items()
     if k in ('W_N', 'DP_N', 'slope_deg', 'normal_load_N', 'grade_resistance_N', 'net_pull_N')}
W, DP, slope, normal = f['W_N'], f['DP_N'], f['slope_deg'], f['normal_load_N']
grade, net = f['grade_resistance_N'], f['net_pull_N']
a = math.radians(20)
sys.exit(not (slope == 20 and abs(normal - 5000 * math.cos(a)) < 1e-6 and abs(W - normal) < 1e-6 * normal
              and abs(grade - 5000 * math.sin(a)) < 1e-6 and abs(net - (DP - grade)) < 1e-6))" "$row"; then
    ok "sinkage --slope 20: the load balance carries W cos(alpha), net pull = DP - W sin(alpha)"
else
    bad "sinkage --slope 20: $row"
fi

# the gradeability against a direct quarter-car run at that slope
"$tt" gradeability --terrain "LETE sand" --stage wong-reece -o "$dir/g.csv" --plot "$dir/g.png"
line=$(grep -v '^#' "$dir/g.csv" | tail -1)
slope=$(echo "$line" | cut -d, -f5)
slip=$(echo "$line" | cut -d, -f7)
[ -s "$dir/g.png" ] && ok "gradeability --plot draws a figure" || bad "no gradeability figure"
speed_after() { # SLOPE_DEG: the speed after 10 s holding the slip of the largest pull
    cat >"$dir/climb.toml" <<TOML
[terrain]
name = "LETE sand"
[model]
stage = "wong-reece"
[vehicle]
drag_coefficient = 0
[initial]
speed = 1.0
omega = $(/usr/bin/python3 -c "print(1.0 / (0.4 * (1 - $slip)))")
[torque]
kind = "traction"
target_slip = $slip
limit = 20000
[run]
end_time = 10
[path]
slope = $1
TOML
    "$tt" simulate "$dir/climb.toml" -o "$dir/climb.csv" 2>/dev/null && grep -v '^#' "$dir/climb.csv" | tail -1 | cut -d, -f3
}
below=$(speed_after "$(/usr/bin/python3 -c "print($slope - 0.05)")")
above=$(speed_after "$(/usr/bin/python3 -c "print($slope + 0.05)")")
echo "   gradeability $slope deg at slip $slip; speed after 10 s from 1 m/s: $below m/s at -0.05 deg, $above m/s at +0.05 deg"
if /usr/bin/python3 -c "import sys; b, a = float(sys.argv[1]), float(sys.argv[2]); sys.exit(not (b > 1.0 > a))" "$below" "$above"; then
    ok "the quarter car holds its speed at the gradeability (within 0.05 deg)"
else
    bad "the quarter car at the gradeability: $below and $above m/s"
fi

# bad slopes
for args in "sinkage --load 5000 --slope 95" "sweep --sinkage 0.02 --slope 10" "simulate --slope -90"; do
    if "$tt" $args >/dev/null 2>"$dir/err"; then
        bad "'$args' accepted"
    else
        ok "'$args' refused: $(head -c 160 "$dir/err")"
    fi
done
printf '[path]\nslope = 90\n' >"$dir/steep.toml"
if "$tt" simulate "$dir/steep.toml" 2>"$dir/err" >/dev/null; then
    bad "[path] slope = 90 accepted"
elif grep -q "steep.toml:2:" "$dir/err"; then
    ok "[path] slope = 90 refused at file:line: $(head -c 160 "$dir/err")"
else
    bad "[path] slope = 90: $(cat "$dir/err")"
fi
finish "slope cli"
