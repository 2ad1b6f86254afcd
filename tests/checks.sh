# What the shell tests share (source it after `set -u`): a temporary folder
# $tmp removed on exit, counted verdicts, and the closing line.
#   ok "what held"       counts a pass (printed unless CHECKS_QUIET is set)
#   bad "what failed"    counts a failure and prints it
#   finish NAME          prints "NAME: N passed, M failed"; fails when any
#                        check failed or none ran (use it as the last command)
#   expect_error NAME PATTERN ARGS...
#                        "$tt" ARGS exits non-zero with stderr matching PATTERN
pass=0
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok() {
    pass=$((pass + 1))
    [ -n "${CHECKS_QUIET:-}" ] || [ $# -eq 0 ] || echo "ok: $*"
}
bad() {
    fail=$((fail + 1))
    echo "FAIL: $*"
}
finish() {
    echo "$1: $pass passed, $fail failed"
    [ "$fail" -eq 0 ] && [ "$pass" -gt 0 ]
}
expect_error() {
    local name=$1 pattern=$2
    shift 2
    if "$tt" "$@" >"$tmp/out" 2>"$tmp/err"; then
        bad "$name: exit status 0"
    elif grep -qE -- "$pattern" "$tmp/err"; then
        ok "$name: $(head -c 200 "$tmp/err")"
    else
        bad "$name: message '$(cat "$tmp/err")' lacks /$pattern/"
    fi
}
