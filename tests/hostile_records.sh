#!/usr/bin/env bash
# Hostile strings (quotes, backslashes, newlines, tabs, escape sequences,
# DEL, TOML and comment syntax, UTF-8, the longest name a record holds, a
# 250-character file name twice) in every field a fit writes into its record:
# the record's name, the data file's name in fitted_source, the date.
# Every record the fit writes reads back (check, and a sweep over it), and
# no raw control character reaches stdout or stderr; a date or name that
# a record cannot hold is refused by name.  Usage: hostile_records.sh TERRATYRE SOURCE_DIR
set -u
tt=$(realpath "$1")
src=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/checks.sh"
cd "$tmp"
cp "$src/data/measured/smooth_sand_start.toml" start.toml
wheel=(--terrain-file start.toml --terrain "Smooth sand hand-tuned" --tyre radius=0.058 --tyre width=0.05
       --tyre lug_height=0 --stage wong-reece --sinkage-limit 1 --columns DP_std= --fit kphi --starts 1)
raw() { LC_ALL=C grep -q "$(printf '[\001-\010\013-\037\177]')" "$@"; } # a control character other than \t, \n
strings=('a"b' 'a\b' "$(printf 'a\nb')" "$(printf 'a\tb')" "$(printf 'a\033[2Jb')" "$(printf 'a\177b')"
         ']] [[terrain]]' '# not a comment' "l'apostrophe" 'sable étalé' "$(head -c 63 /dev/zero | tr '\0' n)")
long=$(head -c 250 /dev/zero | tr '\0' f) # two of these overflow fitted_source, which is then shortened
for s in "${strings[@]}" "$long"; do
    shown=$(printf '%q' "$s" | head -c 40)
    cp "$src/data/measured/single_wheel_smooth_sand.csv" "$s.csv"
    name=(--name "$s")
    second=()
    [ "$s" = "$long" ] && name=() && cp "$s.csv" "g${s:1}.csv" && second=(--data "g${s:1}.csv")
    "$tt" fit --data "$s.csv" "${second[@]}" "${wheel[@]}" "${name[@]}" -o rec.toml >out 2>err
    rc=$?
    if [ $rc -eq 0 ] && "$tt" check rec.toml >chk 2>&1 && "$tt" sweep --terrain-file rec.toml --terrain all \
        --tyre radius=0.058 --tyre width=0.05 --tyre lug_height=0 --stage wong-reece --sinkage-limit 1 --load 20 \
        -o sweep.csv 2>>err && [ "$(grep -vc '^#' sweep.csv)" -eq 92 ] && ! raw out err chk sweep.csv; then
        ok "$shown: the record reads back, nothing raw on the terminal"
    else
        bad "$shown: fit exit $rc; $(head -c 300 err; head -c 300 chk)"
    fi
    rm -f "$s.csv" "g${s:1}.csv"
done
"$tt" fit --data "$src/data/measured/single_wheel_smooth_sand.csv" "${wheel[@]}" --name "$(head -c 64 /dev/zero | tr '\0' n)" \
    -o long.toml >out 2>err
[ $? -eq 2 ] && grep -q -- "--name 'nnn.*' is 64 characters: a terrain's name has 1 to 63" err && [ ! -e long.toml ] &&
    ok "a name longer than a record holds is refused" || bad "a 64-character name: $(cat err)"
for d in '2024-01-"x' "$(printf '2024\n01-01')" '2024-13-01' '2024-1-011' '2024-01-01x'; do
    "$tt" fit --data "$src/data/measured/single_wheel_smooth_sand.csv" "${wheel[@]}" --date "$d" -o date.toml >out 2>err
    if [ $? -eq 2 ] && grep -q -- "must be a date YYYY-MM-DD" err && ! raw err && [ ! -e date.toml ]; then
        ok "--date $(printf '%q' "$d") is refused"
    else
        bad "--date $(printf '%q' "$d"): $(cat err)"
    fi
done
finish "hostile records"
