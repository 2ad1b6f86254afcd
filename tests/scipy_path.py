#!/usr/bin/python3
"""The quarter car over a path (terratyre/path.h, [path] in a scenario):

- a small bump at low speed against the linearised two-mass model (the
  tyre's vertical stiffness dW/dz at the operating point, from `terratyre
  contact`), solved by scipy.integrate.solve_ivp, to 1e-3;
- a large step down: the wheel leaves the ground, lands again, and the
  energy books close to 1e-3;
- soil patches: the forces stay continuous across a boundary (no jump
  larger than the change within one contact length) and the run ends on
  the second soil at that soil's own load balance;
- a profile table (file = "x,height CSV") read linearly and as a natural
  cubic spline, and bad tables refused at file:line.

Usage: scipy_path.py TERRATYRE
"""
import csv
import io
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
from scipy.integrate import solve_ivp

TT = sys.argv[1]
from checks import check, finish


def simulate(tmp, name, text, *args):
    path = os.path.join(tmp, name + ".toml")
    with open(path, "w") as f:
        f.write(text)
    out = os.path.join(tmp, name + ".csv")
    done = subprocess.run([TT, "simulate", path, "-o", out, *args], capture_output=True, text=True)
    if done.returncode != 0:
        return None, done.stderr
    rows = [l for l in open(out) if not l.startswith("#")]
    table = list(csv.DictReader(io.StringIO("".join(rows))))
    return {k: np.array([float(r[k]) for r in table]) for k in table[0]}, done.stderr


def contact_W(stage, z, slip=0.0, terrain="LETE sand"):
    done = subprocess.run([TT, "contact", "--terrain", terrain, "--stage", stage, "--sinkage", repr(z), "--slip",
                           repr(slip), "--csv"], capture_output=True, text=True, check=True)
    rows = [l for l in done.stdout.splitlines() if not l.startswith("#")]
    return float(next(csv.DictReader(io.StringIO("\n".join(rows))))["W_N"])


VERTICAL = """[model]
stage = "wong-reece"
[run]
mode = "vertical"
end_time = 30
rtol = 1e-10
atol = 1e-13
output_interval = 0.01
[initial]
speed = 0.5
[path]
"""

with tempfile.TemporaryDirectory() as tmp:
    # ---- a small bump against the linearised model ----
    x0, L, H, v0 = 10.0, 2.0, 2e-5, 0.5
    flat, _ = simulate(tmp, "flat", VERTICAL + 'profile = "flat"\n')
    bump, _ = simulate(tmp, "bump", VERTICAL + f'profile = "bump"\nstart = {x0}\nlength = {L}\nheight = {H}\n')
    t = flat["t_s"]
    t0 = x0 / v0
    at = np.searchsorted(t, t0)
    z_eq = flat["hub_sinkage_m"][at]
    dz = 1e-7
    kt = (contact_W("wong-reece", z_eq + dz) - contact_W("wong-reece", z_eq - dz)) / (2 * dz)
    mw, mb, k, c = 60.0, 500.0, 30e3, 2.5e3  # the default vehicle

    def h(tt):
        u = (v0 * tt - x0) / L
        return 0.5 * H * (1 - math.cos(2 * math.pi * u)) if 0 < u < 1 else 0.0

    def rhs(tt, y):
        w, vw, q, vq = y
        fw = -kt * (w + h(tt)) - k * (w - q) - c * (vw - vq)
        fq = k * (w - q) + c * (vw - vq)
        return [vw, fw / mw, vq, fq / mb]

    span = (t[at - 1], t[-1])
    lin = solve_ivp(rhs, span, [0, 0, 0, 0], t_eval=t[at - 1:], rtol=1e-12, atol=1e-16, max_step=0.01,
                    method="DOP853")
    xw_flat = flat["hub_sinkage_m"] - flat["ground_m"]
    xw_bump = bump["hub_sinkage_m"] - bump["ground_m"]
    dw = (xw_bump - xw_flat)[at - 1:]
    dq = (bump["body_position_m"] - flat["body_position_m"])[at - 1:]
    ew = np.abs(dw - lin.y[0]).max() / np.abs(lin.y[0]).max()
    eq = np.abs(dq - lin.y[2]).max() / np.abs(lin.y[2]).max()
    print(f"   bump {H} m over {L} m at {v0} m/s: tyre stiffness dW/dz {kt:.6g} N/m at z0 {z_eq:.6g} m; "
          f"peak body response {np.abs(lin.y[2]).max():.4g} m")
    check(ew < 1e-3 and eq < 1e-3,
          f"a small bump: wheel and body follow the linearised two-mass model to {ew:.1e} and {eq:.1e} (< 1e-3)")

    # ---- a large step down: off the ground and back, the books closed ----
    step, err = simulate(tmp, "step", """[model]
stage = "wong-reece"
[torque]
kind = "constant"
value = 1500
[initial]
speed = 4
omega = 12
[run]
end_time = 6
rtol = 1e-9
atol = 1e-12
output_interval = 0.001
[path]
profile = "step"
start = 8
length = 0.25
height = -0.12
""")
    if step is None:
        check(False, f"the step run: {err}")
    else:
        airborne = step["Fz_N"] == 0.0
        landed = np.any(step["Fz_N"][np.argmax(airborne):] > 0) if airborne.any() else False
        w_in = step["W_torque_J"][-1] + step["W_gravity_J"][-1]
        stored = (step["kinetic_J"][-1] - step["kinetic_J"][0]) + (step["spring_J"][-1] - step["spring_J"][0])
        lost = step["E_drag_J"][-1] + step["E_damper_J"][-1] + step["E_soil_J"][-1]
        close = abs(w_in - stored - lost) / step["W_torque_J"][-1]
        print(f"   step 0.12 m down: {airborne.sum()} ms in the air; work in {w_in:.6g} J, stored + lost "
              f"{stored + lost:.6g} J")
        check(airborne.any() and landed and close < 1e-3,
              f"a large step: the wheel leaves the ground, lands again, and the energy closes to {close:.1e}")

    # ---- a deep step down: the sinkage limit is the depth below the local ground ----
    down, err = simulate(tmp, "down", """[torque]
kind = "constant"
value = 800
[run]
end_time = 4
[path]
profile = "step"
start = 3
length = 2
height = -0.3
""")
    deepest = down["hub_sinkage_m"].max() if down is not None else math.nan
    print(f"   step 0.3 m down at 800 N m: {err.strip().splitlines()[0] if err.strip() else ''}")
    check(down is not None and down["t_s"][-1] == 4 and down["x_m"][-1] > 5 and deepest < 0.05,
          f"a 0.3 m step down is driven down, not immobilised (deepest hub sinkage {deepest:.4g} m, "
          f"below the local ground)")

    # ---- soil patches: continuous across, the second soil's steady state ----
    patch, err = simulate(tmp, "patch", """[model]
stage = "wong-reece"
[torque]
kind = "traction"
target_slip = 0.2
limit = 5000
[initial]
speed = 1
omega = 3.125
[run]
end_time = 40
output_interval = 0.005
rtol = 1e-9
atol = 1e-12
[path]
soils = ["LETE sand", "Dry sand"]
soil_starts = [0, 15]
""")
    if patch is None:
        check(False, f"the patch run: {err}")
    else:
        x, fz = patch["x_m"], patch["Fz_N"]
        near = (x > 14) & (x < 16)
        jumps = np.abs(np.diff(fz))[near[1:]]
        window = (x > 14.6) & (x < 15.4)
        change = fz[window].max() - fz[window].min()
        # continuous: rows ten times closer give jumps about ten times smaller
        text = open(os.path.join(tmp, "patch.toml")).read().replace("output_interval = 0.005", "output_interval = 0.0005")
        fine, _ = simulate(tmp, "patch_fine", text)
        xf = fine["x_m"]
        fine_jumps = np.abs(np.diff(fine["Fz_N"]))[((xf > 14) & (xf < 16))[1:]]
        z_end = patch["hub_sinkage_m"][-1]
        ref = subprocess.run([TT, "sinkage", "--terrain", "Dry sand", "--stage", "wong-reece", "--load", "5493.6",
                              "--slip", "0.2", "--csv"], capture_output=True, text=True, check=True)
        z_ref = float(next(csv.DictReader(io.StringIO("\n".join(l for l in ref.stdout.splitlines()
                                                                   if not l.startswith("#")))))["z0_m"])
        print(f"   LETE sand onto Dry sand at x = 15 m, {patch['v_mps'][np.searchsorted(x, 15)]:.3g} m/s: F_z changes "
              f"{change:.4g} N over the boundary; largest change between rows {jumps.max():.4g} N every 5 ms, "
              f"{fine_jumps.max():.4g} N every 0.5 ms; end sinkage {z_end:.6g} m, Dry sand's balance {z_ref:.6g} m")
        check(patch["patch"][-1] == 1 and fine_jumps.max() < 0.2 * jumps.max(),
              "soil patches: F_z is continuous across the boundary (rows 10x closer, jumps "
              f"{jumps.max() / fine_jumps.max():.1f}x smaller)")
        check(abs(z_end - z_ref) < 1e-4 * z_ref, "the run ends on the second soil at its own load balance (1e-4)")

    # ---- a profile table, and bad ones at file:line ----
    prof = os.path.join(tmp, "road.csv")
    xs = np.linspace(0, 40, 81)
    with open(prof, "w") as f:
        f.write("# a road\nx_m,height_m\n")
        for xi in xs:
            f.write(f"{xi!r},{0.02 * math.sin(xi / 3)!r}\n")
    for interp in ("linear", "cubic"):
        run, err = simulate(tmp, "road_" + interp, f"""[model]
stage = "wong-reece"
[run]
end_time = 8
[path]
file = "road.csv"
interpolation = "{interp}"
""")
        ok = run is not None
        if ok:
            g = run["ground_m"]
            want = 0.02 * np.sin(run["x_m"] / 3)
            # linear: the interpolation error h^2/8 max|f''|; the natural spline: its ends bend
            # (m = 0 where f'' is not), inside it is h^4-accurate
            inside = run["x_m"] < (40 if interp == "linear" else 35)
            tol = 0.5**2 / 8 * 0.02 / 9 * 1.01 if interp == "linear" else 1e-6
            dev = np.abs(g - want)[inside].max()
            ok = dev < tol
            print(f"   road.csv ({interp}): the ground under the hub within {dev:.2e} m of 0.02 sin(x/3)")
        check(ok, f"a profile table ({interp}) is read and interpolated")
    # the steepness is the interpolant's: points 8 mm up and down every 1 cm pass as a
    # line (38.7 deg) but not as a natural spline, which overshoots between them
    with open(os.path.join(tmp, "zigzag.csv"), "w") as f:
        f.write("".join(f"{0.01 * i!r},{0.008 * (i % 2)!r}\n" for i in range(2001)))
    for interp, refused in (("linear", False), ("cubic", True)):
        run, err = simulate(tmp, "zigzag_" + interp, f'[run]\nend_time = 0.1\n[path]\nfile = "zigzag.csv"\n'
                                                      f'interpolation = "{interp}"\n')
        check((run is None) == refused and (not refused or "deg steep" in err),
              f"a zig-zag table ({interp}) is {'refused' if refused else 'accepted'}: {err.strip()[:160]}")
    bad = {"unsorted": "0,0\n2,0.1\n1,0.1\n", "nan": "0,0\n1,nan\n", "steep": "0,0\n1,0\n1.1,0.5\n"}
    expect = {"unsorted": ":3: x = 1 m after 2 m", "nan": ":2: not a decimal number", "steep": ":3: the height changes"}
    for name, text in bad.items():
        with open(os.path.join(tmp, name + ".csv"), "w") as f:
            f.write(text)
        run, err = simulate(tmp, "bad_" + name, f'[path]\nfile = "{name}.csv"\n')
        check(run is None and (name + ".csv" + expect[name]) in err, f"a {name} profile is refused: {err.strip()}")

    # ---- every input that changes a result is in the header ----
    record = os.path.join(tmp, "record.toml")
    with open(record, "w") as f:
        f.write('[vehicle]\nslip_speed = 0.02\n[run]\nend_time = 0.05\n[path]\nprofile = "bump"\nstart = 4\n'
                'length = 2\nheight = 0.08\nrut = [0.02, 40000]\nsoils = ["LETE sand", "Dry sand"]\n'
                'soil_starts = [0, 10]\n')
    out = os.path.join(tmp, "record.csv")
    done = subprocess.run([TT, "simulate", record, "-o", out], capture_output=True, text=True)
    header = [l for l in open(out) if l.startswith("#")] if done.returncode == 0 else []
    listed = subprocess.run([TT, "check", record], capture_output=True, text=True).stdout
    for want in ("slip_speed=0.02 m/s", "profile bump start=4 m length=2 m height=0.08 m",
                 "rut z_u=0.02 m p_u=40000 Pa", "path soil from x=0 m: LETE sand", "path soil from x=10 m: Dry sand"):
        check(any(want in l for l in header) and want in listed, f"the CSV header and check record '{want}'")

sys.exit(finish("scipy path"))
