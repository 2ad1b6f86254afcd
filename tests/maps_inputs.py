"""Map inputs that once gave a wrong map with exit status 0:

- an elevation raster in geographic coordinates (EPSG:4326, degrees) had
  its degrees taken as metres (a 0.05 deg plane read 3.8-89 deg); the
  ground truth here is the same plane laid out in UTM metres by PROJ
  (rasterio.warp), not by the map tool's own conversion;
- a projected CRS in US survey feet had its feet taken as metres;
- no --dem meant flat ground without a word (now --dem or --flat);
- --heading nan made every cell nodata;
- two bands described kc used the last one;
- a negative cv_KEY cell was taken as no scatter (now the cell is nodata)."""
import json
import math
import os
import sys
import tempfile

import numpy as np
import rasterio
from rasterio.transform import from_origin
from rasterio.warp import transform as warp

from checks import check, finish
from maps_common import cli

CLASSES = '[[class]]\ncode = 1\nterrain = "LETE sand"\n'


def write(path, data, crs, transform, nodata=None, names=None):
    data = data[None] if data.ndim == 2 else data
    with rasterio.open(path, "w", driver="GTiff", height=data.shape[1], width=data.shape[2], count=data.shape[0],
                       dtype=data.dtype, crs=crs, transform=transform, nodata=nodata) as dst:
        dst.write(data)
        for i, name in enumerate(names or []):
            dst.set_band_description(i + 1, name)


def plane_map(tmp, name, crs, transform, heights):
    """The map of one soil over the elevation heights; its slope band."""
    soil, dem, out = (os.path.join(tmp, f"{name}_{k}.tif") for k in ("soil", "dem", "map"))
    write(soil, np.ones(heights.shape, dtype=np.uint8), crs, transform, nodata=0)
    write(dem, heights, crs, transform)
    classes = os.path.join(tmp, "classes.toml")
    with open(classes, "w") as f:
        f.write(CLASSES)
    done = cli("run", "--soil", soil, "--classes", classes, "--dem", dem, "--heading", "90", "-o", out, "--serial",
               "-q", "--no-gradeability")
    if done.returncode != 0:
        return None, done.stderr
    with rasterio.open(out) as m:
        slope = m.read(7)[1:-1, 1:-1]
    return slope, json.load(open(out + ".json"))["ground"]


def main():
    with tempfile.TemporaryDirectory() as tmp:
        # ---- geographic: 0.0001 deg pixels at 45 N, a plane rising 0.05 deg eastward ----
        n, step, alpha = 24, 1e-4, 0.05
        lon = 3.0 + step * (np.arange(n) + 0.5)
        lat = 45.0 + step * n - step * (np.arange(n) + 0.5)
        grid_lon, grid_lat = np.meshgrid(lon, lat)
        east, _ = warp("EPSG:4326", "EPSG:32631", grid_lon.ravel(), grid_lat.ravel())  # UTM 31N, metres
        east = np.asarray(east).reshape(n, n) / 0.9996  # the zone's scale factor on its central meridian
        heights = 100.0 + math.tan(math.radians(alpha)) * (east - east.min())
        slope, ground = plane_map(tmp, "geo", "EPSG:4326", from_origin(3.0, 45.0 + step * n, step, step), heights)
        read = f"{slope.min():.6f}..{slope.max():.6f} deg" if slope is not None else ground
        check(slope is not None and np.allclose(slope, alpha, rtol=2e-3),
              f"a DEM in EPSG:4326 gives the plane's {alpha} deg slope (read {read}); ground: {ground}")
        # ---- projected in US survey feet: 10 ft pixels, 1 ft up per pixel eastward (5.71 deg) ----
        foot = 1200.0 / 3937.0
        heights = 100.0 + foot * np.tile(np.arange(n, dtype=float), (n, 1))
        slope, ground = plane_map(tmp, "feet", "EPSG:2227", from_origin(6e6, 2e6, 10.0, 10.0), heights)
        want = math.degrees(math.atan(0.1))
        check(slope is not None and np.allclose(slope, want, rtol=1e-9),
              f"a DEM in US survey feet gives atan(0.1) = {want:.4f} deg: {ground}")
        # ---- what is refused by name ----
        soil, classes = os.path.join(tmp, "feet_soil.tif"), os.path.join(tmp, "classes.toml")
        out = os.path.join(tmp, "refused.tif")
        done = cli("run", "--soil", soil, "--classes", classes, "-o", out, "--serial", "-q")
        check(done.returncode == 2 and "--dem" in done.stderr and "--flat" in done.stderr,
              f"a map without --dem or --flat is refused: {done.stderr.strip()[-160:]}")
        done = cli("run", "--soil", soil, "--classes", classes, "--flat", "--heading", "nan", "-o", out, "--serial")
        check(done.returncode == 2 and "--heading nan" in done.stderr, f"--heading nan: {done.stderr.strip()}")
        done = cli("run", "--soil", soil, "--classes", classes, "--flat", "-o", out, "--serial", "-q")
        check(done.returncode == 0 and json.load(open(out + ".json"))["ground"] == "level (--flat)",
              "--flat is said in the summary")
        params = os.path.join(tmp, "twice.tif")
        kc = np.full((2, 8, 8), 1e4)
        write(params, kc, "EPSG:32633", from_origin(0, 80, 10, 10), names=["kc", "kc"])
        done = cli("run", "--soil", params, "--base", "LETE sand", "--flat", "-o", out, "--serial")
        check(done.returncode == 2 and "described 'kc'" in done.stderr, f"two bands of kc: {done.stderr.strip()}")
        # ---- a negative coefficient of variation: that cell is nodata ----
        cv = os.path.join(tmp, "cv.tif")
        values = np.stack([np.full((8, 8), 5.3e6), np.full((8, 8), 0.2)])
        values[1, 3, 4] = -0.2
        write(cv, values, "EPSG:32633", from_origin(0, 80, 10, 10), names=["kphi", "cv_kphi"])
        done = cli("run", "--soil", cv, "--base", "LETE sand", "--flat", "--samples", "4", "-o", out, "--serial",
                   "-q", "--no-gradeability")
        ok = done.returncode == 0
        if ok:
            with rasterio.open(out) as m:
                b = m.read()
            ok = (b[:, 3, 4] == m.nodata).all() and (b[0][np.arange(8) != 3] != m.nodata).all()
        check(ok, f"a negative cv_kphi makes its cell nodata, not unscattered {done.stderr.strip()[-200:]}")
    return finish("map inputs")


if __name__ == "__main__":
    sys.exit(main())
