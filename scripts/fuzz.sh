#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each one for
# SECONDS (default 600) after replaying its corpus.  New inputs go to a
# temporary folder; a crash prints its input in base64 for fuzz/corpus/.
# Usage: bash scripts/fuzz.sh [SECONDS] [TARGET ...]
set -eu
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(config torque_series number cli_args fit_data)
bash scripts/install-deps.sh
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DTT_SANITIZE=ON \
    -DTT_FUZZ=ON -DTT_BUILD_TESTS=ON >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target $(printf 'fuzz_%s ' "${targets[@]}")
for t in "${targets[@]}"; do
    bash fuzz/run_target.sh "build-fuzz/fuzz/fuzz_$t" "$t" "$seconds" "$PWD"
done
