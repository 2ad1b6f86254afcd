#!/usr/bin/env bash
# The MATLAB/Octave interface under Debian's octave-cli: reference values
# from the Python package built against the same library (into a
# temporary folder), then tests/octave/test_terratyre.m, which asserts.
# Usage: octave_interface.sh BUILD_DIR TERRATYRE_CLI
set -eu
build=$(cd "$1" && pwd)
cli=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$src/python" && PYTHONDONTWRITEBYTECODE=1 TERRATYRE_BUILD_DIR=$build /usr/bin/python3 setup.py -q build \
    --build-base "$tmp/b" --build-lib "$tmp/lib" 2>&1 | grep -v "byte-compiling is disabled" || true)
PYTHONDONTWRITEBYTECODE=1 PYTHONPATH=$tmp/lib /usr/bin/python3 "$here/octave/reference.py" "$tmp"
cd "$tmp"
TT_MATLAB=$build/matlab TT_CLI=$cli TT_REF=$tmp TT_TMP=$tmp TT_SOURCE=$src \
    octave-cli --no-gui --norc --no-window-system "$here/octave/test_terratyre.m"
# the report's figures, headless, as the example is run
TT_MATLAB=$build/matlab octave-cli --no-gui --norc --no-window-system \
    --eval "addpath(getenv('TT_MATLAB')); addpath('$src/examples/matlab'); report_figures('$tmp/figures')" >"$tmp/figures.log" 2>&1 ||
    { cat "$tmp/figures.log"; exit 1; }
for png in report_figures_2_3.png report_figure_13.png; do
    [ "$(stat -c %s "$tmp/figures/$png" 2>/dev/null || echo 0)" -gt 5000 ] || { echo "FAIL: $png not drawn"; exit 1; }
done
echo "ok: examples/matlab/report_figures.m drew its two figures"
# Leaks of the gateway's own allocations (and of the library's, linked in):
# the gateway built again under AddressSanitizer, every kind of call and
# error run, then "clear mex"; LeakSanitizer's stacks must not pass through
# the MEX file, named or (once unloaded) unknown; Octave's own leaks at
# exit are all in its named libraries.  valgrind cannot run
# Octave 7 here: libhwy executes rdtscp, which valgrind 3.19 does not know.
mkdir -p "$tmp/asan"
cp -r "$src/matlab/+terratyre" "$tmp/asan/"
(cd "$tmp/asan" && CFLAGS="-fsanitize=address -fno-omit-frame-pointer -g" LDFLAGS="-fsanitize=address" \
    mkoctfile --mex -std=c11 -I"$src/include" -I"$build/include" -o terratyre_mex.mex "$src"/matlab/mex/*.c \
    "$build/libterratyre.a" -lm)
LD_PRELOAD=$(gcc -print-file-name=libasan.so) ASAN_OPTIONS=detect_leaks=1:fast_unwind_on_malloc=0 \
    TT_MATLAB=$tmp/asan octave-cli --no-gui --norc --no-window-system "$here/octave/leak_check.m" >"$tmp/asan.log" 2>&1 || true
grep -q "leak check run done" "$tmp/asan.log" || { tail -20 "$tmp/asan.log"; echo "FAIL: the leak check did not run"; exit 1; }
if grep -qE "terratyre_mex.mex|<unknown module>" "$tmp/asan.log"; then
    grep -B4 -A20 -E "terratyre_mex.mex|<unknown module>" "$tmp/asan.log" | head -60
    echo "FAIL: LeakSanitizer found leaks through the gateway"
    exit 1
fi
echo "ok: no leak through the gateway ($(grep -c 'leak of' "$tmp/asan.log") of Octave's own at exit)"
