"""One tile of a mobility map: read its window of the soil classes and the
elevation, solve each distinct (soil, slope) condition once through the C
library and map the answers back to the cells.  A pure function of its
inputs, so a tile gives the same bytes on any worker."""
import math

import numpy as np

import terratyre as tt

NODATA = -9999.0
# band: (name, description), in the output's order (band 1 is always go)
BANDS = (
    ("go", "go = 1 / no-go = 0"),
    ("reason", "0 go, 1 immobilised at the stated slip, 2 steeper than its gradeability, 3 no pull on level ground"),
    ("sinkage_m", "hub sinkage at the stated slip on the cell's slope [m]"),
    ("dp_over_w", "drawbar pull / weight at the stated slip on the cell's slope [-]"),
    ("max_dp_over_w", "largest drawbar pull / weight over slip on level ground [-]"),
    ("gradeability_deg", "steepest slope climbed at steady speed [deg]"),
    ("slope_deg", "the cell's slope along the heading (uphill positive), or the steepest [deg]"),
)
REASON_GO, REASON_IMMOBILISED, REASON_STEEP, REASON_NO_PULL = 0, 1, 2, 3


def slope_degrees(dem, pixel_x, pixel_y, heading, nodata):
    """The slope [deg] of every cell of dem (with a one-cell halo around the
    tile's cells): along the heading (compass degrees, uphill positive) or,
    with heading None, the steepest (always >= 0).  NaN where a neighbour is
    nodata."""
    h = np.where(dem == nodata, np.nan, dem.astype(float))
    d_row, d_col = np.gradient(h, pixel_y, pixel_x)
    east, north = d_col, -d_row
    if heading is None:
        s = np.hypot(east, north)
    else:
        t = np.radians(heading)
        s = east * np.sin(t) + north * np.cos(t)
    return np.degrees(np.arctan(s))


def evaluate_cells(codes, slope_deg, classes, vehicle, slope_bin=None):
    """The bands (len(BANDS), rows, cols) for class codes and slopes [deg].

    classes: code -> (Terrain, gradeability dict of tt.gradeability);
    vehicle: dict of tyre, model, weight [N], slip.  Cells whose code is 0
    (nodata) or whose slope is NaN are NODATA in every band; a code not in
    classes raises ValueError."""
    out = np.full((len(BANDS),) + codes.shape, NODATA)
    valid = (codes != 0) & np.isfinite(slope_deg)
    present = np.unique(codes[valid])
    unknown = [int(c) for c in present if int(c) not in classes]
    if unknown:
        raise ValueError(f"soil class codes {unknown} are not in the classes table (known: {sorted(classes)})")
    weight, slip = vehicle["weight"], vehicle["slip"]
    for code in present:
        terrain, grade = classes[int(code)]
        cells = valid & (codes == code)
        deg = slope_deg[cells]
        if slope_bin:
            deg = np.round(deg / slope_bin) * slope_bin
        # each distinct slope once: the load balance at the weight's normal part
        distinct, back = np.unique(deg, return_inverse=True)
        # libm's cos, as a direct call in Python would use (numpy's own can differ by an ulp)
        loads = np.array([weight * math.cos(math.radians(d)) for d in distinct.tolist()])
        r = tt.sinkage(terrain, vehicle["tyre"], vehicle["model"], load=loads, slip=slip)
        status = np.asarray(r["status"])[back]
        z0, dp = np.asarray(r["z0_m"])[back], np.asarray(r["DP_N"])[back]
        carried = status == "ok"
        steep = deg > grade["slope_deg"]
        reason = np.where(grade["status"] != "ok", REASON_NO_PULL,
                          np.where(~carried, REASON_IMMOBILISED, np.where(steep, REASON_STEEP, REASON_GO)))
        values = (reason == REASON_GO, reason, np.where(carried, z0, NODATA), np.where(carried, dp / weight, NODATA),
                  grade["level_DP_N"] / weight, grade["slope_deg"], deg)
        for band, v in enumerate(values):
            out[band][cells] = v
    return out


def evaluate_tile(task):
    """A tile task: (soil path, dem path or None, window, classes, vehicle,
    options) -> (window, bands).  Reads only its window (and a one-cell halo
    of the elevation)."""
    import rasterio
    from rasterio.windows import Window

    soil_path, dem_path, (row, col, height, width), classes, vehicle, options = task
    with rasterio.open(soil_path) as src:
        codes = src.read(1, window=Window(col, row, width, height))
        soil_nodata = src.nodata
    if soil_nodata is not None:
        codes = np.where(codes == soil_nodata, 0, codes)
    if dem_path is None:
        slope = np.zeros(codes.shape)
    else:
        with rasterio.open(dem_path) as dem:
            r0, c0 = max(row - 1, 0), max(col - 1, 0)
            r1, c1 = min(row + height + 1, dem.height), min(col + width + 1, dem.width)
            z = dem.read(1, window=Window(c0, r0, c1 - c0, r1 - r0))
            full = slope_degrees(z, abs(dem.transform.a), abs(dem.transform.e), options.get("heading"),
                                 dem.nodata if dem.nodata is not None else np.nan)
            slope = full[row - r0:row - r0 + height, col - c0:col - c0 + width]
    return (row, col, height, width), evaluate_cells(codes, slope, classes, vehicle, options.get("slope_bin"))
