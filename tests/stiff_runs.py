"""Stiff runs: the default integrator against tight references on every
library terrain at constant torques of 100, 300, 500 and 1000 N m (the
default scenario otherwise, 4 s).

The references are independent methods: ROS34PW2 at rtol 1e-10 (an
implicit method), and with --rk4 also RK4 at a step far below its stability
limit (step x stiffness <= 1, a third of the limit, found from a first RK4 run).  The end
state (v, omega, hub sinkage) must agree to 1e-4 relative for the default
integrator and to 1e-6 between the references, or both must say the wheel
is immobilised at times within 1 ms.  Relative errors are taken against
max(|reference|, floor) with floors of 1e-3 m/s, 1e-3 rad/s and 1e-4 m, so
a stalled car's near-zero speed is compared on a physical scale.

A stall on a strong soil can make the wheel-spin stiffness reach ~3e6 1/s
(Heavy clay 1), where RK4 needs steps of 3e-7 s (50 million force
evaluations for 4 s); --rk4-min-step S (default 1e-5) skips the RK4
reference where it would need a smaller step, and says so.

Usage: stiff_runs.py TERRATYRE [--rk4 [--rk4-min-step S]] [--terrains N|FIRST:LAST]
"""
import concurrent.futures
import os
import re
import subprocess
import sys
import tempfile

TORQUES = (100, 300, 500, 1000)
FLOORS = (1e-3, 1e-3, 1e-4)  # v [m/s], omega [rad/s], hub sinkage [m]


def terrains(tt):
    out = subprocess.run([tt, "terrains"], capture_output=True, text=True, check=True).stdout
    names = []
    for line in out.splitlines()[1:]:
        if not line.strip():
            break
        names.append(re.split(r"\s{2,}", line.strip())[0])
    return names


def run(tt, tmp, terrain, torque, args):
    """The end state and verdict of one run: (v, omega, hub), 'end'|'immobilised', t, evaluations."""
    out = os.path.join(tmp, f"{abs(hash((terrain, torque, tuple(args))))}.csv")
    proc = subprocess.run([tt, "simulate", "--terrain", terrain, "--torque", str(torque), "--end", "4",
                           "--output-interval", "0.5", "--allow-large", "-o", out] + args,
                          capture_output=True, text=True)
    rows = [l for l in open(out).read().splitlines() if l and not l.startswith("#") and not l.startswith("t_s")]
    last = [float(v) for v in rows[-1].split(",")]
    status = open(out).read().splitlines()[-1]
    evals = int(re.search(r"(\d+) force evaluations", proc.stderr).group(1))
    hl = re.search(r"step x stiffness up to ([0-9.e+-]+)", proc.stderr)
    t_end = float(re.search(r"t = ([0-9.e+-]+) s", status).group(1))
    verdict = "immobilised" if "immobilised" in status else ("end" if "end time" in status else status)
    return {"state": (last[2], last[3], last[5]), "verdict": verdict, "t": t_end, "evals": evals,
            "h_lambda": float(hl.group(1)) if hl else None, "rc": proc.returncode}


def worst(a, b):
    return max(abs(x - y) / max(abs(y), f) for x, y, f in zip(a["state"], b["state"], FLOORS))


def agree(a, b, tol):
    if a["verdict"] == "immobilised" or b["verdict"] == "immobilised":
        return a["verdict"] == b["verdict"] and abs(a["t"] - b["t"]) <= 1e-3, abs(a["t"] - b["t"])
    e = worst(a, b)
    return a["verdict"] == b["verdict"] == "end" and e <= tol, e


def rk4_reference(tt, tmp, terrain, torque, min_step):
    """RK4 at a step whose own run kept step x stiffness <= 1: a coarser run's
    trajectory can miss the stiffest part, so the step is refined until the
    run that is used confirms it."""
    step = 1e-4
    for _ in range(5):
        r = run(tt, tmp, terrain, torque, ["--integrator", "rk4", "--dt", f"{step:.3g}"])
        hl = r["h_lambda"] or 0.0
        if hl <= 1.0:
            return r, step
        step = float(f"{0.9 * step / hl:.3g}")
        if step < min_step:
            return None, step
    return None, step


def case(tt, tmp, terrain, torque, with_rk4, min_step):
    res = {"default": run(tt, tmp, terrain, torque, []),
           "implicit": run(tt, tmp, terrain, torque, ["--integrator", "rosenbrock", "--rtol", "1e-10",
                                                      "--atol", "1e-12"])}
    if with_rk4:
        res["rk4"], res["rk4_step"] = rk4_reference(tt, tmp, terrain, torque, min_step)
    return terrain, torque, res


def main():
    tt = sys.argv[1]
    with_rk4 = "--rk4" in sys.argv
    min_step = float(sys.argv[sys.argv.index("--rk4-min-step") + 1]) if "--rk4-min-step" in sys.argv else 1e-5
    skipped = 0
    names = terrains(tt)
    if "--terrains" in sys.argv:  # FIRST:LAST (0-based, inclusive) or a count
        spec = sys.argv[sys.argv.index("--terrains") + 1]
        first, _, last = spec.rpartition(":") if ":" in spec else ("0", "", str(int(spec) - 1))
        names = names[int(first): int(last) + 1]
    failed = 0
    worst_default = worst_refs = 0.0
    with tempfile.TemporaryDirectory() as tmp, concurrent.futures.ThreadPoolExecutor(os.cpu_count()) as pool:
        jobs = [pool.submit(case, tt, tmp, n, q, with_rk4, min_step) for n in names for q in TORQUES]
        print(f"{'terrain':24s} {'T':>5s} {'verdict':>12s} {'default':>9s} {'evals':>7s} {'implicit':>8s}"
              + ("   rk4 step  rk4 vs implicit" if with_rk4 else ""))
        for job in jobs:
            terrain, torque, r = job.result()
            ok, e = agree(r["default"], r["implicit"], 1e-4)
            line = (f"{terrain:24s} {torque:5d} {r['implicit']['verdict']:>12s} {e:9.2e} "
                    f"{r['default']['evals']:7d} {r['implicit']['evals']:8d}")
            if r["default"]["verdict"] == "end":
                worst_default = max(worst_default, e)
            if with_rk4 and r["rk4"] is None:
                skipped += 1
                line += f"   {r['rk4_step']:.2e}  (RK4 skipped: step below {min_step:g} s)"
            elif with_rk4:
                ok2, e2 = agree(r["rk4"], r["implicit"], 1e-6)
                line += f"   {r['rk4_step']:.2e}  {e2:.2e}"
                ok = ok and ok2
                if r["rk4"]["verdict"] == "end":
                    worst_refs = max(worst_refs, e2)
            if not ok:
                failed += 1
                line += "   FAIL"
            print(line)
    print(f"stiff runs: {len(jobs) - failed} passed, {failed} failed; worst default vs implicit "
          f"reference {worst_default:.2e}"
          + (f", worst RK4 vs implicit {worst_refs:.2e} ({skipped} too stiff for RK4)" if with_rk4 else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
