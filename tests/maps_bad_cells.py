"""Bad cells are the cells' status, not the map's error: an elevation of
inf or 1e308 makes its cell and the neighbours whose slope reads it nodata;
a soil band value in range that the contact cannot resolve (kphi = 1e308)
makes its cell no-go with reason bad soil (4).  The other cells keep the
answers of the same map without the bad cells."""
import os
import sys
import tempfile

import numpy as np
import rasterio

from checks import check, finish
from maps_common import cli

from terratyre.map import synthesize


def main():
    with tempfile.TemporaryDirectory() as folder:
        synthesize(24, 7, folder, bands=True)
        dem, params = os.path.join(folder, "dem.tif"), os.path.join(folder, "params.tif")
        run = ["run", "--base", "LETE sand", "--serial", "-q", "--no-gradeability"]
        done = cli(*run, "--soil", params, "--dem", dem, "-o", os.path.join(folder, "good.tif"))
        check(done.returncode == 0, f"the map without bad cells: {done.stderr.strip()}")
        with rasterio.open(dem) as src:
            profile, z = src.profile, src.read(1)
        z[5, 5], z[12, 18] = np.inf, 1e308
        bad_dem = os.path.join(folder, "bad_dem.tif")
        with rasterio.open(bad_dem, "w", **profile) as dst:
            dst.write(z, 1)
        with rasterio.open(params) as src:
            profile, bands, names = src.profile, src.read(), src.descriptions
        k = names.index("kphi")
        bands[k, 20, 3] = 1e308
        bad_params = os.path.join(folder, "bad_params.tif")
        with rasterio.open(bad_params, "w", **profile) as dst:
            dst.write(bands)
            for i, name in enumerate(names):
                dst.set_band_description(i + 1, name)
        done = cli(*run, "--soil", bad_params, "--dem", bad_dem, "-o", os.path.join(folder, "bad.tif"))
        check(done.returncode == 0, f"the map with bad cells completes: {done.stderr.strip()}")
        if done.returncode != 0:
            return finish("map bad cells")
        with rasterio.open(os.path.join(folder, "good.tif")) as g, rasterio.open(os.path.join(folder, "bad.tif")) as b:
            good, bad, nodata = g.read(), b.read(), g.nodata
        near = np.zeros(good.shape[1:], dtype=bool)
        for r, c in ((5, 5), (12, 18)):
            near[max(r - 1, 0):r + 2, max(c - 1, 0):c + 2] = True
        check(bool((bad[:, 5, 5] == nodata).all() and (bad[:, 12, 18] == nodata).all()),
              f"a cell of elevation inf or 1e308 is nodata in every band ({bad[:, 5, 5]}, {bad[:, 12, 18]})")
        check(bad[1, 20, 3] == 4 and bad[0, 20, 3] == 0, f"a cell of kphi = 1e308 is no-go, reason bad soil "
              f"(go {bad[0, 20, 3]}, reason {bad[1, 20, 3]})")
        others = ~near
        others[20, 3] = False
        check(bool((bad[:, others] == good[:, others]).all()), "every other cell keeps its answer to the last bit")
    return finish("map bad cells")


if __name__ == "__main__":
    sys.exit(main())
