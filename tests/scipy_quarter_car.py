#!/usr/bin/python3
"""Horizontal loop of the quarter car against SciPy's Radau.

The report validated its horizontal loop alone with F_x = constant x slip
(MODEL.md 11): (M_q + M_w) v' = k i - rho A C_d v|v| / 2, I omega' = T - k i r,
with the slip of MODEL.md 4 regularised near standstill.  solve_ivp (Radau,
rtol = atol = 1e-12) is the reference for `terratyre simulate --mode
horizontal`; v and omega must agree to 1e-6 relative at every row, for the
adaptive integrator and for RK4 at 1 ms.
Run with Debian's python3: scipy_quarter_car.py TERRATYRE
"""
import csv
import io
import subprocess
import sys

import numpy as np
from scipy.integrate import solve_ivp

MASS, INERTIA, R = 560.0, 1.0, 0.4
RHO, AREA, CD = 1.225, 0.7, 0.4
GAIN, SLIP_SPEED = 10e3, 0.01
TOL = 1e-6


def slip(v, omega):
    rw = R * omega
    scale = max(abs(rw), abs(v), SLIP_SPEED)
    return min(1.0, max(-1.0, (rw - v) / scale))


def rhs(torque):
    def f(t, y):
        v, omega = y
        fx = GAIN * slip(v, omega)
        drag = 0.5 * RHO * AREA * CD * v * abs(v)
        return [(fx - drag) / MASS, (torque(t) - fx * R) / INERTIA]
    return f


def simulate(tool, extra):
    out = subprocess.run([tool, "simulate", "--mode", "horizontal", "--end", "5", "--output-interval", "0.05"] + extra,
                         capture_output=True, text=True, check=True).stdout
    rows = [line for line in out.splitlines() if not line.startswith("#")]
    return list(csv.DictReader(io.StringIO("\n".join(rows))))


def main():
    tool = sys.argv[1]
    cases = [
        ("constant 200 N m, adaptive", lambda t: 200.0, ["--torque", "200", "--integrator", "adaptive", "--rtol", "1e-11", "--atol", "1e-12"]),
        ("constant 200 N m, rk4 1 ms", lambda t: 200.0, ["--torque", "200", "--dt", "0.001"]),
        ("ramp 50 + 100 t N m, adaptive", lambda t: 50.0 + 100.0 * t, ["--ramp", "50:100", "--integrator", "adaptive", "--rtol", "1e-11", "--atol", "1e-12"]),
    ]
    checks, failures, worst = 0, [], 0.0
    for label, torque, extra in cases:
        rows = simulate(tool, extra)
        times = np.array([float(r["t_s"]) for r in rows])
        ref = solve_ivp(rhs(torque), (0.0, times[-1]), [1.0, 2.5], method="Radau", rtol=1e-12, atol=1e-12,
                        t_eval=times)
        for i, row in enumerate(rows):
            for name, got, want in (("v", float(row["v_mps"]), ref.y[0][i]), ("omega", float(row["omega_radps"]), ref.y[1][i])):
                e = abs(got - want) / max(abs(want), 1e-12)
                worst = max(worst, e)
                checks += 1
                if e > TOL:
                    failures.append(f"{label} t={times[i]} {name}: {got} vs {want} ({e:.2e})")
        print(f"  {label}: final v {rows[-1]['v_mps']} (SciPy {ref.y[0][-1]:.10g}), omega {rows[-1]['omega_radps']} (SciPy {ref.y[1][-1]:.10g})")
    print(f"horizontal loop vs solve_ivp Radau: {checks} comparisons, worst relative difference {worst:.3g}")
    for f in failures[:10]:
        print("FAIL", f)
    print(f"{checks - len(failures)} passed, {len(failures)} failed")
    return 1 if failures or checks == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
