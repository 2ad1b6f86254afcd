"""A synthetic region for the mobility maps: patches of library soils, a
hill and a river valley of wet clay, at any size, from a seed; no downloads.

    soil.tif      class codes (uint8, 0 = nodata along the border of the lake)
    dem.tif       elevation [m] (float64)
    classes.toml  code -> library terrain
    params.tif    (with bands=True) the same soils as Bekker parameter
                  bands n, kc, kphi, c, phi, K [SI] that vary smoothly within
                  each patch, and cv_KEY bands (cv) on the river valley; run
                  it with --base "LETE sand"
"""
import os

import numpy as np

# code: library terrain (the river valley's wet clay is code 5)
CLASSES = {1: "LETE sand", 2: "Sandy loam 4", 3: "Dry sand", 4: "Compact sand", 5: "Heavy clay 1"}
PIXEL = 10.0  # [m]
CRS = "EPSG:32633"


def _smooth_field(rng, n, scale, count):
    """Sum of random Gaussian blobs: a smooth field on an n x n grid."""
    y, x = np.mgrid[0:n, 0:n] / n
    f = np.zeros((n, n))
    for _ in range(count):
        cx, cy, w = rng.random(), rng.random(), scale * (0.5 + rng.random())
        f += rng.standard_normal() * np.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (2 * w * w))
    return f


BAND_KEYS = ("n", "kc", "kphi", "c", "phi", "K")
BAND_SPREAD = 0.15  # the parameters' smooth variation within a patch: exp(0.15 f), f of unit scatter


def _parameter_bands(rng, codes, cv, path, common):
    """params.tif: each cell's class values (Compact sand, a Wong-Reece soil,
    takes LETE sand's Bekker values) times a smooth field per value."""
    import rasterio

    import terratyre as tt

    n = codes.shape[0]
    bekker = {code: tt.Terrain.library(name if code != 4 else "LETE sand") for code, name in CLASSES.items()}
    names = list(BAND_KEYS) + [f"cv_{k}" for k in cv]
    with rasterio.open(path, "w", dtype="float64", nodata=-9999.0, **dict(common, count=len(names))) as dst:
        for b, key in enumerate(BAND_KEYS):
            f = _smooth_field(rng, n, 0.1, 10)
            f /= max(f.std(), 1e-12)
            base = np.zeros(codes.shape)
            for code, t in bekker.items():
                base[codes == code] = t.values[key]
            dst.write(np.where(codes == 0, -9999.0, base * np.exp(BAND_SPREAD * f)), b + 1)
            dst.set_band_description(b + 1, key)
        for b, (key, value) in enumerate(cv.items(), start=len(BAND_KEYS) + 1):
            dst.write(np.where(codes == 0, -9999.0, np.where(codes == 5, value, 0.0)), b)
            dst.set_band_description(b, f"cv_{key}")


def synthesize(size, seed, out_dir, bands=False, cv=None):
    """Writes soil.tif, dem.tif and classes.toml (and with bands
    params.tif) into out_dir; returns their paths."""
    import rasterio
    from rasterio.transform import from_origin

    unknown = [k for k in (cv or {}) if k not in BAND_KEYS or not (0 <= cv[k] <= 10)]
    if unknown:
        raise ValueError(f"--cv {unknown}: keys of {', '.join(BAND_KEYS)} with a coefficient of variation 0 to 10")
    if not (8 <= size <= 8192):  # the generator holds a few float64 fields of the whole region
        raise ValueError(f"--size {size}: a region of 8 to 8192 cells a side")
    rng = np.random.default_rng(seed)
    n = size
    y, x = np.mgrid[0:n, 0:n] / n
    # soils: four patch fields, the strongest wins
    fields = np.stack([_smooth_field(rng, n, 0.12, 12) for _ in range(4)])
    codes = (np.argmax(fields, axis=0) + 1).astype(np.uint8)
    # a river valley of wet clay winding across
    centre = 0.5 + 0.15 * np.sin(2 * np.pi * (x * 1.5 + rng.random()))
    valley = np.abs(y - centre)
    codes[valley < 0.04] = 5
    # a lake at one corner: nodata
    codes[((x - 0.9) ** 2 + (y - 0.1) ** 2) < 0.004] = 0
    # elevation [m]: a hill, the valley cut in, gentle noise, in proportion
    # to the region's width so that every size has the same slopes
    width = n * PIXEL
    hill = 0.1 * width * np.exp(-((x - 0.3) ** 2 + (y - 0.25) ** 2) / 0.02)
    dem = 100.0 + hill - 0.025 * width * np.exp(-valley ** 2 / 0.003) + 0.003 * width * _smooth_field(rng, n, 0.2, 8)
    os.makedirs(out_dir, exist_ok=True)
    transform = from_origin(500000.0, 5200000.0, PIXEL, PIXEL)
    common = dict(driver="GTiff", height=n, width=n, count=1, crs=CRS, transform=transform, tiled=True,
                  blockxsize=256 if n >= 256 else 16, blockysize=256 if n >= 256 else 16, compress="deflate")
    soil_path, dem_path = os.path.join(out_dir, "soil.tif"), os.path.join(out_dir, "dem.tif")
    with rasterio.open(soil_path, "w", dtype="uint8", nodata=0, **common) as dst:
        dst.write(codes, 1)
        dst.set_band_description(1, "soil class code (classes.toml)")
    with rasterio.open(dem_path, "w", dtype="float64", nodata=-9999.0, **common) as dst:
        dst.write(np.where(codes == 0, -9999.0, dem), 1)
        dst.set_band_description(1, "elevation [m]")
    classes_path = os.path.join(out_dir, "classes.toml")
    with open(classes_path, "w") as f:
        f.write("# soil class codes of soil.tif -> terratyre library terrains\n")
        for code, name in CLASSES.items():
            f.write(f'[[class]]\ncode = {code}\nterrain = "{name}"\n')
    if not bands:
        return soil_path, dem_path, classes_path
    params_path = os.path.join(out_dir, "params.tif")
    _parameter_bands(rng, codes, cv or {}, params_path, common)
    return soil_path, dem_path, classes_path, params_path
