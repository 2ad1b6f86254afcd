#!/usr/bin/python3
"""Every --format and --header read back by the readers docs name: Python's
csv and json, numpy, pandas and gnuplot, with the same numbers each way.
Usage: output_formats.py TERRATYRE"""
import csv
import io
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import pandas as pd

TT = sys.argv[1]
RUNS = {  # command -> arguments; each writes one table
    "sweep": ["sweep", "--terrain", "LETE sand,Dry sand", "--sinkage", "0.05", "--slip", "0:0.3:0.1"],
    "contact": ["contact", "--sinkage", "0.05", "--slip", "0.2", "--csv"],
    "simulate": ["simulate", "--end", "0.2", "--output-interval", "0.05", "--quiet"],
    "distribution": ["distribution", "--sinkage", "0.06", "--slip", "0.2", "--points", "7"],
    "terrains": ["terrains", "--csv"],
}
NUMERIC = {"sweep": "W_N", "contact": "DP_N", "simulate": "hub_sinkage_m", "distribution": "pressure_Pa",
           "terrains": "n"}
from checks import check as check_printed, finish


def check(ok, what):
    check_printed(ok, what, quiet=True)


def run(args, path, *extra):
    done = subprocess.run([TT, *args, *extra, "-o", path], capture_output=True, text=True)
    check(done.returncode == 0, f"{' '.join(args + list(extra))}: exit {done.returncode} {done.stderr.strip()}")
    with open(path, encoding="utf-8") as f:
        return f.read()


def gnuplot_max(path, column, separator):
    script = (f"set datafile separator '{separator}'; set datafile columnheaders; "
              f"stats '{path}' using '{column}' nooutput; print sprintf('%.10g', STATS_max)")
    done = subprocess.run(["gnuplot", "-e", script], capture_output=True, text=True)
    return float(done.stderr.strip() or done.stdout.strip())


with tempfile.TemporaryDirectory() as tmp:
    for name, args in RUNS.items():
        col = NUMERIC[name]
        base = os.path.join(tmp, f"{name}.csv")
        text = run(args, base)
        reference = pd.read_csv(base, comment="#")[col].to_numpy()  # the default: comments kept
        check(len(reference) > 0, f"{name}: rows")
        # csv.DictReader after dropping the comment lines
        rows = list(csv.DictReader(line for line in io.StringIO(text) if not line.startswith("#")))
        check(np.array_equal([float(r[col]) for r in rows], reference), f"{name}: csv module with comments")
        # (numpy's genfromtxt(names=True) takes the first comment line for the names: --header none)
        check(abs(gnuplot_max(base, col, ",") - reference.max()) <= 1e-9 * abs(reference.max()) + 1e-300,
              f"{name}: gnuplot with comments")
        # --header none: the plain readers
        path = os.path.join(tmp, f"{name}_none.csv")
        plain = run(args, path, "--header", "none")
        check("#" not in plain.splitlines()[0], f"{name}: no comment with --header none")
        rows = list(csv.DictReader(io.StringIO(plain)))
        check(np.array_equal([float(r[col]) for r in rows], reference), f"{name}: csv module, no header")
        if name != "terrains":  # numpy's readers do not parse quoted commas (the terrains' sources)
            g = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")
            check(np.allclose(g[col], reference, rtol=1e-15), f"{name}: numpy genfromtxt, no header")
            k = list(rows[0]).index(col)
            loaded = np.loadtxt(path, delimiter=",", skiprows=1, usecols=[k], ndmin=1)
            check(np.array_equal(loaded, reference), f"{name}: numpy loadtxt, no header")
        # --header sidecar: the same table and FILE.json with the metadata
        path = os.path.join(tmp, f"{name}_side.csv")
        side = run(args, path, "--header", "sidecar")
        meta = json.load(open(path + ".json", encoding="utf-8"))
        check(meta["columns"] == side.splitlines()[0].split(",") and side == plain, f"{name}: sidecar table")
        check(meta["metadata"] == [line[2:] for line in text.splitlines() if line.startswith("# ")],
              f"{name}: sidecar metadata")
        # --format tsv
        path = os.path.join(tmp, f"{name}.tsv")
        run(args, path, "--format", "tsv")
        check(np.array_equal(pd.read_csv(path, sep="\t", comment="#")[col].to_numpy(), reference),
              f"{name}: pandas tsv")
        check(abs(gnuplot_max(path, col, "\\t") - reference.max()) <= 1e-9 * abs(reference.max()) + 1e-300,
              f"{name}: gnuplot tsv")
        # --format json: JSON lines, the metadata first unless --header none
        path = os.path.join(tmp, f"{name}.jsonl")
        lines = [json.loads(line) for line in run(args, path, "--format", "json").splitlines()]
        check(lines[0]["metadata"] == meta["metadata"], f"{name}: json metadata line")
        check(np.array_equal([r[col] for r in lines[1:]], reference), f"{name}: json rows")
        path = os.path.join(tmp, f"{name}_none.jsonl")
        run(args, path, "--format", "json", "--header", "none")
        check(np.array_equal(pd.read_json(path, lines=True, precise_float=True)[col].to_numpy(), reference), f"{name}: pandas json")
    # --format csv (the default format, asked for) gives contact's and sinkage's table, as --csv does
    for command in (["contact", "--sinkage", "0.03"], ["sinkage", "--load", "3000"]):
        asked = subprocess.run([TT, *command, "--format", "csv"], capture_output=True, text=True).stdout
        flag = subprocess.run([TT, *command, "--csv"], capture_output=True, text=True).stdout
        check(asked == flag and "W_N" in asked.splitlines()[-2], f"{command[0]} --format csv is its --csv table")
    # what cannot work is refused
    for bad, message in ((["--format", "xml"], "is not one of: csv, tsv, json"),
                         (["--header", "sidecar"], "give -o FILE")):
        done = subprocess.run([TT, "sweep", "--sinkage", "0.05", *bad], capture_output=True, text=True)
        check(done.returncode == 2 and message in done.stderr, f"refused: {bad}")
    done = subprocess.run([TT, "sweep", "--sinkage", "0.05", "--format", "json", "--plot",
                           os.path.join(tmp, "p.png")], capture_output=True, text=True)
    check(done.returncode == 2 and "--plot reads back the CSV" in done.stderr, "--plot with --format refused")

sys.exit(finish("output formats"))
