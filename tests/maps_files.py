"""The map tool's files as a hostile folder or an impatient user would test
them: a link planted where the old fixed temporary name was, a FIFO and a
folder in place of an output, an output that is an input, and SIGTERM,
SIGHUP and Ctrl-C in the middle of a run; files of the wrong shape and a
raster that declares more cells than a map should hold.  Every output is
refused before any work, or written complete; no temporary is left behind."""
import glob
import os
import signal
import subprocess
import sys
import tempfile
import time

from checks import check, finish
from maps_common import cli

from terratyre.map import synthesize


def leftovers(folder):
    return sorted(os.path.basename(p) for p in glob.glob(os.path.join(folder, ".*partial*")) +
                  glob.glob(os.path.join(folder, "*.part")))


def interrupted_run(folder, sig):
    """A slow run (parameter bands with their gradeability, serial) stopped
    by sig after a few seconds: its exit status and what it left."""
    out = os.path.join(folder, f"sig{sig}.tif")
    p = subprocess.Popen([sys.executable, "-m", "terratyre.map", "run", "--soil", os.path.join(folder, "params.tif"),
                          "--base", "LETE sand", "--dem", os.path.join(folder, "dem.tif"), "-o", out, "--serial",
                          "-q"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    time.sleep(4.0)
    p.send_signal(sig)
    try:
        p.wait(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        p.wait()
        return "hang", leftovers(folder), os.path.exists(out)
    return p.returncode, leftovers(folder), os.path.exists(out)


def main():
    with tempfile.TemporaryDirectory() as folder:
        synthesize(24, 3, folder)
        soil, dem, classes = (os.path.join(folder, n) for n in ("soil.tif", "dem.tif", "classes.toml"))
        args = ["run", "--soil", soil, "--classes", classes, "--dem", dem, "--serial", "-q"]
        out = os.path.join(folder, "map.tif")

        victim = os.path.join(folder, "victim.txt")
        with open(victim, "w") as f:
            f.write("keep me\n")
        os.symlink(victim, out + ".part")
        done = cli(*args, "-o", out)
        check(done.returncode == 0 and open(victim).read() == "keep me\n" and os.path.islink(out + ".part"),
              "a link planted at OUT.part is neither followed nor replaced: the temporary's name is unpredictable")
        check(leftovers(folder) == ["map.tif.part"], f"no temporary left after a run: {leftovers(folder)}")

        os.remove(out + ".json")
        os.mkfifo(out + ".json")
        start = time.perf_counter()
        done = cli(*args, "-o", out)
        check(done.returncode == 2 and "map.tif.json exists and is not a regular file" in done.stderr
              and time.perf_counter() - start < 20, f"a FIFO at OUT.json is refused before the map: {done.stderr}")
        os.remove(out + ".json")
        os.remove(out + ".png")
        os.mkdir(out + ".png")  # (never a real device: a refusal that failed would replace it)
        done = cli(*args, "-o", out)
        check(done.returncode == 2 and "map.tif.png exists and is not a regular file" in done.stderr,
              f"a folder at OUT.png is refused: {done.stderr}")
        os.rmdir(out + ".png")
        for name, path in (("--dem raster", dem), ("--soil raster", soil)):
            before = open(path, "rb").read()
            done = cli(*args, "-o", path)
            check(done.returncode == 2 and f"is the {name} this map reads" in done.stderr
                  and open(path, "rb").read() == before, f"-o onto the {name} is refused: {done.stderr}")

        for name, text, args_of, said in (
                ("classes", "class = 5\n", lambda f: ["--classes", f], "class = 5 must be [[class]] tables"),
                ("vehicle", '[tyre]\nradius = "big"\n', lambda f: ["--classes", classes, "--vehicle", f],
                 ":2:1: radius must be a number"),
                ("vehicle", "vehicle = 3\n", lambda f: ["--classes", classes, "--vehicle", f],
                 ":1:1: unknown key vehicle"),
                ("vehicle", "[map]\nlaod = 100\n", lambda f: ["--classes", classes, "--vehicle", f],
                 ":2:1: unknown key laod in [map]"),
                ("classes", '[[class]]\ncode = 1\nterrain = "LETE sand"\nflie = "x.toml"\n', lambda f: ["--classes", f],
                 ":4: unknown key flie in [[class]] 1")):
            path = os.path.join(folder, f"bad_{name}.toml")
            with open(path, "w") as f:
                f.write(text)
            done = cli("run", "--soil", soil, "--dem", dem, *args_of(path), "-o", out, "--serial", "-q")
            check(done.returncode == 2 and f"{path}:" in done.stderr and said in done.stderr
                  and "Traceback" not in done.stderr, f"{text.strip()!r} in the {name} file: {done.stderr.strip()}")
        import rasterio
        from rasterio.transform import from_origin

        sparse = os.path.join(folder, "sparse.tif")
        with rasterio.open(sparse, "w", driver="GTiff", height=200000, width=200000, count=1, dtype="uint8", nodata=0,
                           tiled=True, sparse_ok=True, transform=from_origin(0, 0, 10, 10), crs="EPSG:32633"):
            pass  # 4e10 cells declared, a few MB on disk
        done = cli("run", "--soil", sparse, "--classes", classes, "--flat", "-o", out, "--serial", "-q")
        check(done.returncode == 2 and "200000 x 200000 = 4e+10 cells, more than the 1e+08" in done.stderr,
              f"a raster declaring 4e10 cells is refused with its size: {done.stderr.strip()}")
        os.remove(sparse)

        os.remove(out + ".part")
        synthesize(96, 5, folder, bands=True)
        for sig in (signal.SIGTERM, signal.SIGHUP, signal.SIGINT):
            status, left, written = interrupted_run(folder, sig)
            check(status != 0 and status != "hang" and not left and not written,
                  f"{signal.Signals(sig).name} in the middle of a map: exit {status}, nothing left ({left}, "
                  f"map {'written' if written else 'absent'})")
    return finish("map files")


if __name__ == "__main__":
    sys.exit(main())
