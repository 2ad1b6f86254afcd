"""Mobility maps (python3 -m terratyre.map): every cell of a synthetic
64 x 64 map equals the library's direct answer for its inputs; a
LocalCluster of 2 workers writes the serial run's bytes, also when one of
its workers is killed during the run; misaligned rasters, unknown class
codes, bad tables and an output that is not a regular file are refused;
nodata passes through.
Usage: maps_check.py (with the built package on PYTHONPATH)"""
import math
import os
import stat
import sys
import tempfile
import threading
import time

import rasterio

import terratyre as tt
from terratyre import map as tmap

from maps_common import check, cli, finish



def main():
    with tempfile.TemporaryDirectory() as tmp:
        region = os.path.join(tmp, "region")
        done = cli("synth", "--size", "64", "--seed", "3", "-o", region)
        check(done.returncode == 0, "synth writes a 64 x 64 region")
        soil, dem, classes = (os.path.join(region, f) for f in ("soil.tif", "dem.tif", "classes.toml"))
        serial = os.path.join(tmp, "serial.tif")
        t0 = time.perf_counter()
        done = cli("run", "--soil", soil, "--classes", classes, "--dem", dem, "-o", serial, "--serial", "--tile", "16")
        t_serial = time.perf_counter() - t0
        check(done.returncode == 0 and os.path.exists(serial + ".png") and os.path.exists(serial + ".json"),
              f"the serial run writes the map, its quick-look and its summary ({t_serial:.2f} s) {done.stderr.strip()}")

        # every cell against the library's direct answer
        table = {code: terrain for code, (terrain, _) in tmap.read_classes(classes).items()}
        vehicle = tmap.read_vehicle(None)
        with rasterio.open(serial) as m, rasterio.open(soil) as s:
            bands, codes = m.read(), s.read(1)
            descriptions = m.descriptions
        grade = {c: tt.gradeability(t, vehicle["tyre"], vehicle["model"], weight=vehicle["weight"]) for c, t in table.items()}
        bad, checked, nodata = 0, 0, 0
        for r in range(64):
            for c in range(64):
                code = int(codes[r, c])
                if code == 0 or bands[6, r, c] == tmap.NODATA:  # the lake, and cells whose slope reads it
                    bad += any(bands[k, r, c] != tmap.NODATA for k in range(len(tmap.BANDS)))
                    nodata += 1
                    continue
                slope = bands[6, r, c]
                res = tt.sinkage(table[code], vehicle["tyre"], vehicle["model"],
                                 load=vehicle["weight"] * math.cos(math.radians(slope)), slip=vehicle["slip"])
                g = grade[code]
                ok_here = res["status"] == "ok"
                go = g["status"] == "ok" and ok_here and slope <= g["slope_deg"]
                want = [1.0 if go else 0.0, None, res["z0_m"] if ok_here else tmap.NODATA,
                        res["DP_N"] / vehicle["weight"] if ok_here else tmap.NODATA, g["level_DP_N"] / vehicle["weight"],
                        g["slope_deg"]]
                for k, v in enumerate(want):
                    if v is not None and bands[k, r, c] != v:
                        bad += 1
                        if bad <= 5:
                            print(f"   cell {r},{c} band {k + 1}: map {bands[k, r, c]!r}, direct {v!r}")
                checked += 1
        check(bad == 0 and checked > 3000,
              f"every cell ({checked} valid, {nodata} nodata passed through) equals the library's direct answer; "
              f"{bad} differ")
        check(descriptions[0].startswith("go:") and len(descriptions) == len(tmap.BANDS), "band 1 is go, bands described")

        # the same bytes on a LocalCluster of 2 workers
        two = os.path.join(tmp, "two.tif")
        t0 = time.perf_counter()
        done = cli("run", "--soil", soil, "--classes", classes, "--dem", dem, "-o", two, "--workers", "2", "--tile", "16",
                   "-q")
        t_two = time.perf_counter() - t0
        same = done.returncode == 0 and open(two, "rb").read() == open(serial, "rb").read()
        check(same, f"2 workers write the serial map byte for byte ({t_two:.2f} s with the cluster's start) "
              f"{done.stderr.strip()[-300:]}")

        # a worker killed during the run: Dask retries its tiles, the map is the same
        from dask.distributed import Client, LocalCluster

        cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
        pids = list(client.run(os.getpid).values())
        killed = os.path.join(tmp, "killed.tif")
        result = {}

        def go_run():
            try:
                tmap.run_map(soil, classes, killed, dem, None, "dask", None, cluster.scheduler_address, 16, quiet=True)
                result["ok"] = True
            except Exception as e:  # noqa: BLE001 - reported below
                result["error"] = repr(e)

        thread = threading.Thread(target=go_run)
        thread.start()
        time.sleep(1.0)  # the tiles are under way
        os.kill(pids[0], 9)
        thread.join(300)
        client.close()
        cluster.close()
        same = result.get("ok") and open(killed, "rb").read() == open(serial, "rb").read()
        check(bool(same), f"a worker killed mid-run: the map completes byte for byte {result.get('error', '')}")

        # refusals
        with rasterio.open(soil) as s:
            profile = s.profile
            data = s.read(1)
        shifted = os.path.join(tmp, "shifted.tif")
        p2 = dict(profile, transform=profile["transform"] * profile["transform"].translation(1, 0))
        with rasterio.open(shifted, "w", **p2) as d:
            d.write(data, 1)
        done = cli("run", "--soil", shifted, "--classes", classes, "--dem", dem, "-o", os.path.join(tmp, "x.tif"), "--serial")
        check(done.returncode == 2 and "do not align: transform" in done.stderr, f"misaligned rasters: {done.stderr.strip()}")
        small = os.path.join(tmp, "small.toml")
        with open(small, "w") as f:
            f.write('[[class]]\ncode = 1\nterrain = "LETE sand"\n')
        done = cli("run", "--soil", soil, "--classes", small, "--flat", "-o", os.path.join(tmp, "y.tif"), "--serial")
        check(done.returncode == 2 and "are not in the classes table" in done.stderr and not any(
            f.startswith("y.tif") for f in os.listdir(tmp)), f"unknown class codes, no map left: {done.stderr.strip()}")
        with open(small, "w") as f:
            f.write('[[class]]\ncode = 1\nterrain = "Moon dust"\n')
        done = cli("run", "--soil", soil, "--classes", small, "--flat", "-o", os.path.join(tmp, "z.tif"), "--serial")
        check(done.returncode == 2 and "Moon dust" in done.stderr, f"an unknown terrain: {done.stderr.strip()}")
        done = cli("run", "--soil", dem, "--classes", classes, "--flat", "-o", os.path.join(tmp, "w.tif"), "--serial")
        check(done.returncode == 2 and "whole-number codes, but band 1 is float64" in done.stderr,
              f"an elevation raster given as the class raster: {done.stderr.strip()}")
        done = cli("run", "--soil", "", "--classes", classes, "--flat", "-o", os.path.join(tmp, "v.tif"), "--serial")
        check(done.returncode == 2 and "--soil '': no such file" in done.stderr, f"an empty --soil: {done.stderr.strip()}")
        pipe = os.path.join(tmp, "pipe")  # a stand-in for a device: never a real one
        os.mkfifo(pipe)
        done = cli("run", "--soil", soil, "--classes", classes, "--flat", "-o", pipe, "--serial")
        check(done.returncode == 2 and "not a regular file" in done.stderr and stat.S_ISFIFO(os.stat(pipe).st_mode),
              f"an output that is not a regular file is refused and left as it was: {done.stderr.strip()}")

    return finish("maps")


if __name__ == "__main__":  # Dask's worker processes import this file again
    sys.exit(main())
