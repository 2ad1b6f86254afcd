"""A mobility map over a soil-class raster (and an elevation raster): tiles
as tasks on a dask.distributed client (a LocalCluster, or a scheduler's
address), or serially; written tile by tile in a fixed order, so the file
is the same bytes whatever ran it."""
import json
import os
import sys
import tomllib

import numpy as np

import terratyre as tt

from .cells import BANDS, NODATA, REASON_GO, evaluate_tile

QUARTER_CAR_WEIGHT = (500.0 + 60.0) * 9.81


class MapError(tt.InputError):
    """A map's inputs do not fit together (rasters, classes, vehicle)."""


def read_classes(path):
    """classes.toml: [[class]] code = N, terrain = "library name" (or file = a terrain file)."""
    try:
        with open(path, "rb") as f:
            doc = tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise MapError(f"{path}: {e}") from None
    table = {}
    for i, entry in enumerate(doc.get("class", [])):
        code, name = entry.get("code"), entry.get("terrain")
        if not isinstance(code, int) or not (1 <= code <= 65535) or not isinstance(name, str):
            raise MapError(f"{path}: class {i + 1} needs code = 1..65535 and terrain = \"name\"")
        if code in table:
            raise MapError(f"{path}: code {code} is given twice")
        file = entry.get("file")
        if file is not None and not os.path.isabs(file):
            file = os.path.join(os.path.dirname(os.path.abspath(path)), file)
        try:
            table[code] = tt.Terrain.library(name, file)
        except tt.InputError as e:
            raise MapError(f"{path}: class {code}: {e}") from None
    if not table:
        raise MapError(f"{path}: no [[class]] entries")
    return table


def read_vehicle(path):
    """The vehicle: a scenario file's [tyre], [model] and [vehicle] (the
    weight on one wheel is (body_mass + wheel_mass) g), and [map] slip (the
    stated slip, default 0.2) and slip_max (default 0.9).  None: the
    report's quarter car on the default tyre, stage full."""
    doc = {}
    if path:
        try:
            with open(path, "rb") as f:
                doc = tomllib.load(f)
        except (OSError, tomllib.TOMLDecodeError) as e:
            raise MapError(f"{path}: {e}") from None
    veh = doc.get("vehicle", {})
    weight = (veh.get("body_mass", 500.0) + veh.get("wheel_mass", 60.0)) * veh.get("gravity", 9.81)
    model = dict(doc.get("model", {}))
    stage = model.pop("stage", "full")
    settings = doc.get("map", {})
    return {"tyre": tt.Tyre(**doc.get("tyre", {})), "model": tt.Model(stage, **model), "weight": float(weight),
            "slip": float(settings.get("slip", 0.2)), "slip_max": float(settings.get("slip_max", 0.9))}


def _check_aligned(soil, dem):
    for what, a, b in (("CRS", soil.crs, dem.crs), ("transform", soil.transform, dem.transform),
                       ("size", (soil.width, soil.height), (dem.width, dem.height))):
        if a != b:
            raise MapError(f"the soil and elevation rasters do not align: {what} {a} against {b}")


def _windows(height, width, tile):
    return [(r, c, min(tile, height - r), min(tile, width - c)) for r in range(0, height, tile)
            for c in range(0, width, tile)]


def _progress(done, total, quiet):
    if not quiet and sys.stderr.isatty():
        sys.stderr.write(f"\rterratyre map: {done}/{total} tiles")
        if done == total:
            sys.stderr.write("\n")


def _results(tasks, mode, workers, scheduler, quiet):
    """The tiles' results in task order: serially, or on dask.distributed
    (every tile retried by Dask if its worker dies)."""
    if mode == "serial":
        for k, task in enumerate(tasks):
            yield evaluate_tile(task)
            _progress(k + 1, len(tasks), quiet)
        return
    from dask.distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        futures = [client.submit(evaluate_tile, task, retries=3, pure=False) for task in tasks]
        index = {f.key: k for k, f in enumerate(futures)}
        ready, nxt, done = {}, 0, 0
        for future in as_completed(futures):
            ready[index[future.key]] = future.result()
            future.release()
            done += 1
            _progress(done, len(tasks), quiet)
            while nxt in ready:  # in order: the file's bytes do not depend on who finished first
                yield ready.pop(nxt)
                nxt += 1
    finally:
        client.close()
        if cluster:
            cluster.close()


def _write(tmp, profile, tasks, soil_path, counts, mode, workers, scheduler, quiet):
    """The tiles into the map file in task order, counting passable cells per class."""
    import rasterio
    from rasterio.windows import Window

    with rasterio.open(tmp, "w", **profile) as dst, rasterio.open(soil_path) as soil:
        for k, (name, description) in enumerate(BANDS):
            dst.set_band_description(k + 1, f"{name}: {description}")
        for (row, col, h, w), bands in _results(tasks, mode, workers, scheduler, quiet):
            dst.write(bands, window=Window(col, row, w, h))
            codes = soil.read(1, window=Window(col, row, w, h))
            valid = bands[0] != NODATA
            for code in np.unique(codes[valid]):
                cells = valid & (codes == code)
                counts[int(code)][0] += int((bands[0][cells] == 1).sum())
                counts[int(code)][1] += int(cells.sum())


def run_map(soil_path, classes_path, out_path, dem_path=None, vehicle_path=None, mode="serial", workers=None,
            scheduler=None, tile=256, heading=None, slope_bin=None, quiet=False):
    """Writes the map (GeoTIFF, len(BANDS) float64 bands, nodata -9999),
    OUT.png (a quick-look) and OUT.json (a summary); returns the summary."""
    import rasterio

    classes = read_classes(classes_path)
    vehicle = read_vehicle(vehicle_path)
    with rasterio.open(soil_path) as soil:
        profile = soil.profile
        if dem_path:
            with rasterio.open(dem_path) as dem:
                _check_aligned(soil, dem)
        height, width = soil.height, soil.width
    # each soil's own answers once: its gradeability and level-ground pull
    table = {}
    for code, terrain in classes.items():
        g = tt.gradeability(terrain, vehicle["tyre"], vehicle["model"], weight=vehicle["weight"],
                            slip_max=vehicle["slip_max"])
        table[code] = (terrain, g)
    options = {"heading": heading, "slope_bin": slope_bin}
    tasks = [(soil_path, dem_path, w, table, vehicle, options) for w in _windows(height, width, tile)]
    profile.update(driver="GTiff", dtype="float64", count=len(BANDS), nodata=NODATA, tiled=True,
                   blockxsize=min(256, max(16, tile - tile % 16)), blockysize=min(256, max(16, tile - tile % 16)),
                   compress="deflate")
    counts = {code: [0, 0] for code in classes}  # passable, valid
    tmp = out_path + ".part"
    try:
        _write(tmp, profile, tasks, soil_path, counts, mode, workers, scheduler, quiet)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)  # no partial map left behind
        raise
    os.replace(tmp, out_path)  # complete or absent
    passable = sum(c[0] for c in counts.values())
    valid = sum(c[1] for c in counts.values())
    summary = {"map": os.path.basename(out_path), "cells": height * width, "valid_cells": valid,
               "passable_fraction": passable / valid if valid else 0.0,
               "by_class": {str(code): {"terrain": classes[code].name, "cells": c[1],
                                        "passable_fraction": c[0] / c[1] if c[1] else 0.0,
                                        "gradeability_deg": table[code][1]["slope_deg"]}
                            for code, c in counts.items()},
               "vehicle": {"weight_N": vehicle["weight"], "slip": vehicle["slip"], "model": repr(vehicle["model"])},
               "bands": [f"{n}: {d}" for n, d in BANDS]}
    with open(out_path + ".json", "w") as f:
        json.dump(summary, f, indent=1)
    from .quicklook import quicklook

    quicklook(out_path, out_path + ".png", summary)
    return summary


__all__ = ["run_map", "read_classes", "read_vehicle", "MapError", "REASON_GO"]
