"""The layout stays easy to read: no function in src/ or python/ of 80 lines or more
(signature to closing brace), no C file there over 500 lines, and none in the
core's layer folders (src/core/*/) over 400.

Usage: code_shape.py SOURCE_DIR
"""
import os
import sys


def functions(path):
    lines = open(path).read().split("\n")
    for i, line in enumerate(lines):
        if line != "{":
            continue
        start = i
        while start > 0 and lines[start - 1].strip() and not lines[start - 1].rstrip().endswith((";", "}", "*/")) \
                and not lines[start - 1].startswith("#"):
            start -= 1
        end = i
        while end < len(lines) and lines[end] != "}" and not lines[end].startswith("};"):
            end += 1
        if lines[end] == "}":
            yield end - start + 1, start + 1, lines[start].strip()


def main():
    src = sys.argv[1]
    failed = passed = 0
    walks = [w for top in ("src", "python") for w in os.walk(os.path.join(src, top))]
    for root, _, files in walks:
        for name in sorted(files):
            path = os.path.join(root, name)
            if not name.endswith(".c"):
                continue
            count = open(path).read().count("\n")
            limit = 400 if os.path.relpath(root, src).startswith("src/core/") else 500
            if count > limit:
                print(f"FAIL {os.path.relpath(path, src)}: {count} lines (at most {limit} here)")
                failed += 1
            else:
                passed += 1
            for size, line, head in functions(path):
                if size >= 80:
                    print(f"FAIL {os.path.relpath(path, src)}:{line}: {head[:60]} is {size} lines (under 80)")
                    failed += 1
                else:
                    passed += 1
    print(f"code shape: {passed} passed, {failed} failed")
    return 1 if failed or passed < 100 else 0


if __name__ == "__main__":
    sys.exit(main())
