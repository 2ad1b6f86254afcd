#!/usr/bin/env bash
# Builds an FMU's binary from its own sources/ alone (the CMakeLists.txt
# there, nothing from this tree), puts it in place of the packaged one and
# drives it with the harness, which compares every result with the library
# to 1e-12 (the quarter car with a simulate run): the source-built binary
# answers as the packaged one does.
# Usage: fmu_from_sources.sh HARNESS FMU TERRATYRE
set -eu
harness=$1
fmu=$2
tt=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/fmu"
(cd "$work/fmu" && cmake -E tar xf "$fmu")
id=$(basename "$fmu" .fmu)
count=$(grep -c '<File name=' "$work/fmu/modelDescription.xml")
listed=$(sed -n 's/.*<File name="\([^"]*\)".*/\1/p' "$work/fmu/modelDescription.xml" | sort)
present=$(cd "$work/fmu/sources" && find . -name "*.c" | sed "s|^\./||" | sort)
[ "$listed" = "$present" ] || { echo "FAIL: <SourceFiles> and sources/*.c differ"; exit 1; }
echo "ok: <SourceFiles> lists the $count C files of sources/"
cmake -S "$work/fmu/sources" -B "$work/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" -j"$(nproc)" >/dev/null
cp "$work/build/$id.so" "$work/fmu/binaries/linux64/$id.so"
echo "ok: built $id.so from sources/ alone"
bash "$(dirname "$0")/symbol_floor.sh" "$work/build/$id.so"
# strict ISO C, as an importer's own compile line would be: no M_PI, no
# strdup, no warning; and FMI2_FUNCTION_PREFIX for linking a source FMU in
files=$(sed -n 's/.*<File name="\([^"]*\)".*/\1/p' "$work/fmu/modelDescription.xml" | sed "s|^|$work/fmu/sources/|")
# shellcheck disable=SC2086
cc -std=c99 -pedantic -Wall -Werror -O2 -fPIC -shared -I"$work/fmu/sources" -o "$work/c99.so" $files -lm
echo "ok: sources/ build with cc -std=c99 -pedantic -Wall -Werror"
# shellcheck disable=SC2086
cc -std=c11 -O2 -c -DFMI2_FUNCTION_PREFIX=tt_ -I"$work/fmu/sources" -o "$work/prefixed.o" "$work/fmu/sources/fmu_instance.c"
if nm "$work/prefixed.o" | grep -q ' T tt_fmi2Instantiate$' && ! nm "$work/prefixed.o" | grep -q ' T fmi2Instantiate$'; then
    echo "ok: FMI2_FUNCTION_PREFIX=tt_ names the functions tt_fmi2..."
else
    echo "FAIL: FMI2_FUNCTION_PREFIX does not prefix the functions"; exit 1
fi
extra=()
if [[ "$id" == *quarter_car* ]]; then
    "$tt" simulate --integrator rk4 --output-interval 0.01 -o "$work/reference.csv" 2>/dev/null
    extra+=("$work/reference.csv")
fi
"$harness" "$work/fmu" "${extra[@]}" --quick
