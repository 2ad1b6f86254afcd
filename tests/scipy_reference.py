#!/usr/bin/python3
"""Independent reference for the rigid classic Wong-Reece wheel.

Written from MODEL.md alone (sections 2, 4-6, 9, 10) with scipy.integrate.quad
and scipy.optimize.brentq, and compared with what `terratyre contact` and
`terratyre sinkage` print, to 1e-5 relative.  Cases: exit angle none and
lambda = 0.9; theta_m from the entry angle; no tread; Table 1 sands (converted
here from the report's imperial units) and three Figure 16 terrains.
Run with Debian's python3 (numpy/scipy from apt): scipy_reference.py TERRATYRE
"""
import csv
import io
import math
import subprocess
import sys
import warnings

from scipy.integrate import IntegrationWarning, quad
from scipy.optimize import brentq

TOL = 1e-5
# quad reports round-off at epsrel 1e-12 on the x^n edges; the agreement below is
# what shows the precision actually reached
warnings.simplefilter("ignore", IntegrationWarning)
R, B = 0.4, 0.3  # the default tyre
LBF, IN = 4.4482216152605, 0.0254
PSI = LBF / IN**2

# name: (law, n, moduli..., c [Pa], phi [deg], K [m], c1, c2)
TERRAINS = {
    "Compact sand": ("wong-reece", 0.4706, 20 * PSI, 2.5 * PSI / IN, 0.10 * PSI, 33.3, 1.5 * IN, 0.43, 0.32),
    "Loose sand": ("wong-reece", 1.1504, 0.0, 2.0 * PSI / IN, 0.12 * PSI, 31.1, 1.5 * IN, 0.18, 0.32),
    "Dry sand": ("bekker", 1.1, 0.99e3, 1528.4e3, 1.04e3, 28.0, 0.05, 0.43, 0.32),
    "LETE sand": ("bekker", 0.79, 102e3, 5301e3, 1.3e3, 31.1, 0.05, 0.43, 0.32),
    "Heavy clay 1": ("bekker", 0.13, 12.70e3, 1556.0e3, 68.95e3, 34.0, 0.05, 0.43, 0.32),
}


def wheel(terrain, z0, slip, exit_lambda):
    law, n, m1, m2, c, phi_deg, K, c1, c2 = TERRAINS[terrain]
    k = (m1 / B + m2) if law == "bekker" else (m1 + B * m2) / B**n
    tan_phi = math.tan(math.radians(phi_deg))
    tf = math.acos(1 - z0 / R)
    tr = math.acos(1 - exit_lambda * z0 / R) if exit_lambda > 0 else 0.0
    tm = min(max((c1 + c2 * slip) * tf, -tr), tf)
    kappa = 1 - slip if slip >= 0 else 1 / (1 + slip)

    def p(t):
        if t < tm:  # equivalent angle of the rear region
            t = tf - (t + tr) / (tm + tr) * (tf - tm)
        z = R * (math.cos(t) - math.cos(tf))
        return k * z**n if z > 0 else 0.0

    def arc(t):
        return (tf - t) - kappa * (math.sin(tf) - math.sin(t))

    def tau(t):
        j = R * arc(t)
        return math.copysign(1.0, j) * (c + p(t) * tan_phi) * (1 - math.exp(-abs(j) / K))

    cuts = [-tr, tm, tf]
    if kappa > 1:  # braking: the shear changes sign where the arc is zero
        tc = math.acos(1 / kappa)
        if arc(-tr) * arc(min(tc, tf) - 1e-12) < 0:
            cuts.append(brentq(arc, -tr, min(tc, tf) - 1e-12, xtol=1e-15))
    cuts = sorted(set(cuts))

    def integral(f):
        total = 0.0
        for a, b in zip(cuts, cuts[1:]):
            if b > a:
                total += quad(f, a, b, epsabs=0, epsrel=1e-12, limit=400)[0]
        return total

    W = B * R * integral(lambda t: p(t) * math.cos(t) + tau(t) * math.sin(t))
    DP = B * R * integral(lambda t: tau(t) * math.cos(t) - p(t) * math.sin(t))
    M = B * R * R * integral(tau)
    return W, DP, M


def run(tool, command, terrain, exit_lambda, extra):
    args = [tool, command, "--terrain", terrain, "--stage", "wong-reece", "--theta-m", "entry",
            "--csv"] + (["--exit", "lambda", "--lambda", str(exit_lambda)] if exit_lambda > 0 else ["--exit", "none"]) + extra
    out = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    rows = [line for line in out.splitlines() if not line.startswith("#")]
    return next(csv.DictReader(io.StringIO("\n".join(rows))))


def main():
    tool = sys.argv[1]
    worst, checks, failures = 0.0, 0, []
    for terrain in TERRAINS:
        for exit_lambda in (0.0, 0.9):
            for z0 in (0.01, 0.04, 0.12):
                for slip in (0.0, 0.1, 0.3, 0.6, -0.3):
                    ref = wheel(terrain, z0, slip, exit_lambda)
                    row = run(tool, "contact", terrain, exit_lambda, ["--sinkage", repr(z0), "--slip", repr(slip)])
                    got = (float(row["W_N"]), float(row["DP_N"]), float(row["M_Nm"]))
                    scale = abs(ref[0]) + abs(ref[1]) + abs(ref[2]) / R
                    for name, g, r in zip(("W", "DP", "M"), got, ref):
                        e = abs(g - r) / max(abs(r), 1e-3 * scale)
                        worst = max(worst, e)
                        checks += 1
                        if e > TOL:
                            failures.append(f"{terrain} lambda={exit_lambda} z0={z0} slip={slip} {name}: {g} vs {r} ({e:.2e})")
            # given load: the reference solves W(z0) = load with brentq
            for load in (1500.0, 5493.6):
                for slip in (0.0, 0.3):
                    f = lambda z: wheel(terrain, z, slip, exit_lambda)[0] - load
                    if f(0.5 * R) < 0:
                        continue  # not carried within the sinkage limit
                    z_ref = brentq(f, 1e-7, 0.5 * R, xtol=1e-15, rtol=1e-14)
                    row = run(tool, "sinkage", terrain, exit_lambda, ["--load", repr(load), "--slip", repr(slip)])
                    e = abs(float(row["z0_m"]) - z_ref) / z_ref
                    worst = max(worst, e)
                    checks += 1
                    if e > TOL:
                        failures.append(f"{terrain} lambda={exit_lambda} load={load} slip={slip} z0: {row['z0_m']} vs {z_ref} ({e:.2e})")
    print(f"scipy reference: {checks} comparisons, worst relative difference {worst:.3g}")
    for f in failures:
        print("FAIL", f)
    passed = checks - len(failures)
    print(f"{passed} passed, {len(failures)} failed")
    return 1 if failures or checks == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
