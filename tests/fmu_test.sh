#!/usr/bin/env bash
# Unpacks an FMU, checks its exports, and drives it with the importer harness.
# Usage: fmu_test.sh HARNESS FMU TERRATYRE [valgrind]
set -eu
harness=$1
fmu=$2
tt=$3
mode=${4:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && cmake -E tar xf "$fmu")
so=$(ls "$work"/binaries/linux64/*.so)
others=$(nm -D --defined-only "$so" | awk '{print $3}' | grep -v '^fmi2' || true)
if [ -n "$others" ]; then
    echo "FAIL: $(basename "$so") exports more than fmi2*: $others"
    exit 1
fi
echo "ok: $(basename "$so") exports only fmi2* ($(nm -D --defined-only "$so" | wc -l) symbols)"
src=$(cd "$(dirname "$0")/.." && pwd)
if ! cmp -s "$work/documentation/LICENSE.txt" "$src/LICENSE" ||
   ! grep -q 'copyright="Copyright (c) [0-9]* the terratyre authors" license="MIT' "$work/modelDescription.xml"; then
    echo "FAIL: the FMU does not carry the licence (documentation/LICENSE.txt, copyright and license attributes)"
    exit 1
fi
echo "ok: the licence is in documentation/LICENSE.txt and modelDescription.xml"
extra=()
if [[ "$fmu" == *quarter_car* ]]; then
    "$tt" simulate --integrator rk4 --output-interval 0.01 -o "$work/reference.csv" 2>/dev/null
    extra+=("$work/reference.csv")
fi
if [ "$mode" = valgrind ]; then
    exec valgrind --quiet --error-exitcode=3 --leak-check=full --errors-for-leak-kinds=definite,indirect \
        "$harness" "$work" "${extra[@]}" --quick
fi
exec "$harness" "$work" "${extra[@]}"
