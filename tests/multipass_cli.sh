#!/usr/bin/env bash
# terratyre multipass as a user drives it: the first pass is the virgin
# load balance to 1e-12, the extra sinkage and the motion resistance fall
# pass by pass and converge, the train is compared with one wheel at the
# whole load, and bad input is refused.  Usage: multipass_cli.sh TERRATYRE
set -u
tt=$1
source "$(dirname "$0")/checks.sh"
dir=$tmp
py() { /usr/bin/python3 -c "$@"; }

"$tt" multipass --terrain "LETE sand" --stage wong-reece --exit none --passes 12 --compare -o "$dir/m.csv" --plot "$dir/m.png"
"$tt" sinkage --terrain "LETE sand" --stage wong-reece --exit none --load 5493.6 --slip 0.2 --csv -o "$dir/s.csv"
if py "
import csv, sys
rows = [r for r in csv.DictReader(l for l in open('$dir/m.csv') if not l.startswith('#'))]
virgin = [r for r in csv.DictReader(l for l in open('$dir/s.csv') if not l.startswith('#'))][0]
first = rows[0]
same = all(abs(float(first[k]) - float(virgin[v])) <= 1e-12 * max(1.0, abs(float(virgin[v])))
           for k, v in (('hub_sinkage_m', 'z0_m'), ('W_N', 'W_N'), ('DP_N', 'DP_N'), ('compaction_N', 'compaction_N')))
sys.exit(not same)"; then
    ok "pass 1 is the virgin load balance to 1e-12"
else
    bad "pass 1 differs from terratyre sinkage"
fi
if py "
import csv, sys
rows = [r for r in csv.DictReader(l for l in open('$dir/m.csv') if not l.startswith('#')) if r['wheel'] == 'train']
extra = [float(r['extra_sinkage_m']) for r in rows]
comp = [float(r['compaction_N']) for r in rows]
falling = all(b <= a for a, b in zip(extra[1:], extra[2:])) and extra[-1] < 1e-3 * extra[1]
print('   extra sinkage by pass [mm]:', ', '.join(f'{1e3 * e:.4g}' for e in extra[:6]), '... last', f'{1e3 * extra[-1]:.2g}')
print('   motion resistance by pass [N]:', ', '.join(f'{c:.1f}' for c in comp[:6]), '... last', f'{comp[-1]:.1f}')
sys.exit(not (falling and abs(comp[-1] - comp[-2]) < 1e-3 * abs(comp[-1])))"; then
    ok "the extra sinkage falls pass by pass and converges; so does the motion resistance"
else
    bad "multipass convergence"
fi
if grep -q '^"LETE sand",wong-reece,single,1,65923.2,' "$dir/m.csv" && [ -s "$dir/m.png" ]; then
    ok "--compare adds one wheel carrying the whole 12 x 5493.6 N; the figure is drawn"
else
    bad "--compare row or figure"
fi
# a quarter car in the rut a wheel left: it settles at the second pass's depth
line=$("$tt" multipass --terrain "LETE sand" --stage wong-reece --exit none --passes 2 --slip 0 | grep -v '^#' | tail -2)
zu=$(echo "$line" | head -1 | cut -d, -f10)
pu=$(echo "$line" | head -1 | cut -d, -f11)
second=$(echo "$line" | tail -1 | cut -d, -f7)
printf '[model]\nstage = "wong-reece"\nexit = "none"\n[run]\nmode = "vertical"\nend_time = 40\n[path]\nrut = [%s, %s]\n' \
    "$zu" "$pu" >"$dir/rut.toml"
"$tt" simulate "$dir/rut.toml" -o "$dir/rut.csv" 2>/dev/null
settled=$(grep -v '^#' "$dir/rut.csv" | tail -1 | cut -d, -f6)
if py "import sys; a, b = float(sys.argv[1]), float(sys.argv[2]); sys.exit(not abs(a - b) < 1e-8 * b)" "$settled" "$second"; then
    ok "a quarter car on [path] rut = [$zu, $pu] settles at the second pass's depth ($settled m, multipass $second m)"
else
    bad "the quarter car in a rut settles at $settled m, the second pass at $second m"
fi
for args in "multipass --passes 0" "multipass --passes 2.5" "contact --sinkage 0.02 --rut 0.03" \
    "contact --sinkage 0.02 --rut -1,5" "sinkage --load 5000 --rut 0.03,nan"; do
    if "$tt" $args >/dev/null 2>"$dir/err"; then
        bad "'$args' accepted"
    else
        ok "'$args' refused: $(head -c 140 "$dir/err")"
    fi
done
printf '[[terrain]]\nname = "no return"\nunits = "SI"\nn = 1\nkc = 0\nkphi = 1e6\nc = 0\nphi = 30\nK = 0.01\nc1 = 0.4\nc2 = 0.3\n' >"$dir/t.toml"
if "$tt" multipass --terrain-file "$dir/t.toml" --terrain "no return" --stage wong-reece --exit none 2>"$dir/err" >/dev/null; then
    bad "multipass without k0, Au accepted"
elif grep -q "give k0 and Au" "$dir/err"; then
    ok "multipass without k0 and Au refused, naming them"
else
    bad "multipass without k0/Au: $(cat "$dir/err")"
fi
finish "multipass cli"
