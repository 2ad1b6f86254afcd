#!/usr/bin/env bash
# Runs one fuzz target: first replays every file of its corpus (the seeds and
# every input that once crashed), then fuzzes for SECONDS in a temporary
# folder (new inputs and any crash go there, never into the repository).
# Usage: run_target.sh BINARY NAME SECONDS SOURCE_DIR
set -eu
bin=$1 name=$2 seconds=$3 src=$4
corpus="$src/fuzz/corpus/$name"
seeds=("$corpus")
case "$name" in
    config) seeds+=("$src/data" "$src/examples") ;;
    torque_series) seeds+=("$src/examples") ;;
    fit_data) seeds+=("$src/data/measured") ;;
esac
dict=()
[ -f "$src/fuzz/$name.dict" ] && dict=(-dict="$src/fuzz/$name.dict")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
mapfile -t files < <(find "${seeds[@]}" -maxdepth 1 -type f | sort)
echo "fuzz $name: replaying ${#files[@]} corpus files"
"$bin" -timeout=1 -rss_limit_mb=2048 "${dict[@]}" "${files[@]}" >"$work/replay.log" 2>&1 ||
    { tail -40 "$work/replay.log"; echo "fuzz $name: a corpus file fails"; exit 1; }
mkdir "$work/new"
echo "fuzz $name: fuzzing for $seconds s"
if ! "$bin" -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 -close_fd_mask=3 \
        -artifact_prefix="$work/" -print_final_stats=1 "${dict[@]}" \
        "$work/new" "${seeds[@]}" >"$work/fuzz.log" 2>&1; then
    tail -60 "$work/fuzz.log"
    for f in "$work"/crash-* "$work"/timeout-* "$work"/leak-* "$work"/oom-*; do
        [ -f "$f" ] || continue
        echo "fuzz $name: failing input $(basename "$f") (base64; add it to fuzz/corpus/$name/):"
        base64 -w 76 "$f"
    done
    exit 1
fi
grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' "$work/fuzz.log" | sed "s/^/fuzz $name: /"
