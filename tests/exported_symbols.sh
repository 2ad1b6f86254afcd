#!/usr/bin/env bash
# libterratyre.so exports only functions its public headers declare with TT_API.
# Usage: exported_symbols.sh LIBTERRATYRE.so INCLUDE_DIR GENERATED_INCLUDE_DIR
set -u
lib=$1
shift
pass=0
fail=0
mapfile -t symbols < <(nm -D --defined-only "$lib" | awk '$2 ~ /^[TDBRVW]$/ {print $3}' | sort -u)
for s in "${symbols[@]}"; do
    if grep -rqE "^TT_API .*[ *]$s\(" "$@"; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1))
        echo "FAIL: $s is exported but not declared TT_API in a public header"
    fi
done
[ ${#symbols[@]} -ge 60 ] || { echo "FAIL: only ${#symbols[@]} symbols exported"; fail=$((fail + 1)); }
echo "exported symbols: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
