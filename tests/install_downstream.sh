#!/usr/bin/env bash
# The installed package as a downstream project uses it: `cmake --install`
# into a temporary prefix, the tree moved elsewhere (the .pc must follow),
# then a plain Makefile project built with pkg-config, shared and static,
# and run.  Also checks the files the install promises.
# Usage: install_downstream.sh BUILD_DIR SOURCE_DIR
set -eu
build=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/first" >/dev/null
mv "$tmp/first" "$tmp/moved" # relocated after install
pc=$(find "$tmp/moved" -name terratyre.pc)
libdir=$(dirname "$(dirname "$pc")")
for f in share/doc/terratyre/LICENSE share/doc/terratyre/README.md share/doc/terratyre/docs/performance.md \
    share/doc/terratyre/examples/library_example.c share/terratyre/terrains.toml; do
    [ -f "$tmp/moved/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
mkdir "$tmp/app"
cp "$src/examples/library_example.c" "$tmp/app/app.c"
cat >"$tmp/app/Makefile" <<'MK'
CFLAGS += -std=c11 -Wall -Wextra -Werror $(shell pkg-config --cflags terratyre)
app: app.c
	$(CC) $(CFLAGS) -o $@ app.c $(shell pkg-config --libs terratyre)
app_static: app.c
	$(CC) $(CFLAGS) -o $@ app.c $(shell pkg-config --static --libs-only-L terratyre) -Wl,-Bstatic -lterratyre -Wl,-Bdynamic $(shell pkg-config --static --libs-only-l terratyre | sed 's/-lterratyre//')
MK
export PKG_CONFIG_PATH="$(dirname "$pc")"
case "$(pkg-config --variable=prefix terratyre)" in
"$tmp/moved"/* | "$tmp/moved") ;;
*) [ "$(cd "$(pkg-config --variable=prefix terratyre)" && pwd)" = "$(cd "$tmp/moved" && pwd)" ] ||
    { echo "FAIL: the .pc prefix $(pkg-config --variable=prefix terratyre) is not the moved tree"; exit 1; } ;;
esac
make -s -C "$tmp/app" app app_static
LD_LIBRARY_PATH="$libdir" "$tmp/app/app" >"$tmp/shared.txt"
"$tmp/app/app_static" >"$tmp/static.txt"
cmp -s "$tmp/shared.txt" "$tmp/static.txt" || { echo "FAIL: shared and static builds differ"; exit 1; }
grep -q . "$tmp/shared.txt" || { echo "FAIL: the downstream program printed nothing"; exit 1; }
echo "install: relocated prefix found by pkg-config; downstream shared and static builds agree"
