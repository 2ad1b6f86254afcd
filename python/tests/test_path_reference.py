"""The quarter car over a path at realistic slopes against SciPy's Radau.

The equations are written here from MODEL.md 11 and docs/terrain_path.md,
over the library's contact (terratyre.contact):

- the hub's depth below the ground z = r - d, with d the hub's distance to
  the nearest ground point (found here by SciPy's bounded Brent search on a
  smooth bump, piece by piece on a ramp), and a the slope of the normal
  from that point to the hub;
- the tangential force T = thrust - compaction clamp(v / slip_speed, -1, 1)
  and the normal force W, turned into the car's axes by a;
- M_y = M (shear) or T r (fx-r);
- gravity m g into the ground, suspension between wheel and body.

An 8 cm bump over 2 m (steepest 7.2 deg) and a 13 deg ramp, each crossed
under a constant torque.  States and forces agree to 1e-6 of their scale.
"""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import terratyre as tt

R, MW, MB, K, C, INERTIA = 0.4, 60.0, 500.0, 30e3, 2.5e3, 1.0
RHO_A_CD, G, SLIP_SPEED = 1.225 * 0.7 * 0.4, 9.81, 0.01
TOL = 1e-6


def bump(start, length, height):
    """A raised cosine: the nearest ground point by Newton's method on the
    distance's stationarity, (g - px) - (pz - h(g)) h'(g) = 0."""
    w = 2.0 * math.pi / length

    def h(x):
        if not 0.0 < (x - start) / length < 1.0:
            return 0.0, 0.0, 0.0
        s, c = math.sin(w * (x - start)), math.cos(w * (x - start))
        return 0.5 * height * (1.0 - c), 0.5 * height * w * s, 0.5 * height * w * w * c

    def nearest(px, pz):
        g = px
        for _ in range(50):
            hg, d1, d2 = h(g)
            step = ((g - px) - (pz - hg) * d1) / (1.0 + d1 * d1 - (pz - hg) * d2)
            g -= step
            if abs(step) < 1e-15:
                break
        return g, h(g)[0]
    return nearest


def ramp(start, length, height):
    """Level, a straight rise, level: the nearest point of each piece."""
    def nearest(px, pz):
        pieces = [((start - 1e3, 0.0), (start, 0.0)), ((start, 0.0), (start + length, height)),
                  ((start + length, height), (start + length + 1e3, height))]
        best = None
        for (ax, az), (bx, bz) in pieces:
            ux, uz = bx - ax, bz - az
            t = min(1.0, max(0.0, ((px - ax) * ux + (pz - az) * uz) / (ux * ux + uz * uz)))
            g = (ax + t * ux, az + t * uz)
            if best is None or math.dist(g, (px, pz)) < math.dist(best, (px, pz)):
                best = g
        return best
    return nearest


def flat(px, pz):
    return px, 0.0


def slip_of(v, omega):
    rw = R * omega
    return min(1.0, max(-1.0, (rw - v) / max(abs(rw), abs(v), SLIP_SPEED)))


def reference(profile, torque, wheel_torque, end, times, start):
    terrain, tyre, model = tt.Terrain.library("LETE sand"), tt.Tyre(), tt.Model("wong-reece")
    nearest = profile

    def forces(y):
        x, v, omega, xw, vw, xq, vq = y
        gx, gz = nearest(x, R - xw)
        d = math.dist((x, R - xw), (gx, gz))
        sin_a, cos_a = (gx - x) / d, (R - xw - gz) / d
        z = R - d
        if z <= 0.0:
            return 0.0, 0.0, 0.0, z
        c = tt.contact(terrain, tyre, model, sinkage=float(z), slip=float(slip_of(v, omega)))
        tangential = c["thrust_N"] - c["compaction_N"] * min(1.0, max(-1.0, v / SLIP_SPEED))
        my = c["M_Nm"] if wheel_torque == "shear" else tangential * R
        return (tangential * cos_a - c["W_N"] * sin_a, tangential * sin_a + c["W_N"] * cos_a, my, z)

    def rhs(t, y):
        x, v, omega, xw, vw, xq, vq = y
        fx, fz, my, _ = forces(y)
        stretch = xw - xq
        return [v, (fx - 0.5 * RHO_A_CD * v * abs(v)) / (MW + MB), (torque - my) / INERTIA,
                vw, (MW * G - fz - K * stretch - C * (vw - vq)) / MW,
                vq, (MB * G + K * stretch - C * (vq - vw)) / MB]

    run = solve_ivp(rhs, (0.0, end), [0.0, *start, 0.0, 0.0, 0.0, 0.0], method="Radau", rtol=1e-11,
                    atol=1e-12, t_eval=times)
    assert run.status == 0, run.message
    return run.y.T, np.array([forces(s) for s in run.y.T])


SCENARIO = """[terrain]
name = "LETE sand"
[model]
stage = "wong-reece"
wheel_torque = "{wheel_torque}"
[torque]
kind = "constant"
value = {torque}
[initial]
speed = {start[0]}
omega = {start[1]}
[run]
end_time = {end}
output_interval = 0.05
rtol = 1e-11
atol = 1e-13
[path]
{path}
"""


@pytest.mark.parametrize("name, path, profile, torque, wheel_torque, end, start, travel", [
    ("8 cm bump over 2 m", 'profile = "bump"\nstart = 1.5\nlength = 2\nheight = 0.08', bump(1.5, 2.0, 0.08),
     600.0, "shear", 5.0, (1.0, 2.5), 4.0),
    ("13 deg ramp", f'profile = "ramp"\nstart = 1.5\nlength = 1\nheight = {math.tan(math.radians(13)):.17g}',
     ramp(1.5, 1.0, math.tan(math.radians(13))), 800.0, "fx-r", 3.0, (1.0, 2.5), 4.0),
    # M_y = F_x r with the compaction resistance faded below slip_speed
    ("a creep below slip_speed, fx-r", 'profile = "flat"', flat, 150.0, "fx-r", 3.0, (0.005, 0.0), 0.0),
])
def test_path_against_radau(name, path, profile, torque, wheel_torque, end, start, travel):
    run = tt.simulate(text=SCENARIO.format(wheel_torque=wheel_torque, torque=torque, end=end, path=path,
                                           start=start))
    assert run.status == "ok", run.message
    t = np.asarray(run["t_s"])
    states, outputs = reference(profile, torque, wheel_torque, end, t, start)
    assert states[-1, 0] >= travel, "the car must cross the whole feature"
    got = {"x_m": states[:, 0], "v_mps": states[:, 1], "omega_radps": states[:, 2],
           "body_position_m": states[:, 5], "Fx_N": outputs[:, 0], "Fz_N": outputs[:, 1],
           "My_Nm": outputs[:, 2], "hub_sinkage_m": outputs[:, 3]}
    worst = {}
    for column, want in got.items():
        have = np.asarray(run[column])
        worst[column] = float(np.max(np.abs(have - want)) / np.max(np.abs(want)))
    print(name, {k: f"{v:.2e}" for k, v in worst.items()}, "end", states[-1, :3])
    assert max(worst.values()) < TOL, worst
