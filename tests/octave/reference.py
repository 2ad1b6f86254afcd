"""Reference values for the Octave test, from the Python package (built
against the same library): every terrain's contact at 3 slips and 2 slip
angles and its load balance there, and the default simulate run, every
value with 17 significant digits (a double's exact round trip).
Usage: reference.py OUT_DIR"""
import math
import os
import sys

import terratyre as tt

SLIPS = (-0.3, 0.0, 0.4)
ANGLES_DEG = (0.0, 20.0)
SINKAGE, LOAD = 0.03, 3000.0
out = sys.argv[1]
names = None
with open(os.path.join(out, "contact_reference.csv"), "w") as f:
    for terrain in tt.terrains():
        for call, a in (("contact", SINKAGE), ("sinkage", LOAD)):
            for slip in SLIPS:
                for deg in ANGLES_DEG:
                    beta = deg * math.pi / 180.0  # the conversion the CLI and the gateway make
                    fn = tt.contact if call == "contact" else tt.sinkage
                    r = fn(terrain, **{"sinkage" if call == "contact" else "load": a}, slip=slip, slip_angle=beta)
                    if names is None:
                        names = [k for k in r if k not in ("status", "flags", "slip_angle_deg")]
                        f.write("terrain,call,slip,slip_angle_deg,status,flags," + ",".join(names) + "\n")
                    f.write(f'"{terrain.name}",{call},{slip!r},{deg!r},{r["status"]},{r["flags"]},'
                            + ",".join("%.17g" % r[k] for k in names) + "\n")
run = tt.simulate()
with open(os.path.join(out, "simulate_reference.csv"), "w") as f:
    cols = list(run.columns)
    f.write(",".join(cols) + "\n")
    for i in range(len(run["t_s"])):
        f.write(",".join("%.17g" % run[c][i] for c in cols) + "\n")
