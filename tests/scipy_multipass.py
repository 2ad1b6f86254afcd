#!/usr/bin/python3
"""Independent reference for the multipass reload law (terratyre/contact.h,
tt_terrain_state): the rigid classic Wong-Reece wheel (theta_m from the
entry angle, exit none) on a rutted soil, written from the law alone with
scipy.integrate.quad and scipy.optimize.brentq:

  the rut's surface  z_s = max(0, z_u - p_u / (k0 + Au z_u)),
  below it           p = (p_u / (z_u - z_s)) z'        for z' <= z_u - z_s,
                     p = max(p_u, k (z' + z_s)^n)       beyond,

z' the depth below the rut's surface.  Compared with `terratyre contact
--rut` (W, DP, M at a hub sinkage) and with `terratyre multipass` (the
chain of load balances and states, pass by pass), to 1e-6.
Usage: scipy_multipass.py TERRATYRE
"""
import csv
import io
import math
import subprocess
import sys
import warnings

from scipy.integrate import IntegrationWarning, quad
from scipy.optimize import brentq

TOL = 1e-6
warnings.simplefilter("ignore", IntegrationWarning)
R, B = 0.4, 0.3
# law bekker: n, kc, kphi, c [Pa], phi [deg], K [m], c1, c2 (the built-in values)
TERRAINS = {
    "LETE sand": (0.79, 102e3, 5301e3, 1.3e3, 31.1, 0.05, 0.43, 0.32),
    "Dry sand": (1.1, 0.99e3, 1528.4e3, 1.04e3, 28.0, 0.05, 0.43, 0.32),
}
K0 = 0.0


def surface(au, zu, pu):
    ku = K0 + au * zu
    return max(0.0, zu - pu / ku) if ku > 0 else 0.0


def wheel(terrain, au, z0, slip, state):
    n, kc, kphi, c, phi_deg, K, c1, c2 = TERRAINS[terrain]
    k = kc / B + kphi
    tan_phi = math.tan(math.radians(phi_deg))
    tf = math.acos(1 - z0 / R)
    tm = min(max((c1 + c2 * slip) * tf, 0.0), tf)
    kappa = 1 - slip
    zu, pu = state if state else (0.0, 0.0)
    rutted = zu > 0 and pu > 0
    zs = surface(au, zu, pu) if rutted else 0.0
    du = zu - zs

    def law(z):
        if z <= 0:
            return 0.0
        if rutted and z <= du:
            return pu / du * z
        v = k * (z + zs) ** n
        return max(pu, v) if rutted else v

    def depth(t):
        if t < tm:
            t = tf - t / tm * (tf - tm) if tm > 0 else tf
        return R * (math.cos(t) - math.cos(tf))

    p = lambda t: law(depth(t))
    tau = lambda t: (c + p(t) * tan_phi) * (1 - math.exp(-R * ((tf - t) - kappa * (math.sin(tf) - math.sin(t))) / K))
    cuts = [0.0, tm, tf]
    if rutted and du < z0:  # the reload line meets the loading curve: a kink
        front = math.acos(math.cos(tf) + du / R)
        cuts.append(front)
        if tm > 0:  # the rear region's equivalent angle reaches it too
            cuts.append(tm * (tf - front) / (tf - tm))
    cuts = sorted(x for x in set(cuts) if 0.0 <= x <= tf)

    def integral(f):
        return sum(quad(f, a, b, epsabs=0, epsrel=1e-12, limit=400)[0] for a, b in zip(cuts, cuts[1:]) if b > a)

    W = B * R * integral(lambda t: p(t) * math.cos(t) + tau(t) * math.sin(t))
    DP = B * R * integral(lambda t: tau(t) * math.cos(t) - p(t) * math.sin(t))
    M = B * R * R * integral(tau)
    return W, DP, M


def cli(tool, args):
    done = subprocess.run([tool] + args + ["--stage", "wong-reece", "--theta-m", "entry", "--exit", "none"],
                          capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(args)}: {done.stderr.strip()}")
    rows = [line for line in done.stdout.splitlines() if not line.startswith("#")]
    return list(csv.DictReader(io.StringIO("\n".join(rows))))


def rel(a, b):
    return abs(a - b) / max(abs(b), 1e-9)


def main():
    tool = sys.argv[1]
    failures, worst, count = [], 0.0, 0
    for terrain in TERRAINS:
        n, kc, kphi = TERRAINS[terrain][:3]
        k = kc / B + kphi
        for au in (5.03e8, 5e10):
            zu = 0.03
            pu = k * zu ** n
            for z0 in (0.002, 0.01, 0.04):
                for slip in (0.1, 0.5):
                    ref = wheel(terrain, au, z0, slip, (zu, pu))
                    row = cli(tool, ["contact", "--terrain", terrain, "--set", f"Au={au}", "--set", "k0=0",
                                     "--sinkage", str(z0), "--slip", str(slip), "--rut", f"{zu},{pu!r}", "--csv"])[0]
                    for name, r, key in zip(("W", "DP", "M"), ref, ("W_N", "DP_N", "M_Nm")):
                        e = abs(float(row[key]) - r) / max(abs(r), 1e-3 * abs(ref[0]))
                        worst, count = max(worst, e), count + 1
                        if e > TOL:
                            failures.append(f"{terrain} Au {au} z0 {z0} slip {slip} {name}: {row[key]} vs {r} ({e:.1e})")
        # the chain of passes
        for au in (5.03e8, 5e10):
            slip, load, passes = 0.2, 5493.6, 3
            rows = cli(tool, ["multipass", "--terrain", terrain, "--set", f"Au={au}", "--set", "k0=0",
                              "--passes", str(passes), "--load", str(load), "--slip", str(slip)])
            state = None
            for i in range(passes):
                zs = surface(au, *state) if state else 0.0
                z0 = brentq(lambda z: wheel(terrain, au, z, slip, state)[0] - load, 1e-7, 0.3, xtol=1e-15, rtol=1e-15)
                deepest = zs + z0
                zu_prev, pu_prev = state if state else (0.0, 0.0)
                if deepest > zu_prev:
                    state = (deepest, max(pu_prev, k * deepest ** n))
                got = rows[i]
                pairs = (("hub_sinkage_m", zs + z0), ("loaded_depth_m", state[0]), ("loaded_pressure_Pa", state[1]),
                         ("rut_depth_m", surface(au, *state)))
                for key, r in pairs:
                    e = rel(float(got[key]), r) if r > 1e-9 else abs(float(got[key]) - r)
                    worst, count = max(worst, e), count + 1
                    if e > TOL:
                        failures.append(f"{terrain} Au {au} pass {i + 1} {key}: {got[key]} vs {r} ({e:.1e})")
            print(f"{terrain}, Au {au:g}: hub depths " + ", ".join(f"{float(r['hub_sinkage_m']):.6f}" for r in rows)
                  + " m; extra sinkage " + ", ".join(f"{float(r['extra_sinkage_m']):.6f}" for r in rows) + " m")
    print(f"scipy multipass: {count} comparisons, worst relative difference {worst:.2e} (tolerance {TOL:g})")
    for f in failures:
        print("FAIL", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
