"""Dependencies point down, and no two files depend on each other.

Every C file of src/ and python/ belongs to a layer (docs/architecture.md):

    base < numerics < soil < contact < {studies, vehicle, fit} < catalogue
         < io < {cli, fmu} < python

A file may use its own folder and the layers below it; never a layer above
it, nor a sibling on its own level (studies does not use vehicle; the CLI
does not use the FMU).  "Use" is either of

- an include: `#include "x.h"` resolved as the compiler resolves it; a
  public header include/terratyre/X.h counts as the layer that owns it;
- a call or data reference: a symbol one object file uses and another
  defines (nm over the objects the build made).

On top, the graph of file-to-file uses (a header and its .c are one unit)
has no cycle anywhere.  The Python extension's C files are compiled here
with the system compiler to read their symbols.

Usage: layers.py SOURCE_DIR BUILD_DIR OBJECT.o ...
"""
import os
import re
import subprocess
import sys
import sysconfig
import tempfile

ORDER = [("base",), ("numerics",), ("soil",), ("contact",), ("studies", "vehicle", "fit"), ("catalogue",),
         ("io",), ("cli", "fmu"), ("python",)]
RANK = {name: rank for rank, names in enumerate(ORDER) for name in names}

# the layer of each public header
PUBLIC = {
    "export.h": "base", "status.h": "base", "choice.h": "base", "param.h": "base", "version.h": "base",
    "math_path.h": "numerics",
    "terrain.h": "soil",
    "tyre.h": "contact", "model.h": "contact", "contact.h": "contact", "sinkage.h": "contact", "contact_row.h": "contact",
    "gradeability.h": "studies", "multipass.h": "studies", "map_cell.h": "studies",
    "path.h": "vehicle", "quarter_car.h": "vehicle", "single_track.h": "vehicle",
    "fit.h": "fit",
    "terratyre.h": "catalogue",
    "config_file.h": "io", "terrain_library.h": "io", "scenario.h": "io", "fitted.h": "io",
}
# generated sources: the layer of what generates them
GENERATED = {"gauss_table.c": "src/core/numerics/gauss_table.c", "embedded_terrains.c": "src/io/embedded_terrains.c"}


def layer_of(rel):
    """The layer of a path relative to the source tree (None: not layered)."""
    parts = rel.split("/")
    if parts[0] == "include":
        return PUBLIC.get(parts[-1], "unknown public header")
    if parts[0] == "python":
        return "python"
    if parts[0] == "src" and parts[1] == "core":
        return parts[2] if len(parts) > 3 else "core root"
    if parts[0] == "src":
        return parts[1]
    return None


def unit_of(rel):
    """A file's unit: its path without the extension (x.h and x.c are one)."""
    return os.path.splitext(rel)[0]


def source_files(root):
    for top in ("src", "python"):
        for d, _, files in os.walk(os.path.join(root, top)):
            if "/build" in d or "__pycache__" in d:
                continue
            for name in sorted(files):
                if name.endswith((".c", ".h", ".inc")):
                    yield os.path.relpath(os.path.join(d, name), root)


def include_edges(root):
    """(from file, to file) for every quoted include, resolved like the build."""
    search = ["src/core", "src/io", "src/cli", "src/fmu", "include", "python/terratyre"]
    edges = []
    for rel in source_files(root):
        text = open(os.path.join(root, rel), encoding="utf-8").read()
        for name in re.findall(r'^\s*#\s*include\s+"([^"]+)"', text, re.M):
            candidates = [os.path.join(os.path.dirname(rel), name)] + [os.path.join(s, name) for s in search]
            found = next((os.path.normpath(c) for c in candidates if os.path.exists(os.path.join(root, c))), None)
            if found is None and name != "terratyre/version.h":  # version.h is generated from cmake/
                edges.append((rel, "unresolved:" + name, "include"))
            elif found is not None:
                edges.append((rel, found, "include"))
    return edges


def symbols(obj, flag):
    out = subprocess.run(["nm", flag, obj], check=True, capture_output=True, text=True).stdout
    return {line.split()[-1] for line in out.splitlines() if line.strip()}


def object_source(root, obj):
    """The source file an object was compiled from (CMake's and our names)."""
    name = os.path.basename(obj)[: -len(".o")]
    if name in GENERATED:
        return GENERATED[name]
    tail = obj.split(".dir/", 1)[1][: -len(".o")] if ".dir/" in obj else name
    if os.path.exists(os.path.join(root, tail)):
        return tail
    owner = obj.split("/CMakeFiles/")[0]  # .../build/src/cli for a target in src/cli
    for top in ("src/cli", "src/fmu", "src/io"):
        if owner.endswith(top) and os.path.exists(os.path.join(root, top, tail)):
            return os.path.join(top, tail)
    return None


def python_objects(root, work):
    """The extension's C files compiled alone, for their symbols."""
    import numpy  # noqa: PLC0415 (Debian's python3 has it)
    objs = {}
    folder = os.path.join(root, "python", "terratyre")
    for name in sorted(os.listdir(folder)):
        if name.endswith(".c"):
            out = os.path.join(work, name + ".o")
            subprocess.run(["cc", "-std=c11", "-c", "-o", out, os.path.join(folder, name),
                            "-I", os.path.join(root, "include"), "-I", sys.argv[2] + "/include",
                            "-I", sysconfig.get_paths()["include"], "-I", numpy.get_include()], check=True)
            objs[out] = os.path.join("python", "terratyre", name)
    return objs


def symbol_edges(sources):
    defined = {}
    for obj, src in sources.items():
        for s in symbols(obj, "--defined-only"):
            defined.setdefault(s, src)
    edges = []
    for obj, src in sources.items():
        for s in symbols(obj, "--undefined-only"):
            if s in defined and defined[s] != src:
                edges.append((src, defined[s], "uses " + s))
    return edges


def allowed(a, b):
    la, lb = layer_of(a), layer_of(b)
    if la is None or lb is None or la == lb:
        return True
    return la in RANK and lb in RANK and RANK[lb] < RANK[la]


def cycles(graph):
    found, state = [], {}

    def visit(node, path):
        state[node] = "open"
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == "open":
                found.append(path[path.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt, path + [nxt])
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node, [node])
    return found


def main():
    root, objects = sys.argv[1], sys.argv[3:]
    failures = []
    sources = {}
    for obj in objects:
        src = object_source(root, obj)
        if src is None:
            failures.append(f"object {obj}: no source found for it")
        else:
            sources[obj] = src
    with tempfile.TemporaryDirectory() as work:
        sources.update(python_objects(root, work))
        edges = include_edges(root) + symbol_edges(sources)
    for rel in source_files(root):
        if layer_of(rel) not in RANK:
            failures.append(f"{rel}: in no layer ({layer_of(rel)}); docs/architecture.md lists the folders")
    graph = {}
    for a, b, why in edges:
        if b.startswith("unresolved:"):
            failures.append(f"{a}: #include \"{b[11:]}\" found nowhere")
            continue
        if not allowed(a, b):
            failures.append(f"upward: {a} ({layer_of(a)}) -> {b} ({layer_of(b)}): {why}")
        ua, ub = unit_of(a), unit_of(b)
        if ua != ub and not b.startswith("include/"):
            graph.setdefault(ua, set()).add(ub)
    for c in cycles(graph):
        failures.append("cycle: " + " -> ".join(c))
    layers = sorted({layer_of(s) for s in sources.values()}, key=lambda name: RANK.get(name, 99))
    print(f"{len(edges)} edges over {len(set(sources.values()))} objects in the layers {', '.join(layers)}")
    for f in failures:
        print("FAIL " + f)
    enough = len(sources) >= 60 and len(edges) >= 200
    if not enough:
        print("FAIL: too few objects or edges to be the whole tree")
    ok = enough and not failures
    print(f"layers: {1 if ok else 0} passed, {0 if ok else 1} failed")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
