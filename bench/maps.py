"""Mobility-map throughput: cells per second of a class map with exact
slopes (every cell's load balance once) and of a continuous-parameter map
(every cell its own soil: parameter bands, no gradeability), serially and
on 2 workers, against the C library's own loop over the same cells (one C
call: terratyre.sinkage over an array, and the map's cell loop).  Writes
only into a temporary folder.
Usage: PYTHONPATH=<built package> python3 bench/maps.py [SIZE]"""
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import rasterio

import terratyre as tt
from terratyre import map as tmap


def continuous(tmp, region, size):
    """The parameter-band map against map_cells over the same cells in one C call."""
    params, dem = os.path.join(region, "params.tif"), os.path.join(region, "dem.tif")
    runs = {}
    for label, args in (("serial", ["--serial"]), ("2 workers", ["--workers", "2"])):
        out = os.path.join(tmp, "bands_" + label.replace(" ", "_") + ".tif")
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "terratyre.map", "run", "--soil", params, "--base", "LETE sand",
                        "--dem", dem, "-o", out, "--tile", "32", "--no-gradeability", "-q", *args], check=True)
        runs[label] = (time.perf_counter() - t0, out)
    with rasterio.open(runs["serial"][1]) as m, rasterio.open(params) as p:
        slope, values, names = m.read(7), p.read(), p.descriptions
    valid = slope != tmap.NODATA
    base, vehicle = tt.Terrain.library("LETE sand"), tmap.read_vehicle(None)
    cells = np.stack([values[i][valid] for i in range(len(names))], axis=1)
    t0 = time.perf_counter()
    tt._native.map_cells(base._packed, vehicle["tyre"]._packed, vehicle["model"]._packed, list(names), cells,
                         np.radians(slope[valid]), vehicle["weight"], vehicle["slip"], vehicle["slip_max"], False)
    c_rate = valid.sum() / (time.perf_counter() - t0)
    # the same C loop in two processes at once: what one core of this machine gives each of two workers
    half = [subprocess.Popen([sys.executable, __file__, "--c-loop", params, runs["serial"][1], str(part)],
                             stdout=subprocess.PIPE, text=True) for part in (0, 1)]
    c_pair_rate = sum(float(p.communicate()[0]) for p in half) / 2
    # the tiles a worker runs, in this process: the map's own cost without start-up and writing
    spec = {"kind": "bands", "path": params, "bands": {n: i + 1 for i, n in enumerate(names)}, "base": base}
    t0 = time.perf_counter()
    for window in tmap.run._windows(size, size, 32):
        tmap.cells.evaluate_tile((spec, dem, window, vehicle, {"width": size, "gradeability": False}))
    tile_rate = valid.sum() / (time.perf_counter() - t0)
    print(f"  mobility map {size} x {size}, parameter bands ({int(valid.sum())} cells, each its own soil, full model, "
          f"go rule at the cell's slope):")
    print(f"    {'the C library alone (the same cells, one thread)':<58} {c_rate:10.0f} cells/s")
    print(f"    {'the C library, two processes at once (each)':<58} {c_pair_rate:10.0f} cells/s")
    print(f"    {'its tiles in one process (no start-up, no writing)':<58} {tile_rate:10.0f} cells/s"
          f"   ({100 * tile_rate / c_rate:.0f} % of the C rate)")
    for label, (seconds, _) in runs.items():
        rate = valid.sum() / seconds
        workers, reference = (2, c_pair_rate) if "2" in label else (1, c_rate)
        print(f"    {'terratyre.map run, ' + label + ' (with start-up)':<58} {rate:10.0f} cells/s"
              f"   ({seconds:.2f} s; per worker {100 * rate / workers / reference:.0f} % of the C rate "
              f"{'two at once' if workers == 2 else 'alone'})")


def c_loop(params, map_path, part):
    """One half (part 0 or 1) of the band map's cells through map_cells: prints its cells per second."""
    with rasterio.open(map_path) as m, rasterio.open(params) as p:
        slope, values, names = m.read(7), p.read(), p.descriptions
    valid = np.flatnonzero((slope != tmap.NODATA).ravel())[part::2]
    cells = np.stack([values[i].ravel()[valid] for i in range(len(names))], axis=1)
    base, vehicle = tt.Terrain.library("LETE sand"), tmap.read_vehicle(None)
    t0 = time.perf_counter()
    tt._native.map_cells(base._packed, vehicle["tyre"]._packed, vehicle["model"]._packed, list(names), cells,
                         np.radians(slope.ravel()[valid]), vehicle["weight"], vehicle["slip"], vehicle["slip_max"],
                         False)
    print(valid.size / (time.perf_counter() - t0))


def main():
    if sys.argv[1:2] == ["--c-loop"]:
        return c_loop(sys.argv[2], sys.argv[3], int(sys.argv[4]))
    size = int(sys.argv[1]) if len(sys.argv) > 1 else 128
    with tempfile.TemporaryDirectory() as tmp:
        region = os.path.join(tmp, "region")
        tmap.synthesize(size, 1, region, bands=True)
        soil, dem, classes = (os.path.join(region, f) for f in ("soil.tif", "dem.tif", "classes.toml"))
        runs = {}
        for label, args in (("serial", ["--serial"]), ("2 workers", ["--workers", "2"])):
            out = os.path.join(tmp, label.replace(" ", "_") + ".tif")
            t0 = time.perf_counter()
            subprocess.run([sys.executable, "-m", "terratyre.map", "run", "--soil", soil, "--classes", classes,
                            "--dem", dem, "-o", out, "--tile", "64", "-q", *args], check=True)
            runs[label] = (time.perf_counter() - t0, out)
        # the same load balances straight through the C library, class by class
        table = {code: terrain for code, (terrain, _) in tmap.read_classes(classes).items()}
        vehicle = tmap.read_vehicle(None)
        with rasterio.open(runs["serial"][1]) as m, rasterio.open(soil) as s:
            slope, codes = m.read(7), s.read(1)
        valid = slope != tmap.NODATA
        t0 = time.perf_counter()
        for code, terrain in table.items():
            deg = np.unique(slope[valid & (codes == code)])
            loads = np.array([vehicle["weight"] * math.cos(math.radians(d)) for d in deg.tolist()])
            if len(loads):
                tt.sinkage(terrain, vehicle["tyre"], vehicle["model"], load=loads, slip=vehicle["slip"])
        c_time = time.perf_counter() - t0
        cells = int(valid.sum())
        print(f"  mobility map {size} x {size}, exact slopes ({cells} cells, full model):")
        print(f"    {'the C library alone (the same load balances, one thread)':<58} {cells / c_time:10.0f} cells/s")
        for label, (seconds, _) in runs.items():
            print(f"    {'terratyre.map run, ' + label + ' (with start-up)':<58} {cells / seconds:10.0f} cells/s"
                  f"   ({seconds:.2f} s)")
        continuous(tmp, region, size)


if __name__ == "__main__":  # Dask's worker processes import this file again
    main()
