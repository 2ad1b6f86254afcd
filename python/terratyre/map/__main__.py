"""python3 -m terratyre.map synth | run: see --help."""
import argparse
import sys
import time

import terratyre as tt

from . import run_map, synthesize


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m terratyre.map",
                                description="Mobility maps: go / no-go, sinkage, drawbar pull and gradeability "
                                            "over a soil-class raster and an elevation raster (docs/maps.md).")
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("synth", help="write a synthetic region: soil.tif, dem.tif, classes.toml")
    s.add_argument("--size", type=int, default=256, help="cells a side (default 256)")
    s.add_argument("--seed", type=int, default=1, help="seed of the region (default 1)")
    s.add_argument("--bands", action="store_true",
                   help="also params.tif: the soils as Bekker parameter bands that vary within each patch")
    s.add_argument("--cv", action="append", default=[], metavar="KEY=CV",
                   help="with --bands: a cv_KEY band of this coefficient of variation on the river valley")
    s.add_argument("-o", "--output", required=True, help="folder to write into")
    r = sub.add_parser("run", help="compute a map")
    r.add_argument("--soil", required=True,
                   help="GeoTIFF of soil class codes (band 1), or of parameter bands described by terrain value "
                        "keys (n, kc, kphi, c, phi, K, ...; SI) and cv_KEY")
    r.add_argument("--classes", help="for class codes, TOML: [[class]] code = N, terrain = \"library name\", "
                                     "cv = {KEY = CV}")
    r.add_argument("--base", help="for parameter bands: the library terrain giving the law and the other values")
    r.add_argument("--samples", type=int, help="soil samples per cell where values scatter (cv)")
    r.add_argument("--seed", type=int, default=1, help="seed of the soil samples (default 1)")
    r.add_argument("--distribution", default="lognormal", help="of the scattered values: lognormal (default), normal")
    r.add_argument("--no-gradeability", action="store_true",
                   help="for parameter bands: skip each cell's gradeability (bands 5 and 6 nodata; go by the rule at "
                        "the cell's slope), 10-100x faster")
    ground = r.add_mutually_exclusive_group(required=True)
    ground.add_argument("--dem", help="GeoTIFF of elevation [m], aligned with the soil raster (a projected CRS in "
                                      "any linear unit, or a geographic one in degrees)")
    ground.add_argument("--flat", action="store_true", help="no elevation raster: level ground everywhere")
    r.add_argument("--vehicle", help="scenario TOML: [tyre], [model], [vehicle], [map] slip, slip_max, and the "
                                     "weight on a wheel: [map] load [N], or mass [kg] and wheels")
    r.add_argument("-o", "--output", required=True, help="the map GeoTIFF (also OUT.png and OUT.json)")
    r.add_argument("--heading", type=float, help="direction of travel, compass degrees (default: the steepest)")
    r.add_argument("--slope-bin", type=float, help="round slopes to bins of DEG (default: every slope exactly)")
    r.add_argument("--tile", type=int, default=256, help="tile size in cells (default 256)")
    g = r.add_mutually_exclusive_group()
    g.add_argument("--serial", action="store_true", help="no Dask: one process")
    g.add_argument("--workers", type=int, help="a LocalCluster of N worker processes (default: every core)")
    g.add_argument("--scheduler", help="a running Dask scheduler, tcp://HOST:PORT")
    r.add_argument("-q", "--quiet", action="store_true", help="no progress on stderr")
    r.add_argument("--allow-large", action="store_true", help="run a raster of more than 1e8 cells")
    a = p.parse_args(argv)
    try:
        if a.command == "synth":
            cv = {}
            for item in a.cv:
                key, _, value = item.partition("=")
                try:
                    cv[key] = float(value)
                except ValueError:
                    raise tt.InputError(f"--cv {item}: KEY=CV, a number") from None
            if cv and not a.bands:
                raise tt.InputError("--cv needs --bands")
            for path in synthesize(a.size, a.seed, a.output, bands=a.bands, cv=cv):
                print(path)
            return 0
        if a.tile < 16 or a.tile > 8192:
            raise tt.InputError(f"--tile {a.tile}: 16 to 8192 cells")
        if a.slope_bin is not None and not (a.slope_bin > 0):
            raise tt.InputError(f"--slope-bin {a.slope_bin}: a positive number of degrees")
        if a.samples is not None and not (1 <= a.samples <= 100000):
            raise tt.InputError(f"--samples {a.samples}: 1 to 100000 per cell")
        if a.seed < 0 or a.seed >= 2 ** 64:
            raise tt.InputError(f"--seed {a.seed}: 0 to 2^64 - 1")
        if a.workers is not None and a.workers < 1:
            raise tt.InputError(f"--workers {a.workers}: at least 1")
        mode = "serial" if a.serial else "dask"
        t0 = time.perf_counter()
        summary = run_map(a.soil, a.classes, a.output, a.dem, a.vehicle, mode, a.workers, a.scheduler, a.tile,
                          a.heading, a.slope_bin, a.quiet, a.base, a.samples, a.seed, a.distribution,
                          not a.no_gradeability, a.allow_large, a.flat)
        if not a.quiet:
            print(f"terratyre map: {summary['valid_cells']} cells, {100 * summary['passable_fraction']:.2f} % "
                  f"passable, {time.perf_counter() - t0:.3g} s; {a.output} (+ .png, .json)", file=sys.stderr)
        return 0
    except (tt.Error, ValueError, OSError, tt.MissingModule) as e:
        print(f"terratyre map: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
