"""No two units of src/core call each other, directly or round a loop: the
graph of 'A uses a symbol B defines' over the core's object files is acyclic.

Usage: core_call_graph.py OBJECT.o ...
"""
import os
import subprocess
import sys


def symbols(obj, flag):
    out = subprocess.run(["nm", flag, obj], check=True, capture_output=True, text=True).stdout
    return {line.split()[-1] for line in out.splitlines() if line.strip()}


def main():
    objects = sys.argv[1:]
    unit = {o: os.path.basename(o).split(".")[0] for o in objects}
    defined = {}
    for o in objects:
        for s in symbols(o, "--defined-only"):
            defined[s] = unit[o]
    edges = {unit[o]: set() for o in objects}
    for o in objects:
        for s in symbols(o, "--undefined-only"):
            if s in defined and defined[s] != unit[o]:
                edges[unit[o]].add(defined[s])
    cycles = []
    state = {}

    def visit(node, path):
        state[node] = "open"
        for nxt in sorted(edges[node]):
            if state.get(nxt) == "open":
                cycles.append(path[path.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt, path + [nxt])
        state[node] = "done"

    for node in sorted(edges):
        if node not in state:
            visit(node, [node])
    for node in sorted(edges):
        print(f"  {node} -> {', '.join(sorted(edges[node])) or '(nothing)'}")
    for c in cycles:
        print("FAIL: call cycle " + " -> ".join(c))
    ok = len(objects) >= 10 and not cycles
    print(f"core call graph: {1 if ok else 0} passed, {0 if ok else 1} failed")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
