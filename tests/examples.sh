#!/usr/bin/env bash
# Every example scenario runs to its end time and writes a complete CSV, with
# no warning (no unconverged contact evaluation, no unstable RK4 step).
set -u
tt=$1
dir=$2
source "$(dirname "$0")/checks.sh"
out=$tmp
for f in "$dir"/*.toml; do
    if "$tt" simulate "$f" -o "$out/run.csv" 2>"$out/err" && grep -q "^# status: end time reached" "$out/run.csv" &&
       ! grep -qi nan "$out/run.csv" && ! grep -q "warning" "$out/err"; then
        pass=$((pass + 1))
        echo "ok: $(basename "$f"): $(cat "$out/err")"
    else
        fail=$((fail + 1))
        echo "FAIL: $(basename "$f")"; cat "$out/err"
    fi
done
finish "examples"
