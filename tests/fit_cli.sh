#!/usr/bin/env bash
# terratyre fit as a user drives it: bad data files get a clear error at
# file:line and a non-zero exit, a fit that does not converge says so and
# writes no record, and the real smooth-wheel data (the example) fits to
# the repeat scatter with the slip-dependent exponent and not without it.
# Usage: fit_cli.sh TERRATYRE SOURCE_DIR
set -u
tt=$1
src=$2
source "$(dirname "$0")/checks.sh"
dir=$tmp

shear=$dir/shear.csv
{
    echo "# a shear-box test"
    echo "normal_stress_Pa,displacement_m,shear_stress_Pa"
    for s in 10000 20000 40000; do
        for j in 0.002 0.005 0.01 0.02 0.04; do
            /usr/bin/python3 -c "import math; s=$s; j=$j; print(f'{s},{j},{(1040+s*math.tan(math.radians(28)))*(1-math.exp(-j/0.025)):.6f}')"
        done
    done
} >"$shear"
fitshear=(fit --terrain "Dry sand" --fit c,phi,K)

sed '5s/,[^,]*$/,nan/' "$shear" >"$dir/nan.csv"
expect_error "NaN in a value" "nan.csv:5: shear_stress_Pa = 'nan' is not a finite number" "${fitshear[@]}" --data "$dir/nan.csv"
sed '6s/,[^,]*$/,/' "$shear" >"$dir/empty.csv"
expect_error "an empty field" "empty.csv:6: no value in column shear_stress_Pa" "${fitshear[@]}" --data "$dir/empty.csv"
sed '7s/,[^,]*$//' "$shear" >"$dir/short.csv"
expect_error "a short line" "short.csv:7: 2 fields, the header has 3" "${fitshear[@]}" --data "$dir/short.csv"
sed '2s/displacement_m/j_mm/' "$shear" >"$dir/nocol.csv"
expect_error "a missing column" "nocol.csv: no displacement column" "${fitshear[@]}" --data "$dir/nocol.csv"
expect_error "a --columns name not there" "no column 'tau' \(asked for as shear" "${fitshear[@]}" --data "$shear" --columns shear=tau
expect_error "an unknown --columns key" "--columns 'stress=tau' must be KEY=HEADER" "${fitshear[@]}" --data "$shear" --columns stress=tau
head -4 "$shear" >"$dir/few.csv"
expect_error "too few rows" "few.csv: 2 rows with 2 measured values for 3 parameters" "${fitshear[@]}" --data "$dir/few.csv"
sed '4s/,0.005,/,-0.005,/' "$shear" >"$dir/neg.csv"
expect_error "a negative displacement" "neg.csv:4: normal stress 10000 Pa and displacement -0.005 m" "${fitshear[@]}" --data "$dir/neg.csv"
expect_error "a value the law does not read" "the bekker pressure law does not read k1" fit --terrain "Dry sand" --fit c,k1 --data "$shear"
expect_error "a target the file lacks" "--targets DP: not a quantity this kind of row predicts" "${fitshear[@]}" --data "$shear" --targets DP
expect_error "no data file" "fit needs --data FILE and --fit" fit --fit c
expect_error "a missing file" "nothing.csv" "${fitshear[@]}" --data "$dir/nothing.csv"
printf 'width_m,sinkage_m,pressure_Pa\n0.1,0.01,1000\n0.1,0.02,2000\n0.1,0.015,2500\n0.1,0.03,4000\n' >"$dir/plate.csv"
expect_error "a plate curve that is not monotonic" "plate.csv:4: the plate curve is not monotonic" fit --terrain "Dry sand" --fit n,kphi --data "$dir/plate.csv"
printf 'slip,load_N,drawbar_pull_N,sinkage_m\n0.1,2000,100,0.02\n0.2,2000,200,0.03\n' >"$dir/twotargets.csv"
expect_error "two targets, no sigma" "sigma.*several targets" fit --terrain "Dry sand" --fit K --data "$dir/twotargets.csv"

# a fit stopped by its iteration limit: exit 1, the best point said, no record
if "$tt" "${fitshear[@]}" --data "$shear" --set c=5000 --starts 1 --max-iterations 1 -o "$dir/rec.toml" \
    >"$dir/out" 2>"$dir/err"; then
    bad "an unconverged fit exits 0"
elif grep -q "did not converge" "$dir/err" && grep -q "NOT CONVERGED" "$dir/out" && grep -qE "^c +[0-9]" "$dir/out" &&
    [ ! -e "$dir/rec.toml" ]; then
    ok "an unconverged fit says so, reports its best point and writes no record"
else
    bad "unconverged fit: $(cat "$dir/err")"
fi
# the exact shear data: recovered, record written and read back
if "$tt" "${fitshear[@]}" --data "$shear" --set c=3000 -o "$dir/rec.toml" --residuals "$dir/res.csv" >"$dir/out" 2>&1 &&
    "$tt" check "$dir/rec.toml" >/dev/null &&
    grep -qE "^c +1040(\.0*)? " "$dir/out" && ! grep -qi nan "$dir/res.csv"; then
    ok "exact data recovered (c = 1040 Pa), the record checks, residuals written"
else
    bad "exact shear data: $(cat "$dir/out")"
fi

# the real data, through the example
if bash "$src/examples/calibrate_smooth_sand.sh" "$dir/cal" "$(dirname "$tt")" >"$dir/cal.log" 2>&1; then
    rmse=($(grep "^RMSE of the fit" "$dir/cal.log" | sed -E 's/.*DP ([0-9.e+-]+) N  sinkage ([0-9.e+-]+) m.*/\1 \2/'))
    cv=$(grep -c "^RMSE leaving each of 9 conditions out" "$dir/cal.log")
    locked=$(grep -A14 "hand-tuned soil in today" "$dir/cal.log" | sed -nE 's/^drawbar pull DP +(-?[0-9.]+) N/\1/p')
    echo "   DP, sinkage RMSE: slip-dependent exponent ${rmse[0]} N ${rmse[1]} m; symmetric ${rmse[2]} N ${rmse[3]} m;" \
        "fixed ${rmse[4]} N ${rmse[5]} m; the hand-tuned soil's locked wheel DP $locked N (measured -38.8 N)"
    if /usr/bin/python3 -c "import sys; r=[float(v) for v in sys.argv[1:]]; sys.exit(not (r[0] < 1.5 and r[1] < 0.003 and r[3] > 3*r[1] and r[5] > 3*r[1] and -20 < r[8] < -12))" "${rmse[@]}" "$locked" &&
        [ "$cv" -eq 4 ] && [ "$(grep -c "8 of 8 starts" "$dir/cal.log")" -eq 4 ]; then
        ok "real data: the skid side's own exponent growth fits DP to the 1 N repeat scatter and the sinkage to < 3 mm; without it the sinkage misses by over three times that; the hand-tuned soil misses the locked wheel"
    else
        bad "real data fits: $(grep -E 'RMSE|starts|drawbar' "$dir/cal.log")"
    fi
    if grep -v '^#' "$dir/cal/prediction_30N.csv" | grep -qi nan || [ ! -s "$dir/cal/fit.png" ]; then
        bad "the prediction band or the figure"
    else
        ok "prediction band at 30 N without NaN, figures drawn"
    fi
else
    bad "the calibration example: $(tail -5 "$dir/cal.log")"
fi
# under slip angle: the 162 trials through their example, one record for all
# angles (docs/steering.md: today F_y 2.98 N, DP 4.75 N, sinkage 3.6 mm,
# leaving each angle out F_y 3.17 N and sinkage 5.1 mm; the issue's aim is
# 3 N, 3 N and 4 mm, left out 4.5 N and 6 mm), left out angle by angle, its
# figure, and the record predicting another wheel (5 mm lugs) with --fitted
if bash "$src/examples/calibrate_slip_angle.sh" "$dir/angle" "$(dirname "$tt")" >"$dir/angle.log" 2>&1; then
    rmse=($(grep "^RMSE of the fit" "$dir/angle.log" | sed -E 's/.*DP ([0-9.e+-]+) N  sinkage ([0-9.e+-]+) m  Fy ([0-9.e+-]+) N.*/\1 \2 \3/'))
    cv=($(grep "^RMSE leaving each of 6 slip angles out" "$dir/angle.log" | sed -E 's/.*sinkage ([0-9.e+-]+) m  Fy ([0-9.e+-]+) N.*/\1 \2/'))
    echo "   slip angles 0-75: DP ${rmse[0]} N, sinkage ${rmse[1]} m, F_y ${rmse[2]} N; leaving each angle out sinkage ${cv[0]} m, F_y ${cv[1]} N"
    if /usr/bin/python3 -c "import sys; r=[float(v) for v in sys.argv[1:]]; sys.exit(not (r[0] < 5.0 and r[1] < 0.004 and r[2] < 3.0 and r[3] < 0.006 and r[4] < 4.5))" \
        "${rmse[@]}" "${cv[@]}" && [ "$(grep -c 'left out .* deg' "$dir/angle.log")" -eq 6 ] && [ -s "$dir/angle/slip_angle_validation.png" ] &&
        [ "$(grep -vc '^angle' "$dir/angle/slip_angle_model.csv")" -gt 200 ]; then
        ok "measured wheel under slip angle: one record for 0-75 deg within 3 N of F_y and 4 mm of sinkage, each angle left out within 4.5 N and 6 mm, figure drawn"
    else
        bad "slip-angle fit: $(grep -E 'RMSE|left out' "$dir/angle.log")"
    fi
    if "$tt" sinkage --fitted "$dir/angle/fitted_slip_angle.toml" --tyre lug_height=0.005 --tread on --load 20 --slip 0.2 \
        --slip-angle 30 --csv >"$dir/lugged.csv" 2>"$dir/lugged.err" && grep -q '^"Smooth sand fitted, slip angle",wong-reece,20,0.2,ok' "$dir/lugged.csv"; then
        ok "the record predicts a lugged wheel with --fitted and a tyre override"
    else
        bad "lugged prediction: $(cat "$dir/lugged.err" "$dir/lugged.csv" | tail -3)"
    fi
else
    bad "the slip-angle example: $(tail -5 "$dir/angle.log")"
fi
# repeated conditions read in any order group alike: the sigma from their
# scatter is numpy's pooled standard deviation, over 3000 rows of 1000
# conditions interleaved (the reader's groups are a hash table now)
/usr/bin/python3 -c "
import math
rows = []
for i in range(3000):
    c = i % 1000                                    # each condition thrice, 1000 rows apart
    s, j = 1000.0 + 10.0 * c, 0.001 + 0.00001 * c
    tau = (1300 + s * math.tan(math.radians(31))) * (1 - math.exp(-j / 0.012)) * (1 + 0.02 * math.sin(7.0 * i))
    rows.append(f'{s},{j},{tau},c{c}')
open('$dir/repeats.csv', 'w').write('normal_stress_Pa,displacement_m,shear_stress_Pa,condition\n' + '\n'.join(rows) + '\n')
"
"$tt" fit --data "$dir/repeats.csv" --fit c,phi,K -o "$dir/repeats.toml" >"$dir/repeats.log" 2>&1
if /usr/bin/python3 -c "
import re, sys
import numpy as np
data = np.genfromtxt('$dir/repeats.csv', delimiter=',', names=True, dtype=None, encoding='utf-8')
groups = {}
for tau, c in zip(data['shear_stress_Pa'], data['condition']):
    groups.setdefault(c, []).append(tau)
ss = sum(((np.array(v) - np.mean(v)) ** 2).sum() for v in groups.values())
want = np.sqrt(ss / sum(len(v) - 1 for v in groups.values()))
m = re.search(r'the scatter of repeats, ([0-9.e+-]+) \((\d+) repeated conditions\)', open('$dir/repeats.log').read())
sys.exit(0 if m and int(m.group(2)) == 1000 and abs(float(m.group(1)) - want) <= 5e-4 * want else 1)
"; then
    ok "1000 interleaved conditions: 1000 repeated groups, the pooled scatter as numpy's"
else
    bad "interleaved conditions: $(grep -i scatter "$dir/repeats.log")"
fi
# the work bounds count the work: a cross-validation over shear rows (one
# fit per left-out condition) and a sampled band (one load balance a draw)
awk -F, -v OFS=, 'NR == 1 { print; next } { for (k = 0; k < 10; ++k) print $1 + k * 1e4, $2, $3, $4 "_" k }' \
    "$dir/repeats.csv" >"$dir/many.csv"
expect_error "cross-validation over 10000 conditions of 30000 shear rows" \
    "predictions \(30000 rows x 1\.001e\+04 fits x 3 values \+ 1\) is more than the 100000000" \
    fit --data "$dir/many.csv" --fit c,phi,K --cross-validate -o "$dir/cv.toml"
expect_error "a sampled band of a million draws" "9\.1e\+07 load balances \(91 rows x 1e\+06 each\)" \
    sweep --terrain-file "$dir/repeats.toml" --terrain repeats --uncertainty samples=1000000 -o "$dir/band.csv"
# under a slip angle: a column in radians by mistake is warned of, 90 deg or
# more is refused at its line, F_y asked of a file without it is refused
angled=$dir/angled.csv
printf 'slip_angle_deg,slip,load_N,Fx_N,Fy_N,sinkage_m\n0.5,0.2,20,-1,-5,0.03\n0.3,0.4,20,0,-4,0.03\n1.2,0.1,20,-2,-6,0.03\n0.9,0.3,21,-1,-5,0.031\n' >"$angled"
wheelrows=(fit --terrain "LETE sand" --tyre radius=0.058 --tyre width=0.05 --tyre lug_height=0 --stage wong-reece
           --sigma DP=1,Fy=1,sinkage=0.001 --fit kphi,c)
"$tt" "${wheelrows[@]}" --data "$angled" >"$dir/rad.out" 2>"$dir/rad.err" || true
grep -q "every slip_angle_deg is below 1.6 (largest 1.2): the column is read in degrees" "$dir/rad.err" &&
    ok "a slip-angle column in radians is warned of" || bad "radians: $(cat "$dir/rad.err" | head -3)"
sed '3s/^0.3,/95,/' "$angled" >"$dir/ninety.csv"
expect_error "a slip angle of 95 deg" "ninety.csv:3: slip_angle_deg = 95 deg is outside \[-89.9, 89.9\] deg" \
    "${wheelrows[@]}" --data "$dir/ninety.csv"
cut -d, -f1-4,6 "$angled" >"$dir/nofy.csv"
expect_error "F_y asked of a file without it" "nofy.csv: --targets Fy: no such column in the file" \
    "${wheelrows[@]}" --data "$dir/nofy.csv" --targets Fy,DP
expect_error "an unknown cross-validation" "--cross-validate-by 'angle': leave out by condition or slip_angle" \
    "${wheelrows[@]}" --data "$angled" --cross-validate-by angle
finish fit_cli
