#!/usr/bin/env bash
# The generated man page and bash completion hold every command and the
# options its --help lists; the completion completes as a shell would.
# Usage: cli_docs.sh TERRATYRE DOCS_DIR
set -u
tt=$1
docs=$2
source "$(dirname "$0")/checks.sh"
for c in terrains contact sinkage sweep distribution simulate check; do
    grep -q "^\.SS terratyre $c$" "$docs/terratyre.1" && ok || bad "man page section for $c"
    for opt in $("$tt" "$c" --help | sed -n 's/^  \(--[a-z-]*\).*/\1/p'); do
        grep -q -- "$opt" "$docs/terratyre.1" || { bad "man page lacks $c $opt"; continue; }
        grep -qE "^    $c\) .*[\" ]$opt " "$docs/terratyre.bash" || { bad "bash completion lacks $c $opt"; continue; }
        ok
    done
done
complete_words() { # the words bash offers after the given command line
    bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _terratyre; echo "${COMPREPLY[*]}"' \
        _ "$docs/terratyre.bash" "$@"
}
[ "$(complete_words terratyre con)" = contact ] && ok || bad "completes a command"
[ "$(complete_words terratyre contact --sk)" = "--skid" ] && [ "$(complete_words terratyre contact --slip-a)" = "--slip-angle" ] && ok || bad "completes an option"
[ "$(complete_words terratyre simulate --integ)" = "--integrator" ] && ok || bad "completes a simulate option"
grep -q "^#compdef terratyre" "$docs/_terratyre" && grep -q "contact) compadd" "$docs/_terratyre" && ok ||
    bad "zsh completion"
[ "$("$tt" sweep --version)" = "$("$tt" --version)" ] && ok || bad "COMMAND --version"
"$tt" simulate --end 0.2 --quiet -o "$tmp/run.csv" 2>"$tmp/err" >"$tmp/out"
[ ! -s "$tmp/err" ] && [ ! -s "$tmp/out" ] && grep -q "^# status: end time" "$tmp/run.csv" && ok ||
    bad "--quiet leaves stderr empty"
"$tt" -q >"$tmp/out" 2>&1
[ $? -eq 2 ] && ok || bad "-q alone is a usage error"
finish "cli docs"
