#!/usr/bin/env bash
# --plot: valid PNG/SVG/PDF files, the script reads exactly the CSV the
# command wrote (every column it names exists), a missing gnuplot still gives
# the CSV and the script with exit 0, a bad extension is refused.
# Usage: plots.sh PATH/TO/terratyre
set -u
tt=$(realpath "$1")
source "$(dirname "$(realpath "$0")")/checks.sh"
data=$(dirname "$(realpath "$0")")/../data/measured

is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] && [ "$(stat -c %s "$1")" -gt 20000 ]; }
is_pdf() { [ "$(head -c 5 "$1")" = "%PDF-" ] && [ "$(stat -c %s "$1")" -gt 10000 ]; }
is_svg() { /usr/bin/python3 -c "import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); sys.exit(0 if r.tag.endswith('svg') and len(list(r.iter())) > 100 else 1)" "$1"; }

# the script's data file is the CSV, and every column it reads is in the CSV header
script_matches_csv() { # script csv
    /usr/bin/python3 - "$1" "$2" <<'PY'
import os, re, sys
script, csv = open(sys.argv[1]).read(), sys.argv[2]
m = re.search(r"^data = '(.*)'$", script, re.M)
# by absolute path, so that the script renders from any folder
assert m and os.path.isabs(m.group(1)) and m.group(1) == os.path.realpath(csv), \
    f"script reads {m.group(1) if m else None}, not {os.path.realpath(csv)}"
header = next(l for l in open(csv) if not l.startswith('#')).strip().split(',')
names = set(re.findall(r"(?:column|strcol)\('([^']+)'\)", script))
missing = names - set(header)
assert names and not missing, f"columns not in the CSV: {missing}"
PY
}

cd "$tmp"
"$tt" sweep --terrain "LETE sand" --stage front,return --sinkage 0.05 --slip 0:0.9:0.05 --plot s.png 2>err && is_png s.png &&
    script_matches_csv s.gp s.csv && ok || { bad "sweep png"; cat err; }
# the script renders from another folder (it names its data and output by absolute path)
rm -f s.png
(cd / && gnuplot "$tmp/s.gp" 2>/dev/null) && is_png s.png && ok || bad "the script renders from another folder"
# --figure-size paper: a 7 x 4.5 in PDF at 8 pt (504 x 324 pt)
"$tt" sweep --terrain "LETE sand" --sinkage 0.05 --slip 0:0.9:0.1 --figure-size paper --plot p.pdf 2>err &&
    grep -q "pdfcairo size 7in,4.5in enhanced font 'Sans,8'" p.gp && grep -aq "MediaBox \[ *0 0 504 324 *\]" p.pdf &&
    ok || { bad "paper size"; cat err; }
"$tt" sweep --sinkage 0.05 --figure-size A4 >/dev/null 2>err; [ $? -eq 2 ] && grep -q "figure-size 'A4'" err && ok ||
    bad "a bad --figure-size is refused"
# the plotted data equals what the command prints without --plot
"$tt" sweep --terrain "LETE sand" --stage front,return --sinkage 0.05 --slip 0:0.9:0.05 >plain.csv 2>/dev/null
cmp -s plain.csv s.csv && ok || bad "sweep CSV with --plot differs from the plain sweep"
"$tt" distribution --terrain "LETE sand,Dry sand" --sinkage 0.06 --slip 0,0.5 --plot d.svg 2>err && is_svg d.svg &&
    script_matches_csv d.gp d.csv && ok || { bad "distribution svg"; cat err; }
"$tt" distribution --terrain "LETE sand" --sinkage 0.05 --slip 0.2 -o prof_data.csv --profile-plot p.pdf 2>err && is_pdf p.pdf &&
    script_matches_csv p.gp prof_data.csv && ok || { bad "profile pdf"; cat err; }
"$tt" simulate --end 1 --plot q.png 2>err && is_png q.png && script_matches_csv q.gp q.csv && ok || { bad "simulate png"; cat err; }
"$tt" simulate --end 1 --plot q.pdf 2>err && is_pdf q.pdf && ok || { bad "simulate pdf"; cat err; }

# no gnuplot on PATH: CSV and script, a message, exit 0, no figure
mkdir empty
PATH="$tmp/empty" "$tt" sweep --terrain "Dry sand" --sinkage 0.05 --slip 0:0.5:0.1 --plot n.png 2>err
rc=$?
[ "$rc" -eq 0 ] && [ -s n.csv ] && [ -s n.gp ] && [ ! -e n.png ] && grep -q "gnuplot is not installed" err && ok ||
    { bad "missing gnuplot (exit $rc)"; cat err; }

# every terrain named in the key and drawn apart from the others in colour,
# dash and marker (issue 35: 23 terrains once shared 8 colours and lost 3
# names); a band has its key entry
"$tt" sweep --terrain all --load 5493.6 --slip 0:0.9:0.1 --plot all.png 2>err && is_png all.png &&
    /usr/bin/python3 - all.gp <<'PY' && ok "23 terrains: 23 titled series, each style its own" || { bad "--terrain all --plot"; cat err; }
import re, sys
text = open(sys.argv[1]).read().split("\nplot ")[-1]  # the panel with the key
series = re.findall(r"with linespoints lw 2 (lc \d+ dt \d+ pt \d+) pi -12 ps 0.7 title '([^']+)'", text)
names = [n for _, n in series]
assert len(series) == 23 and len(set(names)) == 23 and "LETE sand" in names, (len(series), names)
assert len({s for s, _ in series}) == 23, "two series share colour, dash and marker"
keys = re.search(r"set key .* maxcols (\d+) maxrows (\d+)", open(sys.argv[1]).read())
assert keys and int(keys.group(1)) * int(keys.group(2)) >= 23, "the key has fewer places than series"
PY
"$tt" fit --data "$data/single_wheel_smooth_sand.csv" --terrain-file "$data/smooth_sand_start.toml" \
    --terrain "Smooth sand hand-tuned" --tyre radius=0.058 --tyre width=0.05 --tyre lug_height=0 --stage wong-reece \
    --sinkage-limit 1 --fit kphi,c -o fitted.toml >fit.log 2>&1
"$tt" sweep --fitted fitted.toml --load 20 --slip 0:0.9:0.1 --uncertainty linear --plot band.png -o band.csv 2>err &&
    grep -q "title '95 % band'" band.gp && [ "$(grep -c "title '95 % band'" band.gp)" -eq 2 ] &&
    ok "the band has its key entry, once a panel" || { bad "band key entry"; cat err fit.log | tail -3; }
# a figure type gnuplot cannot make from the name
"$tt" sweep --plot fig.jpg 2>err
[ $? -eq 2 ] && grep -q "must end in .png, .svg or .pdf" err && ok || bad "bad extension"

finish "plots"
