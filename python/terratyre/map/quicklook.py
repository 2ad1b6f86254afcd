"""The map's quick-look PNG: go / no-go by reason (and, for sampled soils,
the probability of go beside it, in cividis: perceptually uniform and
read by colour-blind readers), on the raster's coordinates with their
units and a scale bar in metres, read decimated so a large map stays small
in memory."""
from .._optional import need
import numpy as np

from .cells import NODATA, pixel_metres


def _axes_labels(crs):
    """The axis names and unit of the raster's coordinates."""
    if crs is not None and crs.is_geographic:
        return "longitude [deg]", "latitude [deg]"
    unit = "m"
    if crs is not None:
        try:
            unit = crs.linear_units_factor[0]
        except Exception:  # a CRS without linear units: its own numbers
            unit = "map units"
    return f"easting [{unit}]", f"northing [{unit}]"


def quicklook(map_path, png_path, summary, max_pixels=1024):
    matplotlib = need("matplotlib", "the map's quick-look figure")

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rasterio = need("rasterio", "the map tool")
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    with rasterio.open(map_path) as src:
        step = max(1, int(np.ceil(max(src.width, src.height) / max_pixels)))
        shape = (int(np.ceil(src.height / step)), int(np.ceil(src.width / step)))
        reason = src.read(2, out_shape=shape, resampling=rasterio.enums.Resampling.nearest)
        p_go = src.read(8, out_shape=shape, resampling=rasterio.enums.Resampling.nearest) if src.count > 7 else None
        t, crs = src.transform, src.crs
        extent = (t.c, t.c + t.a * src.width, t.f + t.e * src.height, t.f)
        # the ground size of a shown pixel at the map's middle row [m], and in map units
        ground = float(pixel_metres(t, crs, src.height // 2, 1)[0][0, 0]) * src.width / shape[1]
        unit_per_pixel = abs(t.a) * src.width / shape[1]
    # 0 go, 1 immobilised, 2 too steep, 3 no pull, 4 bad soil values, 5 nodata
    category = np.where(reason == NODATA, 5, reason).astype(int)
    colours = ["#009E73", "#D55E00", "#E69F00", "#CC79A7", "#000000", "#DDDDDD"]
    labels = ["go", "no-go: immobilised", "no-go: too steep", "no-go: no pull", "no-go: soil values out of range",
              "no data"]
    fig, axes = plt.subplots(1, 2 if p_go is not None else 1, figsize=(15 if p_go is not None else 9, 6), dpi=150,
                             squeeze=False)
    ax = axes[0][0]
    xlabel, ylabel = _axes_labels(crs)
    ax.imshow(category, cmap=ListedColormap(colours), vmin=-0.5, vmax=5.5, interpolation="nearest", extent=extent)
    ax.set_title(f"Mobility map: {100 * summary['passable_fraction']:.1f} % of the area passable\n"
                 f"{summary['vehicle']['weight_N']:.0f} N per wheel at slip {summary['vehicle']['slip']:g}",
                 fontsize=10)
    for a in axes[0]:  # whole coordinates, not an offset and a power of ten
        a.ticklabel_format(useOffset=False, style="plain")
        a.set_xlabel(xlabel, fontsize=9)
        a.set_ylabel(ylabel, fontsize=9)
    # a scale bar of a round length near a fifth of the width, in metres on the ground
    width_m = ground * shape[1]
    bar = 10 ** np.floor(np.log10(width_m / 5))
    bar *= 5 if width_m / 5 / bar >= 5 else 2 if width_m / 5 / bar >= 2 else 1
    x0 = extent[0] + 0.05 * (extent[1] - extent[0])
    y0 = extent[2] + 0.05 * (extent[3] - extent[2])
    ax.plot([x0, x0 + bar / ground * unit_per_pixel], [y0, y0], color="black", lw=3)
    ax.text(x0, y0 + 0.02 * (extent[3] - extent[2]), f"{bar:g} m", fontsize=9)
    ax.legend(handles=[Patch(color=c, label=l) for c, l in zip(colours, labels)], loc="upper left",
              bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    if p_go is not None:
        right = axes[0][1]
        shown = np.ma.masked_equal(p_go, NODATA)
        image = right.imshow(shown, cmap="cividis", vmin=0.0, vmax=1.0, interpolation="nearest", extent=extent)
        right.set_title(f"Probability of go over {summary['samples']['samples']} soil samples "
                        f"(0 or 1 where the soil does not scatter)\n"
                        f"expected passable area {100 * summary['expected_passable_fraction']:.1f} %", fontsize=10)
        fig.colorbar(image, ax=right, fraction=0.046, pad=0.04, label="probability of go")
    fig.tight_layout()
    fig.savefig(png_path, format="png")  # png_path may be a temporary without the extension
    plt.close(fig)
