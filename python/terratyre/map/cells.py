"""One tile of a mobility map: read its window of the soil (class codes or
parameter bands) and the elevation, evaluate the cells through the C
library (a class's distinct slopes once each; parameter bands and soil
samples cell by cell through terratyre/map_cell.h) and return the bands.  A pure
function of its inputs, so a tile gives the same bytes on any worker."""
import math
import warnings

import numpy as np

import terratyre as tt

from .._optional import need

from .. import _native

NODATA = -9999.0
# GDAL's block cache [MB]: its default, 5 % of the machine's memory, would
# hold the written blocks of a large map far beyond the tiles in flight
GDAL_CACHE_MB = 64
# band: (name, description), in the output's order (band 1 is always go)
BANDS = (
    ("go", "go = 1 / no-go = 0"),
    ("reason", "0 go, 1 immobilised at the stated slip, 2 too steep (no slip pulls the grade resistance), "
               "3 no pull at this load, 4 soil values out of range"),
    ("sinkage_m", "hub sinkage at the stated slip on the cell's slope [m]"),
    ("dp_over_w", "drawbar pull / weight at the stated slip on the cell's slope [-]"),
    ("max_dp_over_w", "largest drawbar pull / weight over slip on level ground [-]"),
    ("gradeability_deg", "steepest slope climbed at steady speed [deg]"),
    ("slope_deg", "the cell's slope along the heading (uphill positive), or the steepest [deg]"),
)
PERCENTILES = (5, 50, 95)
# appended when soil values scatter (--samples): over the samples of a cell
STOCHASTIC_BANDS = (("p_go", "probability of go over the soil samples (a cell without scatter: its go) [-]"),) + \
    tuple((f"sinkage_p{q}", f"{q}th percentile of the sinkage over the samples the soil carries [m]")
          for q in PERCENTILES) + \
    tuple((f"dp_over_w_p{q}", f"{q}th percentile of drawbar pull / weight over the samples the soil carries [-]")
          for q in PERCENTILES)
REASON_GO, REASON_IMMOBILISED, REASON_STEEP, REASON_NO_PULL, REASON_BAD_SOIL = 0, 1, 2, 3, 4


def band_list(stochastic):
    return BANDS + (STOCHASTIC_BANDS if stochastic else ())


MAX_ELEVATION = 1e5  # [m]; the deepest trench and the highest peak are within 11 km


WGS84_A, WGS84_E2 = 6378137.0, 6.69437999014e-3  # semi-major axis [m], first eccentricity squared


def pixel_metres(transform, crs, row0, rows):
    """The pixels' sizes on the ground [m] for the rows row0 .. row0 + rows:
    (along a row, as a column of per-row sizes; along a column, likewise).
    A projected CRS scales its units to metres; a geographic one (degrees,
    as SRTM and Copernicus DEMs come) turns them into metres on the WGS84
    ellipsoid at each row's latitude; a raster without a CRS is taken as
    metres.  A rotated or sheared grid is refused."""
    if transform.b != 0 or transform.d != 0:
        raise ValueError(f"the elevation raster's grid is rotated ({transform}): give it north-up")
    dx, dy = abs(transform.a), abs(transform.e)
    if crs is not None and crs.is_geographic:
        lat = np.radians(transform.f + transform.e * (row0 + np.arange(rows)[:, None] + 0.5))
        w = 1.0 - WGS84_E2 * np.sin(lat) ** 2
        meridian, normal = WGS84_A * (1 - WGS84_E2) / w ** 1.5, WGS84_A / np.sqrt(w)
        return np.radians(dx) * normal * np.cos(lat), np.radians(dy) * meridian
    factor = crs.linear_units_factor[1] if crs is not None else 1.0
    return np.full((rows, 1), dx * factor), np.full((rows, 1), dy * factor)


def dem_units(crs):
    """What the elevation raster's pixels are measured in, or a ValueError
    naming a CRS whose units cannot be turned into metres."""
    if crs is None:
        return "no CRS: pixels taken as metres"
    if crs.is_geographic:
        return f"{crs.to_string()}, geographic: degrees turned into metres on the WGS84 ellipsoid"
    try:
        name, factor = crs.linear_units_factor
    except Exception:  # rasterio raises CRSError for a CRS without linear units
        raise ValueError(f"the elevation raster's CRS {crs.to_string()} has no linear units to turn into metres")
    return f"{crs.to_string()}, projected: {name} ({factor:g} m)"


def slope_degrees(dem, pixel_x, pixel_y, heading, nodata):
    """The slope [deg] of every cell of dem (with a one-cell halo around the
    tile's cells): along the heading (compass degrees, uphill positive) or,
    with heading None, the steepest (always >= 0).  pixel_x and pixel_y are
    the pixels' sizes on the ground [m], numbers or a column of one per row
    (pixel_metres).  NaN where the cell or a neighbour is nodata, or not an
    elevation at all (inf, NaN, beyond +-1e5 m: no ground on Earth is), so
    such a cell is nodata in the map, not its error."""
    z = dem.astype(float)
    h = np.where((dem == nodata) | ~(np.abs(z) <= MAX_ELEVATION), np.nan, z)
    d_row, d_col = np.gradient(h, axis=0) / pixel_y, np.gradient(h, axis=1) / pixel_x
    east, north = d_col, -d_row
    if heading is None:
        s = np.hypot(east, north)
    else:
        t = np.radians(heading)
        s = east * np.sin(t) + north * np.cos(t)
    s[np.isnan(h)] = np.nan  # the centred differences skip the cell itself
    return np.degrees(np.arctan(s))


def _call_cells(terrain, keys, values, deg, vehicle, gradeability):
    return _native.map_cells(terrain._packed, vehicle["tyre"]._packed, vehicle["model"]._packed, list(keys),
                             np.ascontiguousarray(values, dtype=float), np.radians(deg), vehicle["weight"],
                             vehicle["slip"], vehicle["slip_max"], gradeability)


def _put(out, cells, r, deg, grade=None):
    """A deterministic answer r (of map_cells) into the bands at cells;
    grade = (max_dp_over_w, gradeability_deg) of a soil class, else r's own."""
    carried = r["carried"] == 1
    good = r["reason"] != REASON_BAD_SOIL
    if grade is None:
        grade = (np.where(good, r["max_dp_over_w"], NODATA), np.where(good, np.degrees(r["gradeability_rad"]), NODATA))
    values = (r["reason"] == REASON_GO, r["reason"], np.where(carried, r["sinkage_m"], NODATA),
              np.where(carried, r["dp_over_w"], NODATA), grade[0], grade[1], deg)
    for band, v in enumerate(values):
        out[band][cells] = v
    if out.shape[0] > len(BANDS):  # a cell without scatter: its own answer in the sample bands
        k = len(BANDS)
        out[k][cells] = r["reason"] == REASON_GO
        for j in range(len(PERCENTILES)):
            out[k + 1 + j][cells] = np.where(carried, r["sinkage_m"], NODATA)
            out[k + 1 + len(PERCENTILES) + j][cells] = np.where(carried, r["dp_over_w"], NODATA)


def _put_samples(out, cells, s):
    """Samples s (of map_samples, [cells, samples]) into the sample bands."""
    k = len(BANDS)
    reason = s["reason"]
    carried = (reason != REASON_IMMOBILISED) & (reason != REASON_BAD_SOIL)
    out[k][cells] = np.mean(reason == REASON_GO, axis=1)
    with warnings.catch_warnings():  # a cell where no sample is carried: nodata
        warnings.simplefilter("ignore", RuntimeWarning)
        for j, name in enumerate(("sinkage_m", "dp_over_w")):
            q = np.nanpercentile(np.where(carried, s[name], np.nan), PERCENTILES, axis=1)
            for m in range(len(PERCENTILES)):
                out[k + 1 + j * len(PERCENTILES) + m][cells] = np.where(np.isfinite(q[m]), q[m], NODATA)


def _sample(out, cells, terrain, keys, values, cv, deg, cell_index, vehicle, spread):
    """The cells with scatter (cv > 0 in some key) through map_samples."""
    scattered = np.any(cv > 0, axis=1)
    if not scattered.any():
        return
    where = np.flatnonzero(cells.ravel())[scattered]
    s = _native.map_samples(terrain._packed, vehicle["tyre"]._packed, vehicle["model"]._packed, list(keys),
                            np.ascontiguousarray(values[scattered], dtype=float),
                            np.ascontiguousarray(cv[scattered], dtype=float), np.radians(deg[scattered]),
                            cell_index[scattered].astype(float), vehicle["weight"], vehicle["slip"],
                            vehicle["slip_max"], spread["samples"], spread["seed"], spread["lognormal"])
    mask = np.zeros(cells.size, dtype=bool)
    mask[where] = True
    _put_samples(out, mask.reshape(cells.shape), s)


def evaluate_cells(codes, slope_deg, classes, vehicle, slope_bin=None, spread=None, cell_index=None):
    """The bands (bands, rows, cols) for class codes and slopes [deg].

    classes: code -> (Terrain, gradeability dict of tt.gradeability, cv dict);
    vehicle: dict of tyre, model, weight [N], slip, slip_max; spread: None or
    dict of samples, seed, lognormal (then the sample bands follow, and
    cell_index gives each cell's index in the raster).  Cells whose code is
    0 (nodata) or whose slope is NaN are NODATA in every band; a code not in
    classes raises ValueError."""
    out = np.full((len(band_list(spread)),) + codes.shape, NODATA)
    valid = (codes != 0) & np.isfinite(slope_deg)
    present = np.unique(codes[valid])
    unknown = sorted({int(c) for c in present} - set(classes))
    if unknown:
        listed = ", ".join(map(str, unknown[:10])) + (f" and {len(unknown) - 10} more" if len(unknown) > 10 else "")
        raise ValueError(f"soil class codes {listed} are not in the classes table (known: {sorted(classes)})")
    weight = vehicle["weight"]
    for code in present:
        terrain, grade, cv = classes[int(code)]
        cells = valid & (codes == code)
        deg = slope_deg[cells]
        if slope_bin:
            deg = np.round(deg / slope_bin) * slope_bin
        # each distinct slope once, mapped back exactly: the load balance at
        # the weight's normal part, with libm's cos as a direct call in
        # Python would use (numpy's own can differ by an ulp)
        distinct, back = np.unique(deg, return_inverse=True)
        loads = np.array([weight * math.cos(math.radians(d)) for d in distinct.tolist()])
        r = tt.sinkage(terrain, vehicle["tyre"], vehicle["model"], load=loads, slip=vehicle["slip"])
        carried = (np.asarray(r["status"]) == "ok")[back]
        reason = np.where(~carried, REASON_IMMOBILISED,
                          np.where(grade["status"] != "ok", REASON_NO_PULL,
                                   np.where(deg > grade["slope_deg"], REASON_STEEP, REASON_GO)))
        r = {"reason": reason, "carried": carried.astype(int), "sinkage_m": np.asarray(r["z0_m"])[back],
             "dp_over_w": np.asarray(r["DP_N"])[back] / weight}
        _put(out, cells, r, deg, (grade["level_DP_N"] / weight, grade["slope_deg"]))
        if spread and cv:
            keys = sorted(cv)
            n = int(cells.sum())
            values = np.tile([terrain.values[k] for k in keys], (n, 1))
            _sample(out, cells, terrain, keys, values, np.tile([cv[k] for k in keys], (n, 1)), deg,
                    cell_index[cells], vehicle, spread)
    return out


def evaluate_band_cells(params, nodata, slope_deg, base, vehicle, gradeability=True, spread=None, cell_index=None):
    """The bands for parameter bands: params maps terrain value keys (and
    cv_KEY, the coefficient of variation of KEY) to arrays of the tile's
    cells [SI]; nodata marks cells with a missing value; base gives the law
    and every value the bands lack (and has every value a cv_KEY names).
    Every cell is evaluated on its own."""
    out = np.full((len(band_list(spread)),) + slope_deg.shape, NODATA)
    valid = ~nodata & np.isfinite(slope_deg)
    if not valid.any():
        return out
    keys = [k for k in params if not k.startswith("cv_")]
    values = np.stack([params[k][valid] for k in keys], axis=1) if keys else np.zeros((int(valid.sum()), 0))
    deg = slope_deg[valid]
    r = _call_cells(base, keys, values, deg, vehicle, gradeability)
    _put(out, valid, r, deg)
    if not gradeability:
        out[4][valid] = out[5][valid] = NODATA
    if spread:
        cv_keys = [k[3:] for k in params if k.startswith("cv_")]
        if cv_keys:  # the sampled soil: the cell's values, the scattered ones drawn
            extra = [k for k in cv_keys if k not in keys]
            all_keys = keys + extra
            v = np.concatenate([values, np.tile([base.values[k] for k in extra], (deg.size, 1))], axis=1)
            cv = np.stack([params["cv_" + k][valid] if "cv_" + k in params else np.zeros(deg.size)
                           for k in all_keys], axis=1)
            _sample(out, valid, base, all_keys, v, cv, deg, cell_index[valid], vehicle, spread)
    return out


def _read_window(src, band, row, col, height, width):
    from rasterio.windows import Window

    return src.read(band, window=Window(col, row, width, height))


def _slope_window(dem_path, row, col, height, width, heading):
    """The tile's slopes [deg] from the elevation with a one-cell halo."""
    rasterio = need("rasterio", "the map tool")

    if dem_path is None:
        return np.zeros((height, width))
    with rasterio.open(dem_path) as dem:
        r0, c0 = max(row - 1, 0), max(col - 1, 0)
        r1, c1 = min(row + height + 1, dem.height), min(col + width + 1, dem.width)
        z = _read_window(dem, 1, r0, c0, r1 - r0, c1 - c0)
        pixel_x, pixel_y = pixel_metres(dem.transform, dem.crs, r0, r1 - r0)
        full = slope_degrees(z, pixel_x, pixel_y, heading, dem.nodata if dem.nodata is not None else np.nan)
    return full[row - r0:row - r0 + height, col - c0:col - c0 + width]


def evaluate_tile(task):
    """A tile task: (soil, dem path or None, window, vehicle, options) ->
    (window, bands).  soil is {"kind": "classes", "path", "table"} or
    {"kind": "bands", "path", "bands": key -> band number, "base"}.  Reads
    only its window (and a one-cell halo of the elevation)."""
    rasterio = need("rasterio", "the map tool")

    with rasterio.Env(GDAL_CACHEMAX=GDAL_CACHE_MB):
        return _evaluate_tile(task)


def _evaluate_tile(task):
    rasterio = need("rasterio", "the map tool")

    soil, dem_path, (row, col, height, width), vehicle, options = task
    slope = _slope_window(dem_path, row, col, height, width, options.get("heading"))
    spread = options.get("spread")
    index = (np.arange(row, row + height)[:, None] * options["width"] + np.arange(col, col + width)[None, :])
    with rasterio.open(soil["path"]) as src:
        if soil["kind"] == "classes":
            codes = _read_window(src, 1, row, col, height, width)
            if src.nodata is not None:
                codes = np.where(codes == src.nodata, 0, codes)
            bands = evaluate_cells(codes, slope, soil["table"], vehicle, options.get("slope_bin"), spread, index)
        else:
            params = {k: _read_window(src, b, row, col, height, width).astype(float) for k, b in soil["bands"].items()}
            missing = np.zeros((height, width), dtype=bool)
            for k, v in params.items():
                missing |= ~np.isfinite(v) | ((v == src.nodata) if src.nodata is not None else False)
                if k.startswith("cv_"):  # a coefficient of variation is 0 to 10, never negative
                    missing |= ~((v >= 0) & (v <= 10))
            bands = evaluate_band_cells(params, missing, slope, soil["base"], vehicle, options.get("gradeability", True),
                                        spread, index)
    return (row, col, height, width), bands
