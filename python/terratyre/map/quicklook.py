"""The map's quick-look PNG: go / no-go by reason (and, for sampled soils,
the probability of go beside it), with legends and a scale bar, read
decimated so a large map stays small in memory."""
from .._optional import need
import numpy as np

from .cells import NODATA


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
        pixel = abs(src.transform.a) * src.width / shape[1]
    # 0 go, 1 immobilised, 2 too steep, 3 no pull, 4 bad soil values, 5 nodata
    category = np.where(reason == NODATA, 5, reason).astype(int)
    colours = ["#009E73", "#D55E00", "#E69F00", "#CC79A7", "#000000", "#DDDDDD"]
    labels = ["go", "no-go: immobilised", "no-go: too steep", "no-go: no pull", "no-go: soil values out of range",
              "no data"]
    fig, axes = plt.subplots(1, 2 if p_go is not None else 1, figsize=(15 if p_go is not None else 9, 6), dpi=150,
                             squeeze=False)
    ax = axes[0][0]
    ax.imshow(category, cmap=ListedColormap(colours), vmin=-0.5, vmax=5.5, interpolation="nearest")
    ax.set_title(f"Mobility map: {100 * summary['passable_fraction']:.1f} % of the area passable\n"
                 f"{summary['vehicle']['weight_N']:.0f} N per wheel at slip {summary['vehicle']['slip']:g}",
                 fontsize=10)
    ax.set_xticks([])
    ax.set_yticks([])
    # a scale bar of a round length near a fifth of the width
    width_m = pixel * shape[1]
    bar = 10 ** np.floor(np.log10(width_m / 5))
    bar *= 5 if width_m / 5 / bar >= 5 else 2 if width_m / 5 / bar >= 2 else 1
    x0, y0 = shape[1] * 0.05, shape[0] * 0.95
    ax.plot([x0, x0 + bar / pixel], [y0, y0], color="black", lw=3)
    ax.text(x0, y0 - shape[0] * 0.02, f"{bar:g} m", fontsize=9)
    ax.legend(handles=[Patch(color=c, label=l) for c, l in zip(colours, labels)], loc="upper left",
              bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    if p_go is not None:
        right = axes[0][1]
        shown = np.ma.masked_equal(p_go, NODATA)
        image = right.imshow(shown, cmap="RdYlGn", vmin=0.0, vmax=1.0, interpolation="nearest")
        right.set_title(f"Probability of go over {summary['samples']['samples']} soil samples "
                        f"(0 or 1 where the soil does not scatter)\n"
                        f"expected passable area {100 * summary['expected_passable_fraction']:.1f} %", fontsize=10)
        right.set_xticks([])
        right.set_yticks([])
        fig.colorbar(image, ax=right, fraction=0.046, pad=0.04, label="probability of go")
    fig.tight_layout()
    fig.savefig(png_path, format="png")  # png_path may be a temporary without the extension
    plt.close(fig)
