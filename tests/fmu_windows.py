#!/usr/bin/python3
"""The win64 DLLs of the FMUs against their linux64 binaries: the same host
program (tests/fmu_runner.c), built natively and with mingw-w64, runs the
same scripts against binaries/linux64/*.so and, under wine64 in a fresh
WINEPREFIX, binaries/win64/*.dll.  The tyre's forces agree to 1e-12
(measured: bit for bit).  The quarter car's 3 s run agrees to 1e-11: the
C runtimes' pow/exp/log differ by an ulp on some arguments (glibc's are
correctly rounded, msvcrt's not), and the stiff landing of the first
0.5 s amplifies that to 6.8e-12 of the forces before it settles to 1e-14.

Usage: fmu_windows.py LINUX_RUNNER WIN_RUNNER.exe WINE64 FMU..."""
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile

from checks import check, finish

TOL = {"terratyre_tyre": 1e-12, "terratyre_quarter_car": 1e-11}


def script_for(root):
    vr = {v.get("name"): int(v.get("valueReference")) for v in root.iter("ScalarVariable")}
    outputs = [int(v.get("valueReference")) for v in root.iter("ScalarVariable") if v.get("causality") == "output"]
    lines = [f"instantiate {root.get('guid')}"]
    ident = root.find("CoSimulation").get("modelIdentifier")
    if ident == "terratyre_tyre":
        cases = [("LETE sand", 0.05, 1.0, 2.5, 0.0), ("Dry sand", 0.04, 1.0, 3.0, 0.2),
                 ("Sandy loam 4", 0.03, 0.5, 2.0, -0.3), ("Compact sand", 0.02, 2.0, 4.0, 0.6)]
        for k, (terrain, z, v, w, beta) in enumerate(cases):
            lines += [f"instantiate {root.get('guid')}", f"sets {vr['terrain']} {terrain}", "init 0"]
            lines += [f"setr {vr['hub_sinkage']} {z!r}", f"setr {vr['speed']} {v!r}", f"setr {vr['omega']} {w!r}",
                      f"setr {vr['slip_angle']} {beta!r}", "step 0 0.01"]
            lines += [f"getr {o}" for o in outputs] + ["free"]
        lines = lines[1:]
    else:
        lines += ["init 0"]
        t = 0.0
        for k in range(300):
            if k == 100:
                lines.append(f"setr {vr['torque']} 400")
            lines.append(f"step {t!r} 0.01")
            t += 0.01
            if k % 20 == 19:
                lines += [f"getr {o}" for o in outputs]
        lines.append("free")
    return "\n".join(lines) + "\n"


def values(text):
    out = []
    for line in text.splitlines():
        if line.startswith("status"):
            out.append(("status", line))
        else:
            vr, value = line.split()
            out.append((int(vr), float(value)))
    return out


def main():
    runner, win_runner, wine = sys.argv[1:4]
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, WINEPREFIX=os.path.join(tmp, "wine"), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")
        for fmu in sys.argv[4:]:
            folder = os.path.join(tmp, os.path.basename(fmu))
            zipfile.ZipFile(fmu).extractall(folder)
            root = ET.parse(os.path.join(folder, "modelDescription.xml")).getroot()
            ident = root.find("CoSimulation").get("modelIdentifier")
            script = script_for(root)
            linux = subprocess.run([runner, os.path.join(folder, "binaries", "linux64", ident + ".so")], input=script,
                                   capture_output=True, text=True)
            dll = os.path.join(folder, "binaries", "win64", ident + ".dll")
            check(os.path.exists(dll), f"{ident}.fmu carries binaries/win64/{ident}.dll")
            win = subprocess.run([wine, win_runner, dll], input=script, capture_output=True, text=True, env=env,
                                 timeout=600)
            a, b = values(linux.stdout), values(win.stdout.replace("\r", ""))
            statuses = [x for x in a + b if x[0] == "status"]
            check(linux.returncode == 0 and win.returncode == 0 and not statuses and len(a) == len(b) > 0,
                  f"{ident}: the runner ran on linux64 and, under wine64, on win64 ({len(a)} and {len(b)} values; "
                  f"{win.stderr.strip()[-300:]}{statuses[:2]})")
            worst = max((abs(x[1] - y[1]) / max(abs(x[1]), 1e-300) for x, y in zip(a, b) if x[1] != y[1]),
                        default=0.0)
            check(len(a) == len(b) and all(x[0] == y[0] for x, y in zip(a, b)) and worst <= TOL[ident],
                  f"{ident}: win64 equals linux64 on {len(a)} values, worst relative difference {worst:.3g} "
                  f"(acceptance {TOL[ident]:g})")
    return finish("fmu windows")


if __name__ == "__main__":
    sys.exit(main())
