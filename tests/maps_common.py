"""What the mobility-map checks share: the verdict lines and the command."""
import subprocess
import sys

failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what, flush=True)
    if not ok:
        failures.append(what)


def cli(*args):
    return subprocess.run([sys.executable, "-m", "terratyre.map", *args], capture_output=True, text=True)
