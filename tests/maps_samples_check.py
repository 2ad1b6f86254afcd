"""Mobility maps from parameter bands and with sampled soils
(python3 -m terratyre.map): on a 64 x 64 synthetic region every cell of a
parameter-band map, and every sample band of a stochastic map (fixed seed),
equals an answer built here from the library's direct calls and the
documented sampling (docs/maps.md), written again in Python; a stochastic
run with vanishing scatter goes exactly where the deterministic map does;
2 workers write the serial run's bytes; bad soil values are a per-cell
status, never NaN.
Usage: maps_samples_check.py (with the built package on PYTHONPATH)"""
import math
import os
import sys
import tempfile

import numpy as np
import rasterio

import terratyre as tt
from terratyre import map as tmap

from maps_common import check, cli, finish

MASK = (1 << 64) - 1
GAMMA = 0x9E3779B97F4A7C15
SAMPLES, SEED = 6, 11


# ---- the documented sampling, written again ----------------------------------
def mix(z):
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    return z ^ (z >> 31)


class Stream:
    def __init__(self, seed, cell, sample):
        s = mix((seed + GAMMA) & MASK)
        self.state = mix(mix(s ^ ((cell + GAMMA) & MASK)) ^ ((sample + GAMMA) & MASK))

    def uniform(self):
        self.state = (self.state + GAMMA) & MASK
        return (mix(self.state) >> 11) * 2.0 ** -53

    def normal(self):
        u, v = 1.0 - self.uniform(), self.uniform()
        return math.sqrt(-2.0 * math.log(u)) * math.cos(2.0 * math.pi * v)


TABLE = tt._native.tables()["terrain"]


def drawn_soil(values, cv, seed, cell, sample):
    """The soil of one sample: the values with cv > 0 drawn lognormal (mean
    the value) in the terrain table's order."""
    stream, out = Stream(seed, cell, sample), dict(values)
    for p in TABLE:
        c = cv.get(p["key"], 0.0)
        if c == 0.0 or p["key"] not in values:
            continue
        sigma = math.sqrt(math.log1p(c * c))
        while True:  # a draw out of range is drawn again
            v = values[p["key"]] * math.exp(sigma * stream.normal() - 0.5 * sigma * sigma)
            if p["lo"] < v < p["hi"]:
                break
        out[p["key"]] = v
    return out


def go_rule(soil, vehicle, slope_deg):
    """The sampled cell's reason from direct calls: the load balance at the
    stated slip, then the largest pull over slip at the cell's normal load."""
    a = np.radians(slope_deg)
    w, grade = vehicle["weight"], vehicle["weight"] * math.sin(a)
    r = tt.sinkage(soil, vehicle["tyre"], vehicle["model"], load=w * math.cos(a), slip=vehicle["slip"])
    if r["status"] != "ok":
        return tmap.cells.REASON_IMMOBILISED, r
    if r["DP_N"] > 0 and r["DP_N"] >= grade:
        return tmap.cells.REASON_GO, r
    m = tt.max_drawbar_pull(soil, vehicle["tyre"], vehicle["model"], load=w * math.cos(a), slip_max=vehicle["slip_max"])
    if m["status"] != "ok" or not m["DP_N"] > 0:
        return tmap.cells.REASON_NO_PULL, r
    return (tmap.cells.REASON_GO if m["DP_N"] >= grade else tmap.cells.REASON_STEEP), r


def sample_bands(values, cv, law, vehicle, slope_deg, cell):
    """p_go and the percentiles of one scattered cell, from its samples."""
    go, z, dp = [], [], []
    for k in range(SAMPLES):
        soil = tt.Terrain(law=law, **drawn_soil(values, cv, SEED, cell, k))
        reason, r = go_rule(soil, vehicle, slope_deg)
        go.append(reason == tmap.cells.REASON_GO)
        carried = reason not in (tmap.cells.REASON_IMMOBILISED, tmap.cells.REASON_BAD_SOIL)
        z.append(r["z0_m"] if carried else np.nan)
        dp.append(r["DP_N"] / vehicle["weight"] if carried else np.nan)
    out = [np.mean(go)]
    for series in (z, dp):
        q = np.nanpercentile(series, tmap.cells.PERCENTILES) if np.isfinite(series).any() else [tmap.NODATA] * 3
        out += list(q)
    return out


def same(a, b):
    return a == b or (a != tmap.NODATA and b != tmap.NODATA and abs(a - b) <= 2e-15 * max(abs(a), abs(b)))


def compare(bands, want, r, c, what, bad):
    for k, v in enumerate(want):
        if v is not None and not same(bands[k, r, c], v):
            bad[0] += 1
            if bad[0] <= 5:
                print(f"   {what} cell {r},{c} band {k + 1}: map {bands[k, r, c]!r}, direct {v!r}")


def band_map(tmp, region, vehicle_path, vehicle):
    """A parameter-band map with each cell's gradeability and sampled soils
    in the river valley, every cell against direct answers."""
    params, dem = os.path.join(region, "params.tif"), os.path.join(region, "dem.tif")
    out = os.path.join(tmp, "bands.tif")
    done = cli("run", "--soil", params, "--base", "LETE sand", "--dem", dem, "--vehicle", vehicle_path, "-o", out,
               "--serial", "--tile", "16", "--samples", str(SAMPLES), "--seed", str(SEED), "-q")
    check(done.returncode == 0, f"a parameter-band map with samples {done.stderr.strip()[-300:]}")
    with rasterio.open(out) as m, rasterio.open(params) as p:
        bands, values, names = m.read(), p.read(), p.descriptions
    base = tt.Terrain.library("LETE sand")
    bad, checked, scattered = [0], 0, 0
    for r in range(64):
        for c in range(64):
            if values[0, r, c] == -9999.0 or bands[6, r, c] == tmap.NODATA:
                bad[0] += any(bands[k, r, c] != tmap.NODATA for k in range(bands.shape[0]))
                continue
            cell = dict(base.values)
            cell.update({k: float(values[i, r, c]) for i, k in enumerate(names) if not k.startswith("cv_")})
            cv = {k[3:]: float(values[i, r, c]) for i, k in enumerate(names) if k.startswith("cv_")}
            slope = float(bands[6, r, c])
            soil = tt.Terrain(law="bekker", **cell)
            res = tt.sinkage(soil, vehicle["tyre"], vehicle["model"],
                             load=vehicle["weight"] * math.cos(np.radians(slope)), slip=vehicle["slip"])
            g = tt.gradeability(soil, vehicle["tyre"], vehicle["model"], weight=vehicle["weight"],
                                slip_max=vehicle["slip_max"])
            carried = res["status"] == "ok"
            reason = 1 if not carried else 3 if g["status"] != "ok" else 2 if slope > g["slope_deg"] else 0
            z = res["z0_m"] if carried else tmap.NODATA
            dp = res["DP_N"] / vehicle["weight"] if carried else tmap.NODATA
            want = [float(reason == 0), reason, z, dp, g["level_DP_N"] / vehicle["weight"], g["slope_deg"], None]
            if any(v > 0 for v in cv.values()):
                want += sample_bands(cell, cv, "bekker", vehicle, slope, r * 64 + c)
                scattered += 1
            else:
                want += [float(reason == 0), z, z, z, dp, dp, dp]
            compare(bands, want, r, c, "bands", bad)
            checked += 1
    check(bad[0] == 0 and checked > 3000 and scattered > 100,
          f"every cell of the parameter-band map ({checked} valid, {scattered} with {SAMPLES} sampled soils each) "
          f"equals the direct answer; {bad[0]} differ")
    check(not np.isnan(bands).any(), "no NaN anywhere in the map")
    two = os.path.join(tmp, "bands_two.tif")
    done = cli("run", "--soil", params, "--base", "LETE sand", "--dem", dem, "--vehicle", vehicle_path, "-o", two,
               "--workers", "2", "--tile", "16", "--samples", str(SAMPLES), "--seed", str(SEED), "-q")
    check(done.returncode == 0 and open(two, "rb").read() == open(out, "rb").read(),
          f"2 workers write the stochastic band map byte for byte {done.stderr.strip()[-300:]}")


def class_samples(tmp, region, vehicle_path, vehicle):
    """Soil classes with scatter: the sampled cells against direct answers;
    vanishing scatter goes where the deterministic map goes."""
    soil, dem = os.path.join(region, "soil.tif"), os.path.join(region, "dem.tif")
    classes = os.path.join(tmp, "scatter.toml")
    with open(os.path.join(region, "classes.toml")) as f:
        text = f.read()
    with open(classes, "w") as f:
        f.write(text.replace('terrain = "Dry sand"\n', 'terrain = "Dry sand"\ncv = {kphi = 0.3, phi = 0.1}\n'))
    out = os.path.join(tmp, "classes.tif")
    done = cli("run", "--soil", soil, "--classes", classes, "--dem", dem, "--vehicle", vehicle_path, "-o", out,
               "--serial", "--tile", "16", "--samples", str(SAMPLES), "--seed", str(SEED), "-q")
    check(done.returncode == 0, f"a class map with a scattering class {done.stderr.strip()[-300:]}")
    with rasterio.open(out) as m, rasterio.open(soil) as s:
        bands, codes = m.read(), s.read(1)
    dry = tt.Terrain.library("Dry sand")
    bad, checked = [0], 0
    for r, c in zip(*np.nonzero((codes == 3) & (bands[6] != tmap.NODATA))):
        want = [None] * 7 + sample_bands(dry.values, {"kphi": 0.3, "phi": 0.1}, dry.law, vehicle,
                                         float(bands[6, r, c]), int(r) * 64 + int(c))
        compare(bands, want, r, c, "class", bad)
        checked += 1
    check(bad[0] == 0 and checked > 200, f"every sampled cell of the class map ({checked} cells x {SAMPLES} samples) "
                                         f"equals the direct answer; {bad[0]} differ")

    # vanishing scatter on every class: each cell's one sample goes where the map does
    with open(classes, "w") as f:
        f.write(text.replace('"\n', '"\ncv = {c = 1e-12}\n'))
    tiny = os.path.join(tmp, "tiny.tif")
    done = cli("run", "--soil", soil, "--classes", classes, "--dem", dem, "--vehicle", vehicle_path, "-o", tiny,
               "--serial", "--tile", "16", "--samples", "1", "-q")
    if done.returncode != 0:
        check(False, f"a class map with vanishing scatter: {done.stderr.strip()[-300:]}")
        return
    with rasterio.open(tiny) as m:
        b = m.read()
    valid = b[0] != tmap.NODATA
    differ = valid & (b[0] != b[7])
    near = np.abs(b[6] - b[5]) < 1e-6
    check(done.returncode == 0 and valid.sum() > 3000 and not (differ & ~near).any(),
          f"with vanishing scatter the sampled go (the gradeability's condition at the cell's slope) equals the "
          f"deterministic go (slope <= gradeability) on {int(valid.sum())} cells; {int(differ.sum())} differ, "
          f"{int((differ & near).sum())} of them within 1e-6 deg of the gradeability")


def bad_values(tmp, region):
    """Soil values out of range: a per-cell status 4, other bands nodata."""
    params = os.path.join(region, "params.tif")
    with rasterio.open(params) as p:
        profile, data, names = p.profile, p.read(), p.descriptions
    data[names.index("phi"), 10, 10] = 3.0  # beyond 90 degrees
    data[names.index("n"), 20, 20] = -1.0
    hostile = os.path.join(tmp, "hostile.tif")
    with rasterio.open(hostile, "w", **profile) as d:
        d.write(data)
        for i, n in enumerate(names):
            d.set_band_description(i + 1, n)
    out = os.path.join(tmp, "hostile_map.tif")
    done = cli("run", "--soil", hostile, "--base", "LETE sand", "--flat", "-o", out, "--serial", "--tile", "16",
               "--no-gradeability", "-q")
    ok = done.returncode == 0
    if ok:
        with rasterio.open(out) as m:
            b = m.read()
        ok = all(b[1, r, c] == 4 and b[0, r, c] == 0 and (b[2:6, r, c] == tmap.NODATA).all()
                 for r, c in ((10, 10), (20, 20))) and not np.isnan(b).any()
    check(ok, f"soil values out of range are reason 4, no-go, nodata in the value bands, no NaN "
              f"{done.stderr.strip()[-300:]}")
    done = cli("run", "--soil", params, "--flat", "-o", os.path.join(tmp, "nobase.tif"), "--serial")
    check(done.returncode == 2 and "--base" in done.stderr, f"parameter bands without --base: {done.stderr.strip()}")


def vehicles(tmp):
    """The weight on a wheel from a whole vehicle, a stated load, or bad values."""
    path = os.path.join(tmp, "vehicle.toml")
    results = []
    for text in ("[map]\nmass = 2000\nwheels = 4\n", "[map]\nload = 3000\n", "[map]\nmass = 2000\nwheels = 0\n",
                 "[map]\nload = -1\n", "[map]\nslip = 0.95\n"):
        with open(path, "w") as f:
            f.write(text)
        try:
            results.append(tmap.read_vehicle(path)["weight"])
        except tmap.MapError as e:
            results.append(str(e))
    check(all(r.startswith(path + ":") for r in results[2:]), f"each names the file: {results[2:]}")
    check(results[0] == 2000 * 9.81 / 4 and results[1] == 3000.0, f"[map] mass on wheels and [map] load: {results[:2]}")
    check("wheels = 0" in results[2] and "load = -1 N is outside" in results[3] and "slip = 0.95" in results[4],
          f"bad wheels, load and slip are refused by name: {results[2:]}")


def main():
    with tempfile.TemporaryDirectory() as tmp:
        region = os.path.join(tmp, "region")
        done = cli("synth", "--size", "64", "--seed", "3", "--bands", "--cv", "kphi=0.25", "--cv", "c=0.25",
                   "-o", region)
        check(done.returncode == 0, f"synth writes the region with parameter bands {done.stderr.strip()}")
        vehicle_path = os.path.join(tmp, "rover.toml")  # a rigid wheel keeps the direct answers quick
        with open(vehicle_path, "w") as f:
            f.write('[model]\nstage = "full"\npneumatic = false\n[map]\nslip = 0.2\n')
        vehicle = tmap.read_vehicle(vehicle_path)
        vehicles(tmp)
        band_map(tmp, region, vehicle_path, vehicle)
        class_samples(tmp, region, vehicle_path, vehicle)
        bad_values(tmp, region)
    return finish("maps samples")


if __name__ == "__main__":  # Dask's worker processes import this file again
    sys.exit(main())
