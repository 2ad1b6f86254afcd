#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: install what is needed, build,
# and run the main job: the report's quarter-car scenario (built in: LETE
# sand, its Figure 17 vehicle, constant torque, 10 s) to out/simulate.csv
# with a summary, and a slip sweep of its tyre under the quarter-car load
# (5493.6 N) with the full model to out/sweep.csv.
set -eu
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTT_BUILD_TESTS=ON >/dev/null
cmake --build build -j"$(nproc)"
# the Python package into Debian's python3 (offline, against the library just built)
/usr/bin/python3 -m pip install -q --no-build-isolation --no-deps --break-system-packages --force-reinstall ./python
mkdir -p out
build/terratyre simulate -o out/simulate.csv
echo "wrote out/simulate.csv (the report's scenario, one row per 10 ms)"
build/terratyre sweep --terrain "LETE sand" -o out/sweep.csv
echo "wrote out/sweep.csv ($(grep -vc '^#' out/sweep.csv) lines: header + one row per slip)"
echo "first rows:"
grep -v '^#' out/sweep.csv | head -4 | cut -d, -f1-10
echo "try: build/terratyre --help, or: /usr/bin/python3 -c 'import terratyre; help(terratyre)'"
if [ -f build/matlab/terratyre_mex.mex ]; then
    echo "MATLAB/Octave: addpath('$(pwd)/build/matlab'), then help terratyre.contact (octave-cli here)"
fi
