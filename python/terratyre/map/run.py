"""A mobility map over a soil raster, class codes or parameter bands (and an
elevation raster): tiles as tasks on a dask.distributed client (a
LocalCluster, or a scheduler's address), or serially; written tile by tile
in a fixed order, so the file is the same bytes whatever ran it."""
import json
import math
import os
import sys
import tomllib

import numpy as np

import terratyre as tt

from .._optional import need

from .cells import GDAL_CACHE_MB, NODATA, REASON_GO, band_list, dem_units, evaluate_tile, pixel_metres
from .output import OutputError, Writer, check_outputs


MAX_CELLS = 10 ** 8  # a 10 m map of 100 km x 100 km; larger with --allow-large


class MapError(tt.InputError):
    """A map's inputs do not fit together (rasters, classes, vehicle)."""


def _table(doc, key, where):
    """doc[key] as a table ({} when absent); a value of another shape is
    refused naming the file and the key."""
    value = doc.get(key, {})
    if not isinstance(value, dict):
        raise MapError(f"{where}: {key} = {value!r:.60} must be a table ([{key}] with keys below it)")
    return value


CLASS_KEYS = ("code", "terrain", "file", "cv")


def _at(path, text, key, block=None):
    """path:line where key is set (or its table opens): in the block-th
    [[class]] table (from 0), or with block None at the top level; the path
    alone where no line says it."""
    table, classes = None, -1
    for number, line in enumerate(text.splitlines(), 1):
        s = line.strip()
        if s.startswith("["):
            if block is None and s.strip("[]").strip() == key:
                return f"{path}:{number}"
            classes += s.startswith("[[class]]")
            table = classes if s.startswith("[[class]]") else "other"
        elif table == block and "=" in s and s.split("=", 1)[0].strip().strip('"') == key:
            return f"{path}:{number}"
    return path


def read_classes(path):
    """classes.toml: [[class]] code = N, terrain = "library name" (or file =
    a terrain file), and optionally cv = {KEY = coefficient of variation}
    for the soil values that scatter.  Returns code -> (Terrain, cv dict).
    A key it does not know is refused at file:line."""
    try:
        with open(path, "rb") as f:
            raw = f.read()
        doc = tomllib.loads(raw.decode("utf-8"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as e:
        raise MapError(f"{path}: {e}") from None
    text = raw.decode("utf-8")
    for key in doc:
        if key != "class":
            raise MapError(f"{_at(path, text, key)}: unknown key {key} (a classes file holds [[class]] tables)")
    table = {}
    entries = doc.get("class", [])
    if not isinstance(entries, list) or not all(isinstance(e, dict) for e in entries):
        raise MapError(f"{path}: class = {entries!r:.60} must be [[class]] tables (code = N, terrain = \"name\")")
    for i, entry in enumerate(entries):
        for key in entry:
            if key not in CLASS_KEYS:
                raise MapError(f"{_at(path, text, key, i)}: unknown key {key} in [[class]] {i + 1} "
                               f"(allowed: {', '.join(CLASS_KEYS)})")
        code, name = entry.get("code"), entry.get("terrain")
        if not isinstance(code, int) or not (1 <= code <= 65535) or not isinstance(name, str):
            raise MapError(f"{path}: class {i + 1} needs code = 1..65535 and terrain = \"name\"")
        if code in table:
            raise MapError(f"{path}: code {code} is given twice")
        file = entry.get("file")
        if file is not None and not os.path.isabs(file):
            file = os.path.join(os.path.dirname(os.path.abspath(path)), file)
        try:
            terrain = tt.Terrain.library(name, file)
        except tt.InputError as e:
            raise MapError(f"{path}: class {code}: {e}") from None
        table[code] = (terrain, _read_cv(entry.get("cv", {}), terrain, f"{path}: class {code}"))
    if not table:
        raise MapError(f"{path}: no [[class]] entries")
    return table


def _read_cv(cv, terrain, where):
    if not isinstance(cv, dict):
        raise MapError(f"{where}: cv must be a table, cv = {{kphi = 0.2}}")
    for key, value in cv.items():
        if key not in terrain.values:
            raise MapError(f"{where}: cv names {key!r}, which {terrain.name} does not give "
                           f"(it gives {', '.join(terrain.values)})")
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not (0 <= value <= 10):
            raise MapError(f"{where}: cv {key} = {value!r}: a coefficient of variation from 0 to 10")
    return {k: float(v) for k, v in cv.items() if v > 0}


def _number(table, key, default, where):
    value = table.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise MapError(f"{where}: {key} = {value!r} must be a number")
    return float(value)


def _wheel_weight(doc, where):
    """The weight on one wheel [N]: [map] load; or [map] mass [kg] of the
    whole vehicle on [map] wheels (default 4); or the quarter car's
    (body_mass + wheel_mass) g of [vehicle]."""
    veh, settings = _table(doc, "vehicle", where), _table(doc, "map", where)
    gravity = _number(veh, "gravity", 9.81, f"{where} [vehicle]")
    if "load" in settings:
        weight, what = _number(settings, "load", 0, f"{where} [map]"), "[map] load"
    elif "mass" in settings:
        wheels = settings.get("wheels", 4)
        if isinstance(wheels, bool) or not isinstance(wheels, int) or not (1 <= wheels <= 64):
            raise MapError(f"{where}: [map] wheels = {wheels!r}: a whole number of wheels from 1 to 64")
        weight, what = _number(settings, "mass", 0, f"{where} [map]") * gravity / wheels, "[map] mass g / wheels"
    else:
        weight = (_number(veh, "body_mass", 500.0, f"{where} [vehicle]") +
                  _number(veh, "wheel_mass", 60.0, f"{where} [vehicle]")) * gravity
        what = "(body_mass + wheel_mass) gravity of [vehicle]"
    if not (weight > 0 and math.isfinite(weight)):
        raise MapError(f"{where}: the weight on one wheel, {what}, is {weight} N: it must be positive")
    return weight


def read_vehicle(path):
    """The vehicle: a scenario file's [tyre], [model], the weight on one
    wheel (_wheel_weight), and [map] slip (the stated slip, default 0.2) and
    slip_max (default 0.9).  None: the report's quarter car on the default
    tyre, stage full."""
    doc = {}
    if path:
        # the C scenario reader first, as `terratyre check` reads it: an
        # unknown key or section, or a value out of range, at file:line
        try:
            tt._native.check_scenario(*tt._scenario_args(path, None))
        except tt.InputError as e:
            raise MapError(str(e) if str(e).startswith(path) else f"{path}: {e}") from None
        try:
            with open(path, "rb") as f:
                doc = tomllib.load(f)
        except (OSError, tomllib.TOMLDecodeError) as e:
            raise MapError(f"{path}: {e}") from None
    where = path or "the default vehicle"
    weight = _wheel_weight(doc, where)
    model = dict(_table(doc, "model", where))
    stage = model.pop("stage", "full")
    settings = _table(doc, "map", where)
    slip = _number(settings, "slip", 0.2, f"{where} [map]")
    slip_max = _number(settings, "slip_max", 0.9, f"{where} [map]")
    if not (0 < slip_max < 1 and 0 <= slip <= slip_max):
        raise MapError(f"{where}: [map] slip = {slip} and slip_max = {slip_max}: need 0 <= slip <= slip_max < 1")
    try:
        tyre, model = tt.Tyre(**_table(doc, "tyre", where)), tt.Model(stage, **model)
    except tt.InputError as e:
        raise MapError(f"{where}: [tyre] or [model]: {e}") from None
    return {"tyre": tyre, "model": model, "weight": weight, "slip": slip, "slip_max": slip_max}


def read_soil(path, classes_path, base_name):
    """The soil raster's kind: band 1 of class codes (with --classes), or
    parameter bands, each described by a terrain value's key or cv_KEY
    (with --base, the terrain that gives the law and the other values)."""
    rasterio = need("rasterio", "the map tool")

    if not os.path.isfile(path):
        raise MapError(f"--soil {path!r}: no such file")
    keys = {p["key"] for p in tt._native.tables()["terrain"]}
    with rasterio.open(path) as src:
        names = [d or "" for d in src.descriptions]
        dtype = src.dtypes[0]
    repeated = sorted({n for n in names if n and names.count(n) > 1})
    if repeated:
        raise MapError(f"{path}: bands {[i + 1 for i, n in enumerate(names) if n in repeated]} are all described "
                       f"{repeated[0]!r}: each value is one band")
    named = [n for n in names if n in keys or (n.startswith("cv_") and n[3:] in keys)]
    if not named:
        if classes_path is None:
            raise MapError(f"{path}: the bands name no terrain values ({', '.join(names) or 'none'}), so it is "
                           f"a class raster, and that needs --classes")
        if not np.issubdtype(np.dtype(dtype), np.integer):
            raise MapError(f"{path}: a class raster holds whole-number codes, but band 1 is {dtype} "
                           f"(an elevation raster given as --soil?)")
        return {"kind": "classes", "path": path, "classes": read_classes(classes_path)}
    if len(named) != len(names):
        raise MapError(f"{path}: bands {[n for n in names if n not in named]} are not terrain values "
                       f"(known: {', '.join(sorted(keys))}, or cv_KEY)")
    if base_name is None:
        raise MapError(f"{path} has parameter bands ({', '.join(names)}): --base TERRAIN gives the law and the "
                       f"other values")
    base = tt.Terrain.library(base_name)
    for n in names:
        k = n[3:] if n.startswith("cv_") else n
        if n.startswith("cv_") and k not in base.values and k not in names:
            raise MapError(f"{path}: band {n}: {k} is neither a band nor a value of {base.name}")
    return {"kind": "bands", "path": path, "bands": {n: i + 1 for i, n in enumerate(names)}, "base": base}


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
    distributed = need("dask.distributed", "the map tool with Dask (--serial runs without it)")
    Client, LocalCluster, as_completed = distributed.Client, distributed.LocalCluster, distributed.as_completed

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


def _write(tmp, profile, tasks, bands, counts, codes_path, mode, workers, scheduler, quiet):
    """The tiles into the map file in task order, counting passable cells
    (per class when codes_path is the class raster; key 0 otherwise)."""
    rasterio = need("rasterio", "the map tool")
    from rasterio.windows import Window

    with rasterio.open(tmp, "w", **profile) as dst:
        soil = rasterio.open(codes_path) if codes_path else None
        try:
            for k, (name, description) in enumerate(bands):
                dst.set_band_description(k + 1, f"{name}: {description}")
            for (row, col, h, w), values in _results(tasks, mode, workers, scheduler, quiet):
                dst.write(values, window=Window(col, row, w, h))
                valid = values[0] != NODATA
                codes = soil.read(1, window=Window(col, row, w, h)) if soil else np.zeros((h, w), dtype=int)
                for code in np.unique(codes[valid]):
                    cells = valid & (codes == code)
                    counts[int(code)][0] += int((values[0][cells] == 1).sum())
                    counts[int(code)][1] += int(cells.sum())
                    if len(bands) > 7:  # the expected passable cells: the sum of p_go
                        counts[int(code)][2] += float(values[7][cells].sum())
        finally:
            if soil:
                soil.close()


def _summary(out_path, shape, soil, table, counts, vehicle, bands, spread):
    passable = sum(c[0] for c in counts.values())
    valid = sum(c[1] for c in counts.values())
    summary = {"map": os.path.basename(out_path), "cells": shape[0] * shape[1], "valid_cells": valid,
               "passable_fraction": passable / valid if valid else 0.0, "soil": soil["kind"],
               "vehicle": {"weight_N": vehicle["weight"], "slip": vehicle["slip"], "model": repr(vehicle["model"])},
               "bands": [f"{n}: {d}" for n, d in bands]}
    if soil["kind"] == "classes":
        summary["by_class"] = {str(code): {"terrain": table[code][0].name, "cells": c[1],
                                           "passable_fraction": c[0] / c[1] if c[1] else 0.0,
                                           "gradeability_deg": table[code][1]["slope_deg"],
                                           "cv": table[code][2],
                                           **({"expected_passable_fraction": c[2] / c[1] if c[1] else 0.0}
                                              if spread else {})}
                               for code, c in counts.items()}
    else:
        summary["base_terrain"] = soil["base"].name
    if spread:
        summary["samples"] = dict(spread)
        summary["expected_passable_fraction"] = sum(c[2] for c in counts.values()) / valid if valid else 0.0
    return summary


def run_map(soil_path, classes_path, out_path, dem_path=None, vehicle_path=None, mode="serial", workers=None,
            scheduler=None, tile=256, heading=None, slope_bin=None, quiet=False, base=None, samples=None, seed=1,
            distribution="lognormal", gradeability=True, allow_large=False, flat=False):
    """Writes the map (GeoTIFF of float64 bands, nodata -9999), OUT.png (a
    quick-look) and OUT.json (a summary); returns the summary.  samples:
    the soil samples per cell where values scatter (cv in the classes table,
    or cv_KEY bands), drawn from (seed, cell, sample)."""
    rasterio = need("rasterio", "the map tool")

    with rasterio.Env(GDAL_CACHEMAX=GDAL_CACHE_MB):
        return _run_map(soil_path, classes_path, out_path, dem_path, vehicle_path, mode, workers, scheduler, tile,
                        heading, slope_bin, quiet, base, samples, seed, distribution, gradeability, allow_large,
                        flat)


def _run_map(soil_path, classes_path, out_path, dem_path, vehicle_path, mode, workers, scheduler, tile, heading,
             slope_bin, quiet, base, samples, seed, distribution, gradeability, allow_large, flat):
    rasterio = need("rasterio", "the map tool")

    if (dem_path is None) == (not flat):
        raise MapError("give the elevation raster (--dem DEM.tif) or say the ground is level (--flat), one of them")
    if heading is not None and not math.isfinite(heading):
        raise MapError(f"--heading {heading}: a direction of travel in compass degrees, a finite number")

    outputs = (out_path, out_path + ".json", out_path + ".png")
    try:
        check_outputs(outputs, {"--soil raster": soil_path, "--classes file": classes_path, "--dem raster": dem_path,
                                "--vehicle file": vehicle_path})
    except OutputError as e:
        raise MapError(f"-o {out_path}: {e}") from None
    soil = read_soil(soil_path, classes_path, base)
    vehicle = read_vehicle(vehicle_path)
    if distribution not in ("lognormal", "normal"):
        raise MapError(f"--distribution {distribution}: lognormal or normal")
    spread = {"samples": int(samples), "seed": int(seed), "lognormal": distribution == "lognormal"} if samples else None
    with rasterio.open(soil_path) as src:
        profile = src.profile
        ground = "level (--flat)"
        if dem_path:
            with rasterio.open(dem_path) as dem:
                _check_aligned(src, dem)
                try:
                    ground = dem_units(dem.crs)
                    pixel_metres(dem.transform, dem.crs, 0, 1)
                except ValueError as e:
                    raise MapError(f"--dem {dem_path}: {e}") from None
        height, width = src.height, src.width
    if height * width > MAX_CELLS and not allow_large:
        raise MapError(f"{soil_path} declares {height} x {width} = {height * width:.4g} cells, more than the "
                       f"{MAX_CELLS:.0e} the map tool computes without --allow-large (add it to run anyway)")
    table = {}
    if soil["kind"] == "classes":  # each soil's own answers once: its gradeability and level-ground pull
        for code, (terrain, cv) in soil["classes"].items():
            g = tt.gradeability(terrain, vehicle["tyre"], vehicle["model"], weight=vehicle["weight"],
                                slip_max=vehicle["slip_max"])
            table[code] = (terrain, g, cv)
        spec = {"kind": "classes", "path": soil_path, "table": table}
    else:
        spec = dict(soil)
    bands = band_list(spread)
    options = {"heading": heading, "slope_bin": slope_bin, "spread": spread, "width": width,
               "gradeability": gradeability}
    tasks = [(spec, dem_path, w, vehicle, options) for w in _windows(height, width, tile)]
    block = min(256, max(16, tile - tile % 16))
    profile.update(driver="GTiff", dtype="float64", count=len(bands), nodata=NODATA, tiled=True, blockxsize=block,
                   blockysize=block, compress="deflate")
    counts = {code: [0, 0, 0.0] for code in table} if table else {0: [0, 0, 0.0]}  # passable, valid, sum of p_go
    from .quicklook import quicklook

    with Writer() as files:  # each file complete or absent; no temporary left on an error or a signal
        tmp = files.temporary(out_path)
        _write(tmp, profile, tasks, bands, counts, soil_path if table else None, mode, workers, scheduler, quiet)
        files.commit(tmp)
        summary = _summary(out_path, (height, width), soil, table, counts, vehicle, bands, spread)
        summary["ground"] = ground
        tmp = files.temporary(out_path + ".json")
        with open(tmp, "w") as f:
            json.dump(summary, f, indent=1)
        files.commit(tmp)
        tmp = files.temporary(out_path + ".png")
        quicklook(out_path, tmp, summary)
        files.commit(tmp)
    return summary


__all__ = ["run_map", "read_classes", "read_soil", "read_vehicle", "MapError", "REASON_GO"]
