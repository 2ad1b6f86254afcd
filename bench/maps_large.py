"""The mobility maps at scale (long: ~30-60 min on this 2-core machine, so
not part of bench/run.sh):

  stochastic  a 1024 x 1024 synthetic region whose soils scatter (kphi and
              c, cv 0.3) on a disc of 5 % of the cells, 100 samples per
              cell there, deterministic elsewhere, on a rigid-wheel rover
              (exact slopes); time, samples per second, and the
              extrapolation to a cluster;
  memory      an 8192 x 8192 class map (--slope-bin 0.5), serial and on 2
              workers: the time and the peak memory of the largest process
              (the driver, or a worker) against the raster's size.

Writes only into a temporary folder.
Usage: PYTHONPATH=<built package> python3 bench/maps_large.py [stochastic] [memory]"""
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import rasterio

from terratyre import map as tmap

ROVER = '[model]\nstage = "full"\npneumatic = false\n'


def run(*args):
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "terratyre.map", "run", *args, "-q"], check=True)
    return time.perf_counter() - t0


def scattered_disc(region, fraction):
    """soil.tif with the cells of a disc recoded 10 + class (the same
    terrain with scatter) and classes.toml with those codes."""
    path = os.path.join(region, "soil.tif")
    with rasterio.open(path) as src:
        profile, codes = src.profile, src.read(1)
    n = codes.shape[0]
    y, x = np.mgrid[0:n, 0:n] / n
    disc = ((x - 0.62) ** 2 + (y - 0.6) ** 2 < fraction / np.pi) & (codes != 0)
    codes = np.where(disc, codes + 10, codes)
    out = os.path.join(region, "soil_scatter.tif")
    with rasterio.open(out, "w", **profile) as dst:
        dst.write(codes, 1)
    classes = os.path.join(region, "scatter.toml")
    with open(os.path.join(region, "classes.toml")) as f:
        text = f.read()
    extra = "".join(f'[[class]]\ncode = {10 + c}\nterrain = "{t}"\ncv = {{c = 0.3{", kphi = 0.3" if c != 4 else ""}}}\n'
                    for c, t in tmap.synth.CLASSES.items())
    with open(classes, "w") as f:
        f.write(text + extra)
    return out, classes, int(disc.sum()), int((codes != 0).sum())


def stochastic(tmp):
    region = os.path.join(tmp, "r1024")
    tmap.synthesize(1024, 1, region)
    soil, classes, scattered, valid = scattered_disc(region, 0.05)
    rover = os.path.join(tmp, "rover.toml")
    with open(rover, "w") as f:
        f.write(ROVER)
    out = os.path.join(tmp, "stochastic.tif")
    seconds = run("--soil", soil, "--classes", classes, "--dem", os.path.join(region, "dem.tif"), "--vehicle", rover,
                  "-o", out, "--samples", "100", "--workers", "2", "--tile", "128")
    with open(out + ".json") as f:
        summary = json.load(f)
    samples = scattered * 100
    print(f"  stochastic map 1024 x 1024: {valid} cells, {scattered} ({100 * scattered / valid:.1f} %) with 100 "
          f"soil samples each, rigid wheel, exact slopes, 2 workers")
    print(f"    {seconds:.0f} s wall; {samples / seconds:.0f} samples/s; passable {100 * summary['passable_fraction']:.1f} %")
    print(f"    on 64 nodes of 32 cores (2048 workers at this machine's rate per worker, {seconds * 2:.0f} "
          f"worker-seconds): ~{seconds * 2 / 2048:.1f} s + start-up")


def peak_of_run(*args):
    """Wall time and peak resident memory [KiB] of a map run, measured by a
    small wrapper process (a child forked from this process would count the
    pages it shares with it)."""
    wrapper = ("import resource, subprocess, sys; subprocess.run(sys.argv[1:], check=True); "
               "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    t0 = time.perf_counter()
    done = subprocess.run([sys.executable, "-c", wrapper, sys.executable, "-m", "terratyre.map", "run", *args, "-q"],
                          check=True, capture_output=True, text=True)
    return time.perf_counter() - t0, int(done.stdout.split()[-1])


def memory(tmp):
    region = os.path.join(tmp, "r8192")
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "terratyre.map", "synth", "--size", "8192", "--seed", "1", "-o", region],
                   check=True, capture_output=True)
    t_synth = time.perf_counter() - t0
    out = os.path.join(tmp, "big.tif")
    common = ["--soil", os.path.join(region, "soil.tif"), "--classes", os.path.join(region, "classes.toml"),
              "--dem", os.path.join(region, "dem.tif"), "--slope-bin", "0.5"]
    for label, extra in (("serial", ["--serial"]), ("2 workers", ["--workers", "2"])):
        seconds, peak = peak_of_run(*common, "-o", out, *extra)
        with open(out + ".json") as f:
            valid = json.load(f)["valid_cells"]
        print(f"  class map 8192 x 8192 (--slope-bin 0.5, {label}): {seconds:.0f} s, {valid / seconds:.0f} cells/s "
              f"({valid} valid); peak memory of one process {peak / 1024:.0f} MiB; the map file "
              f"{os.path.getsize(out) / 2 ** 20:.0f} MiB; synth {t_synth:.0f} s")


def main():
    which = sys.argv[1:] or ["stochastic", "memory"]
    with tempfile.TemporaryDirectory() as tmp:
        if "stochastic" in which:
            stochastic(tmp)
        if "memory" in which:
            memory(tmp)


if __name__ == "__main__":  # Dask's worker processes import this file again
    main()
