#!/usr/bin/python3
"""Independent reference for the wheel under a slip angle (docs/steering.md).

Written from MODEL.md (sections 2-10) and the combined-slip equations of
docs/steering.md with scipy.integrate.quad and scipy.optimize.brentq, not
from the C code: the rigid wheel with lugs (stage tread) and the full
pneumatic model (substitute circle, lugs, elastic return, Wong-Reece
theta_m), isotropic shear and mobilised side-wall bulldozing, plus
independent shear and full bulldozing on the rigid wheel.  Compared with
`terratyre contact` / `terratyre sinkage --slip-angle` on F_x, F_y, F_z, M_y,
M_z (and z0 at a given load) to 1e-6 relative to the force scale.
Where quad meets a kink it is not told about (the lug shear's switch between
rubber and soil), its adaptivity finds it; the tolerance below is what the
agreement shows.  Run with Debian's python3: scipy_steering.py TERRATYRE
"""
import csv
import io
import math
import subprocess
import sys
import warnings
from concurrent.futures import ProcessPoolExecutor

from scipy.integrate import IntegrationWarning, quad
from scipy.optimize import brentq

TOL = 1e-6
warnings.simplefilter("ignore", IntegrationWarning)
R, B, T, A, MU, KT = 0.4, 0.3, 0.03, 0.4, 0.5, 350000.0  # the default tyre
LBF, IN = 4.4482216152605, 0.0254
PSI = LBF / IN**2
K0, AU = 0.0, 503000e3  # the library's assumed unloading (k0 [N/m^3], Au [N/m^4])

# name: (law, n, moduli..., c [Pa], phi [deg], K [m], c1, c2, gamma [N/m^3])
TERRAINS = {
    "Dry sand": ("bekker", 1.1, 0.99e3, 1528.4e3, 1.04e3, 28.0, 0.05, 0.43, 0.32, 15.7e3),
    "LETE sand": ("bekker", 0.79, 102e3, 5301e3, 1.3e3, 31.1, 0.05, 0.43, 0.32, 15.7e3),
    "Sandy loam 1": ("bekker", 0.7, 5.27e3, 1515.0e3, 1.72e3, 29.0, 0.05, 0.43, 0.32, 15.7e3),
    "Clayey soil 1": ("bekker", 0.5, 13.19e3, 692.15e3, 4.14e3, 13.0, 0.05, 0.43, 0.32, 15.7e3),
    "Compact sand": ("wong-reece", 0.4706, 20 * PSI, 2.5 * PSI / IN, 0.10 * PSI, 33.3, 1.5 * IN, 0.43, 0.32,
                     0.0575 * LBF / IN**3),
}


def integral(f, cuts):
    total = 0.0
    for a, b in zip(cuts, cuts[1:]):
        if b > a:
            total += quad(f, a, b, epsabs=0, epsrel=1e-11, limit=500)[0]
    return total


class Wheel:
    """One contact: terrain, hub sinkage z0, slip, slip angle beta [rad]."""

    def __init__(self, terrain, z0, slip, beta, shear="isotropic", side="mobilised", ky=None, lugs=True,
                 wall_friction="none"):
        law, n, m1, m2, c, phi_deg, K, c1, c2, gamma = TERRAINS[terrain]
        self.k = (m1 / B + m2) if law == "bekker" else (m1 + B * m2) / B**n
        self.n, self.c, self.K, self.Ky = n, c, K, ky if ky else K
        self.phi = math.radians(phi_deg)
        self.tan_phi = math.tan(self.phi)
        self.t = T if lugs else 0.0
        self.lugs, self.shear, self.side, self.wall_friction = lugs, shear, side, wall_friction
        self.z0, self.slip, self.beta = z0, slip, beta
        self.kappa = 1 - slip if slip >= 0 else 1 / (1 + slip)
        self.tf = math.acos(1 - z0 / R)
        # elastic return (MODEL.md 5): the rim leaves where Wong's unloading line reaches 0
        pu, ku = self.k * z0**n, K0 + AU * z0
        ze = max(0.0, z0 - pu / ku)
        self.tr = min(math.acos(min(1.0, math.cos(self.tf) + ze / R)), self.tf)
        tm = (c1 + c2 * slip) * (self.tf + self.tr) - self.tr
        self.tm = min(max(tm, -self.tr), self.tf)
        xc = math.pi / 4 - self.phi / 2
        d1 = 1 / math.tan(xc) + math.tan(xc + self.phi)
        d2 = 1 / math.tan(xc) + math.tan(self.phi) / math.tan(xc) ** 2
        self.rb = lambda h: d1 * (c * h + 0.5 * d2 * gamma * h * h)
        self.centre = None  # rigid: the rim itself

    def rho(self, t):
        """Loaded radius along the ray at t: the rim, or the substitute circle (never beyond r)."""
        if self.centre is None:
            return R
        cx, cy, rs = self.centre
        uc = math.sin(t) * cx - math.cos(t) * cy
        return min(R, uc + math.sqrt(uc * uc - (cx * cx + cy * cy - rs * rs)))

    def depth(self, t, lug):
        e = self.t if lug else 0.0
        return (self.rho(t) + e) * math.cos(t) - (R + e) * math.cos(self.tf)

    def pressure(self, t, lug):
        if t < self.tm:  # the rear region's equivalent angle (MODEL.md 6)
            t = self.tf - (t + self.tr) / (self.tm + self.tr) * (self.tf - self.tm)
        z = self.depth(t, lug)
        return self.k * z**self.n if z > 0 else 0.0

    def shears(self, t, lug):
        """(tau_x, tau_y) on the base or the lug tips at t."""
        re = R + (self.t if lug else 0.0)
        ax = (self.tf - t) - self.kappa * (math.sin(self.tf) - math.sin(t))
        ay = self.kappa * (self.tf - t) * math.tan(self.beta)
        p = self.pressure(t, lug)
        s = self.c + p * self.tan_phi
        cap = MU * p if lug else math.inf
        if self.shear == "isotropic":
            h = math.hypot(ax, ay)
            if h == 0:
                return 0.0, 0.0
            mag = min(cap, s * (1 - math.exp(-re * h / self.K)))
            return mag * ax / h, -mag * ay / h
        tx = math.copysign(min(cap, s * (1 - math.exp(-re * abs(ax) / self.K))), ax)
        ty = -math.copysign(min(cap, s * (1 - math.exp(-re * abs(ay) / self.Ky))), ay)
        return tx, ty

    def wall(self, t):
        """The side wall's bulldozing per radian: R_b(h) dx/dtheta (mobilised, full-horizontal), or
        Ishigami's published R_b(h) (R - h cos theta) (full)."""
        h = max(0.0, self.depth(t, False))
        if self.side == "full":
            return self.rb(h) * (self.rho(t) - h * math.cos(t))
        x = lambda u: self.rho(u) * math.sin(u)
        d = 1e-6
        dx = (x(t + d) - x(t - d)) / (2 * d)
        m = 1.0
        if self.side == "wall-travel":  # the wall's travel into the soil met at the front
            modulus = self.K if self.shear == "isotropic" else self.Ky
            travel = abs((R * math.sin(self.tf) - self.rho(t) * math.sin(t)) * math.tan(self.beta))
            m = 1 - math.exp(-travel / modulus)
        if self.side == "mobilised":
            modulus = self.K if self.shear == "isotropic" else self.Ky  # the lateral shear's
            m = 1 - math.exp(-R * abs(self.kappa * (self.tf - t) * math.tan(self.beta)) / modulus)
        return m * self.rb(h) * dx

    def forces(self):
        cuts = sorted({-self.tr, min(max(0.0, -self.tr), self.tf), self.tm, self.tf})
        parts = [(1 - A, False), (A, True)] if self.lugs else [(1.0, False)]
        W = DP = M = Fy = Mz = 0.0
        for weight, lug in parts:
            e = self.t if lug else 0.0
            Rr = lambda t: self.rho(t) + e
            W += weight * integral(lambda t: Rr(t) * (self.pressure(t, lug) * math.cos(t)
                                                     + self.shears(t, lug)[0] * math.sin(t)), cuts)
            DP += weight * integral(lambda t: Rr(t) * (self.shears(t, lug)[0] * math.cos(t)
                                                      - self.pressure(t, lug) * math.sin(t)), cuts)
            M += weight * integral(lambda t: Rr(t) ** 2 * self.shears(t, lug)[0], cuts)
            Fy += weight * integral(lambda t: Rr(t) * self.shears(t, lug)[1], cuts)
            Mz += weight * integral(lambda t: Rr(t) ** 2 * math.sin(t) * self.shears(t, lug)[1], cuts)
        W, DP, M, Fy, Mz = (B * v for v in (W, DP, M, Fy, Mz))
        if self.beta != 0 and self.side != "none":
            sign = -math.copysign(1.0, self.beta)
            Fb = integral(self.wall, cuts)
            Fy += sign * Fb
            Mz += sign * integral(lambda t: self.wall(t) * self.rho(t) * math.sin(t), cuts)
            if self.wall_friction == "soil":  # tan(phi) F_b along -x at y = +-b/2, the leading side
                DP -= self.tan_phi * Fb
                Mz += math.copysign(1.0, self.beta) * 0.5 * B * self.tan_phi * Fb
        return W, DP, M, Fy, Mz

    def set_circle(self, rs):
        """The substitute circle of radius rs through the entry and exit points (MODEL.md 8)."""
        ex, ey = R * math.sin(self.tf), -R * math.cos(self.tf)
        xx, xy = -R * math.sin(self.tr), -R * math.cos(self.tr)
        mx, my = (ex + xx) / 2, (ey + xy) / 2
        L = math.hypot(ex - xx, ey - xy)
        nx, ny = -(ey - xy) / L, (ex - xx) / L  # a normal of the chord
        if nx * (0 - mx) + ny * (0 - my) < 0:  # toward the hub's side
            nx, ny = -nx, -ny
        d = math.sqrt(rs * rs - (L / 2) ** 2)
        self.centre = (mx + d * nx, my + d * ny, rs)


def pneumatic(wheel):
    """r* where the deflection of the load it carries gives r* again (S 18-19), by brentq."""
    def next_radius(rs):
        if rs <= R * (1 + 1e-13):
            wheel.centre = None
        else:
            wheel.set_circle(rs)
        f0 = max(wheel.forces()[0], 0.0) / KT
        q = f0 / wheel.z0
        return R * (math.sqrt(1 + q) + math.sqrt(q)) ** 2
    hi = next_radius(R)
    lo = R * (1 + 1e-12)
    rs = brentq(lambda r: next_radius(r) - r, lo, hi, xtol=1e-14 * R, rtol=1e-14)
    wheel.set_circle(rs)
    return wheel.forces()


def reference(case):
    kind, terrain, value, slip, beta_deg, opts = case
    full = opts.get("full", False)

    def at(z0):
        w = Wheel(terrain, z0, slip, math.radians(beta_deg), **{k: v for k, v in opts.items() if k != "full"})
        return pneumatic(w) if full else w.forces()
    if kind == "contact":
        return value, at(value)
    z = brentq(lambda z0: at(z0)[0] - value, 1e-6, 0.5 * R, xtol=1e-15, rtol=1e-13)
    return z, at(z)


def run(tool, case):
    kind, terrain, value, slip, beta_deg, opts = case
    args = [tool, kind, "--terrain", terrain, "--slip", repr(slip), "--slip-angle", repr(beta_deg), "--csv",
            "--sinkage" if kind == "contact" else "--load", repr(value),
            "--stage", "full" if opts.get("full") else "tread"]
    if opts.get("shear") == "independent":
        args += ["--lateral-shear", "independent"]
    if opts.get("ky"):
        args += ["--set", f"Ky={opts['ky']}"]
    if opts.get("side"):
        args += ["--bulldozing", opts["side"]]
    if opts.get("wall_friction"):
        args += ["--wall-friction", opts["wall_friction"]]
    done = subprocess.run(args, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(args)}: exit {done.returncode}: {done.stderr.strip()}")
    rows = [line for line in done.stdout.splitlines() if not line.startswith("#")]
    row = next(csv.DictReader(io.StringIO("\n".join(rows))))
    return float(row["z0_m"]), tuple(float(row[k]) for k in ("W_N", "DP_N", "M_Nm", "Fy_N", "Mz_Nm"))


def cases():
    out = []
    for terrain in TERRAINS:
        for full in (False, True):
            for slip in (-0.5, 0.0, 0.3, 0.9):
                for beta in (0.0, 5.0, 15.0, 30.0):
                    out.append(("contact", terrain, 0.03, slip, beta, {"full": full}))
            for slip, beta in ((0.2, 10.0), (-0.3, 25.0)):
                out.append(("sinkage", terrain, 3000.0, slip, beta, {"full": full}))
        # the other options, on the rigid wheel
        out.append(("contact", terrain, 0.03, 0.3, 20.0, {"shear": "independent", "ky": 0.03}))
        out.append(("contact", terrain, 0.03, -0.2, 8.0, {"shear": "independent"}))
        out.append(("contact", terrain, 0.03, 0.3, 20.0, {"side": "full"}))
        out.append(("contact", terrain, 0.03, 0.3, 20.0, {"side": "full-horizontal"}))
        out.append(("contact", terrain, 0.03, 0.3, 20.0, {"side": "wall-travel"}))
        out.append(("contact", terrain, 0.03, -0.95, 10.0, {"side": "wall-travel"}))
        out.append(("contact", terrain, 0.03, -0.4, 3.0, {"side": "wall-travel", "full": True}))
        out.append(("contact", terrain, 0.03, 0.3, 20.0, {"side": "wall-travel", "wall_friction": "soil"}))
        out.append(("contact", terrain, 0.03, -0.6, -35.0, {"wall_friction": "soil"}))
        out.append(("contact", terrain, 0.03, 0.3, 20.0, {"side": "full", "full": True}))
    return out


def main():
    tool = sys.argv[1]
    todo = cases()
    with ProcessPoolExecutor() as pool:
        refs = list(pool.map(reference, todo))
    names = ("F_z", "F_x", "-M_y", "F_y", "M_z")
    worst, checks, failures = {}, 0, []
    for case, (z_ref, ref) in zip(todo, refs):
        z, got = run(tool, case)
        scale = abs(ref[0]) + abs(ref[1]) + abs(ref[3]) + (abs(ref[2]) + abs(ref[4])) / R
        label = f"{case[0]} {case[1]} {case[2]} slip={case[3]} beta={case[4]} {case[5]}"
        errs = [abs(g - r) / scale for g, r in zip(got, ref)]
        if case[0] == "sinkage":
            errs.append(abs(z - z_ref) / z_ref)
        for name, e in zip(names + ("z0",), errs):
            key = ("pneumatic " if case[5].get("full") else "rigid ") + name
            worst[key] = max(worst.get(key, 0.0), e)
            checks += 1
            if e > TOL:
                failures.append(f"{label} {name}: {e:.2e}")
    for key in sorted(worst):
        what = "relative" if key.endswith("z0") else "of the force scale"
        print(f"scipy steering reference, {key}: worst {worst[key]:.2e} {what}")
    for f in failures:
        print("FAIL", f)
    print(f"{len(todo)} cases, {checks - len(failures)} of {checks} comparisons within {TOL:g}")
    return 1 if failures or checks == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
