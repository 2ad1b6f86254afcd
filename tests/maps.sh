#!/usr/bin/env bash
# Builds the Python package against this build into a temporary folder and
# runs the mobility-map checks with it: class maps (tests/maps_check.py),
# parameter bands and sampled soils (tests/maps_samples_check.py), and its
# files against links, FIFOs, inputs and signals (tests/maps_files.py), and
# cells of bad elevation or soil (tests/maps_bad_cells.py), and inputs once read
# wrongly: geographic and foot DEMs, no --dem, bad heading, bands (maps_inputs.py).
# Usage: maps.sh BUILD_DIR
set -eu
build=$(cd "$1" && pwd)
src=$(cd "$(dirname "$0")/../python" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$src" && PYTHONDONTWRITEBYTECODE=1 TERRATYRE_BUILD_DIR=$build /usr/bin/python3 setup.py -q build --build-base "$tmp/b" \
    --build-lib "$tmp/lib" 2>&1 | grep -v "byte-compiling is disabled" || true)
cd "$tmp"
PYTHONDONTWRITEBYTECODE=1 PYTHONPATH=$tmp/lib /usr/bin/python3 "$(dirname "$src")/tests/maps_check.py"
PYTHONDONTWRITEBYTECODE=1 PYTHONPATH=$tmp/lib /usr/bin/python3 "$(dirname "$src")/tests/maps_samples_check.py"
PYTHONDONTWRITEBYTECODE=1 PYTHONPATH=$tmp/lib /usr/bin/python3 "$(dirname "$src")/tests/maps_files.py"
PYTHONDONTWRITEBYTECODE=1 PYTHONPATH=$tmp/lib /usr/bin/python3 "$(dirname "$src")/tests/maps_bad_cells.py"
PYTHONDONTWRITEBYTECODE=1 PYTHONPATH=$tmp/lib /usr/bin/python3 "$(dirname "$src")/tests/maps_inputs.py"
