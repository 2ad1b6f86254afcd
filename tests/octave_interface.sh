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
