#!/usr/bin/env bash
# The whole test suite: a gcc Release build, then a clang build under
# AddressSanitizer + UndefinedBehaviorSanitizer, each running every test,
# then every fuzz target: its corpus replayed and 30 s of fuzzing each
# (scripts/fuzz.sh runs them longer).
set -eu
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc)

echo "== gcc, Release"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=gcc -DTT_BUILD_TESTS=ON >/dev/null
cmake --build build -j"$jobs"
(cd build && ctest --output-on-failure -j"$jobs")

echo "== clang, ASan + UBSan"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DTT_SANITIZE=ON -DTT_BUILD_TESTS=ON >/dev/null
cmake --build build-sanitize -j"$jobs"
(cd build-sanitize && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j"$jobs")

echo "== clang, libFuzzer targets under ASan + UBSan"
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DTT_SANITIZE=ON \
    -DTT_FUZZ=ON -DTT_FUZZ_SECONDS=30 -DTT_BUILD_TESTS=ON >/dev/null
cmake --build build-fuzz -j"$jobs" --target fuzz_config fuzz_torque_series fuzz_number fuzz_cli_args fuzz_fit_data
(cd build-fuzz && ctest -R '^fuzz_' --output-on-failure -j"$jobs")

# the closing line (set -e: reached only when everything passed), pytest's count included
entries() { grep -c '^[0-9]*/[0-9]* Testing:' "$1/Testing/Temporary/LastTest.log"; }
pytest_line=$(grep -ohE "[0-9]+ passed[^=]* in [0-9.]+s" build/Testing/Temporary/LastTest.log | tail -1)
echo "== all passed: gcc $(entries build) ctest entries, clang ASan+UBSan $(entries build-sanitize), \
fuzzers $(entries build-fuzz); pytest in the gcc build: ${pytest_line:-not run}"
