"""The map tool's files as a hostile folder or an impatient user would test
them: a link planted where the old fixed temporary name was, a FIFO and a
folder in place of an output, an output that is an input, and SIGTERM,
SIGHUP and Ctrl-C in the middle of a run.  Every output is refused before
any work, or written complete; no temporary is left behind."""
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
