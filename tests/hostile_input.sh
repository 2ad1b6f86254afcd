#!/usr/bin/env bash
# Hostile and careless input (issue 8): each check failed on 0.1.0.
# Usage: hostile_input.sh PATH/TO/terratyre
set -u
tt=$(realpath "$1")
source "$(dirname "$(realpath "$0")")/checks.sh"
cd "$tmp"
# a failure shows the command's stderr too
bad() { fail=$((fail + 1)); echo "FAIL: $*"; sed 's/^/    /' err 2>/dev/null | head -5; }

# expect NAME EXIT PATTERN -- command: the exit status and a pattern in stdout/stderr,
# within 20 s (a hang is a failure)
expect() {
    local name=$1 want=$2 pattern=$3
    shift 4
    timeout 20 "$@" >out 2>err
    local rc=$?
    if [ "$rc" -eq "$want" ] && grep -qE -- "$pattern" out err; then ok; else bad "$name (exit $rc, wanted $want, pattern '$pattern')"; fi
}

record() { # a minimal valid terrain record named $1
    printf '[[terrain]]\nname = "%s"\nunits = "SI"\nn = 1\nkc = 1e3\nkphi = 1e6\nc = 1e3\nphi = 30\nK = 0.02\nk0 = 0\nAu = 5e8\nc1 = 0.43\nc2 = 0.32\n' "$1"
}

## 1. memory safety and silent truncation
record x >empties.toml
python3 -c 'print("assumed = [" + ", ".join(["\"\""] * 1100) + "]")' >>empties.toml
expect "1100 empty strings in a list" 2 'empties.toml:14:.*assumed lists ""' -- "$tt" terrains --terrain-file empties.toml
for i in $(seq 1 70); do record "soil $i"; done >seventy.toml
"$tt" terrains --terrain-file seventy.toml --csv >out 2>err
[ "$(grep -c '^"soil ' out)" -eq 70 ] && ok || bad "a 70-terrain file lists 70"
expect "70 terrains swept" 0 'soil 70' -- "$tt" sweep --terrain-file seventy.toml --terrain all --sinkage 0.05 --slip 0.1
long_value="0.9$(printf '0%.0s' $(seq 1 200))x"
expect "a long --lambda value keeps its trailing garbage" 2 "trailing characters" -- "$tt" contact --sinkage 0.05 --lambda "$long_value"
deep=$(printf 'd%.0s' $(seq 1 200))
mkdir -p "$deep/$deep/$deep/$deep/$deep"
long_path="$deep/$deep/$deep/$deep/$deep/figure"
"$tt" sweep --sinkage 0.05 --slip 0,0.1 --plot "$long_path.png" >out 2>err
[ -f "$long_path.csv" ] && [ -f "$long_path.gp" ] && ok || bad "a 1000-character --plot path is used whole"
args=()
for i in $(seq 1 31); do args+=(--set K=0.02); done
expect "terrains reads arguments past the 60th" 2 "unknown option '--bogus'" -- "$tt" terrains "${args[@]}" --bogus

## 2. no code injection through names
printf '[[terrain]]\nname = "x'"'"'.system('"'"'touch PWNED'"'"').'"'"'"\nunits = "SI"\nn = 1\nkc = 1e3\nkphi = 1e6\nc = 1e3\nphi = 30\nK = 0.02\nk0 = 0\nAu = 5e8\nc1 = 0.43\nc2 = 0.32\n' >hostile.toml
record 'y`touch PWNED`@z \"q\" , ok' >>hostile.toml
record 'y`touch PWNED`@z'\'' ok' >>hostile.toml
have_gnuplot=$(command -v gnuplot >/dev/null && echo 1 || echo 0)
for name in "x'.system('touch PWNED').'" 'y`touch PWNED`@z'\'' ok'; do
    for fig in plot profile-plot; do
        rm -f PWNED
        "$tt" distribution --terrain-file hostile.toml --terrain "$name" --sinkage 0.05 --slip 0.2 --"$fig" f.png >out 2>err
        rc=$?
        if [ $rc -eq 0 ] && [ ! -e PWNED ] && { [ "$have_gnuplot" = 0 ] || [ -s f.png ]; }; then ok; else bad "distribution --$fig with a hostile name (exit $rc)"; fi
    done
    rm -f PWNED
    "$tt" sweep --terrain-file hostile.toml --terrain "$name" --sinkage 0.05 --slip 0,0.2 --plot s.png >out 2>err
    [ $? -eq 0 ] && [ ! -e PWNED ] && ok || bad "sweep --plot with a hostile name"
done
# a double quote: gnuplot cannot read RFC 4180's doubled quote back, so --plot says so up front
# (names are looked up ignoring all but letters and digits: "q" ok selects the name with a comma)
expect "--plot refuses a name with a double quote" 2 "double quote in its name" -- \
    "$tt" sweep --terrain-file hostile.toml --terrain 'y touch PWNED z q ok' --sinkage 0.05 --plot s.png
[ ! -e PWNED ] && ok || bad "no command was run"
printf '[terrain]\nunits = "SI"\nname = "car`touch PWNED`'"'"'.system('"'"'touch PWNED'"'"').'"'"'"\nn = 1\nkc = 1e3\nkphi = 1e6\nc = 1e3\nphi = 30\nK = 0.02\nk0 = 0\nAu = 5e8\nc1 = 0.43\nc2 = 0.32\n[run]\nend_time = 0.05\n' >hostile_scenario.toml
rm -f PWNED
"$tt" simulate hostile_scenario.toml --plot q.png >out 2>err
[ $? -eq 0 ] && [ ! -e PWNED ] && ok || bad "simulate --plot with a hostile terrain name"
printf '[terrain]\nunits = "SI"\nname = "a\nb"\n' >newline.toml
expect "a newline in a name is refused at load" 2 'newline.toml:3:.*unterminated string' -- "$tt" simulate newline.toml
printf '[terrain]\nunits = "SI"\nname = "a\tb"\n' >tab.toml
expect "a tab in a name is refused with file:line:column" 2 'tab.toml:3:10: control character 0x09' -- "$tt" simulate tab.toml
# a quote and a comma in a name read back as the right fields with Python's csv module
/usr/bin/python3 - "$tt" <<'PY' && ok || bad "CSV quoting of names read back by Python's csv"
import csv, subprocess, sys
name = 'y`touch PWNED`@z "q" , ok'
for cmd in (["sweep", "--sinkage", "0.05", "--slip", "0,0.2"], ["distribution", "--sinkage", "0.05", "--points", "3"],
            ["contact", "--sinkage", "0.05", "--csv"]):
    text = subprocess.run([sys.argv[1]] + cmd + ["--terrain-file", "hostile.toml", "--terrain", "y touch PWNED z q ok"],
                          check=True, capture_output=True, text=True).stdout
    rows = list(csv.DictReader(l for l in text.splitlines() if not l.startswith("#")))
    assert rows and all(r["terrain"] == name for r in rows), (cmd, rows[:1])
    assert all(None not in r for r in rows), "extra fields"
text = subprocess.run([sys.argv[1], "terrains", "--terrain-file", "hostile.toml", "--csv"], check=True,
                      capture_output=True, text=True).stdout
rows = list(csv.DictReader(l for l in text.splitlines() if not l.startswith("#")))
assert [r["name"] for r in rows][1] == 'y`touch PWNED`@z "q" , ok'
PY

## 3. no hangs; absurd work refused with its size
for c in sweep terrains contact sinkage distribution; do
    expect "$c \"\"" 2 "unknown option ''" -- "$tt" "$c" ""
done
expect "simulate --end 1e6 --dt 1e-7" 2 "1e\+13 RK4 steps .*--allow-large" -- "$tt" simulate --end 1e6 --dt 1e-7
expect "a sweep of 7 million rows" 2 "7.364e\+06 result rows .*--allow-large" -- "$tt" sweep --terrain all \
    --stage front,return,wong-reece,tread,full --load "$(seq -s, 100 100 3200)" --slip -1:1:0.001
expect "distribution samples bounded" 2 "stress samples" -- "$tt" distribution --terrain all --sinkage 0.05 \
    --slip "$(seq -s, 0 0.03 0.9)" --points 10001

## 4. no silent wrong answers
"$tt" sweep --terrain all --set K=0.5 --sinkage 0.05 --slip 0.2 >out 2>err
[ "$(grep -c 'K=0.5(override)' out)" -eq 23 ] && ok || bad "--terrain all applies --set"
expect "--terrain all validates --set" 2 "phi = 95 deg is outside" -- "$tt" sweep --terrain all --set phi=95
expect "terrains --show applies --set" 0 "K +0.02 m +0.02 m +override" -- "$tt" terrains --show "LETE sand" --set K=0.02
expect "simulate --set before --terrain" 0 "terrain: Dry sand .*K=0.02\(override\)" -- "$tt" simulate --set K=0.02 --terrain "Dry sand" --end 0.02
expect "a load balance that misses the load" 1 "not-converged|W - load = -1.16" -- "$tt" sinkage --set phi=89.999 --load 1 --slip 0.5
expect "an output interval of 1e-300" 2 "CSV rows is more than" -- "$tt" simulate --integrator adaptive --output-interval 1e-300
"$tt" simulate --output-interval 0.3 --end 1 >out 2>err
[ "$(grep -v '^#' out | tail -1 | cut -d, -f1)" = "1" ] && grep -q "end time reached at t = 1 s" out && ok || bad "a run to 1 s with rows every 0.3 s ends at 1 s"
expect "divergence is not immobilisation" 1 "state diverged .* RK4 step 0.1 s is beyond its stability limit" -- "$tt" simulate --dt 0.1 --output-interval 0.1
expect "--terrain ," 2 "names nothing" -- "$tt" sweep --terrain ,
expect "--terrain ''" 2 "names nothing" -- "$tt" distribution --terrain '' --sinkage 0.05 --profile-plot p.png
expect "--plot X.png -o X.png" 2 "three different files" -- "$tt" sweep --plot X.png -o X.png
expect "--plot X.png -o ./X.png" 2 "three different files" -- "$tt" sweep --plot X.png -o ./X.png
[ ! -e X.png ] && ok || bad "the refused plot wrote nothing"

## 5. output files
mkfifo fifo
(cat fifo >from_fifo) &
"$tt" sweep --sinkage 0.05 --slip 0,0.1 -o fifo >out 2>err
wait
[ -p fifo ] && [ "$(grep -vc '^#' from_fifo)" -eq 3 ] && ok || bad "-o onto a FIFO streams into it"
echo precious >victim
ln -s victim out.csv.partial
"$tt" sweep --sinkage 0.05 --slip 0,0.1 -o out.csv >out 2>err
[ "$(cat victim)" = precious ] && [ -f out.csv ] && ok || bad "a planted out.csv.partial link is not followed"
echo old >kept.csv
chmod 640 kept.csv
"$tt" sweep --sinkage 0.05 --slip 0,0.1 -o kept.csv >out 2>err
[ "$(stat -c %a kept.csv)" = 640 ] && grep -q "^\"LETE sand\"" kept.csv && ok || bad "an existing file's mode is kept"
echo target >linked_target.csv
ln -s linked_target.csv link.csv
"$tt" sweep --sinkage 0.05 --slip 0,0.1 -o link.csv >out 2>err
[ -L link.csv ] && grep -q "^\"LETE sand\"" linked_target.csv && ok || bad "a link to a regular file is written through"
# a signal as a user sends it (a background job of a script ignores SIGINT, so python sends it),
# 1 s into a sweep long enough (about 10 s) to be still running then
for sig in INT TERM HUP; do
    /usr/bin/python3 -c 'import signal, subprocess, sys, time
p = subprocess.Popen(sys.argv[2:]); time.sleep(1); p.send_signal(getattr(signal, "SIG" + sys.argv[1]))
sys.exit(0 if p.wait() == -getattr(signal, "SIG" + sys.argv[1]) else 1)' "$sig" \
        "$tt" sweep --terrain all --load 1000,2000,3000,4000,5493.6 --slip 0:0.9:0.001 -o interrupted.csv >out 2>err
    rc=$?
    [ $rc -eq 0 ] && [ ! -e interrupted.csv ] && [ -z "$(ls -A | grep '\.partial-')" ] && ok ||
        bad "SIG$sig ends the run and leaves no temporary"
done
(ulimit -f 4; "$tt" sweep --terrain all --sinkage 0.05 -o big.csv >out 2>err)
rc=$?
[ $rc -ne 0 ] && [ ! -e big.csv ] && [ -z "$(ls -A | grep '\.partial-')" ] && ok || bad "a file-size limit leaves no temporary (exit $rc)"
expect "terrains > /dev/full" 2 "writing to standard output failed" -- sh -c "'$tt' terrains > /dev/full"
"$tt" terrains -o list.txt >out 2>err
[ $? -eq 0 ] && [ ! -s out ] && grep -q "LETE sand" list.txt && ok || bad "terrains -o writes the list to FILE"
expect "an output path with a newline" 2 "control character" -- "$tt" sweep --sinkage 0.05 -o "$(printf 'a\nb.csv')"

## 6. smaller contract gaps
expect "a subnormal number" 2 "too small to represent" -- "$tt" contact --sinkage 1e-310
printf '\xef\xbb\xbf' >bom.toml
record "bom soil" >>bom.toml
expect "a UTF-8 BOM" 0 "bom soil" -- "$tt" terrains --terrain-file bom.toml
record "cr soil" | tr '\n' '\r' >cr.toml
expect "CR-only line ends" 2 "cr.toml:1:.*carriage return without a line feed" -- "$tt" terrains --terrain-file cr.toml
printf 't,T\n0,100\n1,1e9\n' >series.csv
printf '[torque]\nkind = "series"\nfile = "series.csv"\n' >series.toml
expect "torque-series values range-checked" 2 "series.csv:3: .*1e\+09 N m.*outside" -- "$tt" simulate series.toml
expect "an absurd tyre stiffness" 2 "stiffness = 1e-300 N/m is outside" -- "$tt" contact --sinkage 0.05 --tyre stiffness=1e-300

# a control character quoted from input reaches the terminal as \xNN, never raw
printf 'normal_stress_Pa,displacement_m,shear_stress_Pa\n1000,0.01,\033]0;title\007\033[2J\n' >esc.csv
"$tt" fit --data esc.csv --fit c >out 2>err
if [ $? -eq 2 ] && grep -qF '\x1b]0;title\x07\x1b[2J' err && ! LC_ALL=C grep -q "$(printf '[\001-\037\177]')" err; then
    ok
else
    bad "a data field's escape sequence reached stderr raw: $(od -c err | head -3)"
fi
"$tt" contact --sinkage 0.05 --tyre "$(printf 'ra\033[2Jdius=3')" >out 2>err
if [ $? -eq 2 ] && grep -qF 'ra\x1b[2Jdius' err && ! LC_ALL=C grep -q "$(printf '[\001-\037\177]')" err; then
    ok
else
    bad "an option's escape sequence reached stderr raw: $(od -c err | head -3)"
fi

finish "hostile input"
