"""What the mobility-map checks share: the verdict lines (checks.py) and the command."""
import subprocess
import sys

from checks import check, failures, finish  # noqa: F401 (re-exported for the map checks)


def cli(*args):
    return subprocess.run([sys.executable, "-m", "terratyre.map", *args], capture_output=True, text=True)
