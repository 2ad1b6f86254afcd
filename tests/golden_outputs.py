"""Golden outputs: the CSV of the README's commands and of examples/*.toml
agree with the files in tests/golden/ to 1e-12 relative, text fields
identical.  The files were written by the main of 2026-12-14 after issue 8;
the simulate runs other than report_constant_torque (which names RK4) again
after issue 11, when the default became the adaptive integrator at rtol 1e-7
with rows from its continuous extension; all but the two that solve no
pneumatic tyre again on 2026-12-15, when warm starts of the substitute
circle began carrying its slope (load balances moved by up to 1e-9, toward
the converged answer; the quarter cars by their integrators' step choice,
within rtol).  The simulate runs once more that day, when the kernels'
polynomials went to Estrin's scheme (results moved by ulps, the
integrators' step choices with them, within rtol), and steps over a path
stopped jumping its features (path_bump_and_soils moved by up to 1e-3 of
My, 3x closer to an rtol 1e-11 run), and when warm starts began from the
last pass's root estimate (r_star_root) and RK4's stages from their own
history (within the circle's tolerance), and again when the adaptive
integrators' warm starts came from a local fit of r* on the hub sinkage and
the slip (within rtol), and when cold circles began from a model of the
load (within the circle's tolerance).  path_bump_and_soils again on
2026-12-18, when the contact's depth on a path became the hub's distance
to the nearest ground point (issue 29: up to 3 mm deeper on the bump),
and lane_change when its steps began sampling the steer manoeuvre (by
2e-10, within rtol); the two sweeps when the flags column joined them (the
numbers unchanged).  A printed value carries only its
digits: where 1e-12 is finer than one unit in the golden text's last digit,
that unit is the tolerance (a result moved by 1e-15 can round to the
neighbouring printed value).  A change meant to alter results regenerates
them with --write and says so in its note.

Usage: golden_outputs.py TERRATYRE [--write]
"""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
GOLDEN = os.path.join(HERE, "golden")
RUNS = {
    "readme_simulate": ["simulate"],
    "readme_sweep": ["sweep", "--terrain", "LETE sand"],
    "readme_rubicon": ["sweep", "--terrain", "Rubicon sandy loam"],
}
for name in sorted(os.listdir(os.path.join(ROOT, "examples"))):
    if name.endswith(".toml"):
        RUNS["example_" + name[:-5]] = ["simulate", os.path.join(ROOT, "examples", name)]


def rows(text):
    """Data rows and the status line (other comments name versions and paths)."""
    return [l for l in text.splitlines() if not l.startswith("#") or l.startswith("# status:")]


def last_digit_unit(text):
    """One unit in the last printed digit of a number written in %g style."""
    mantissa, _, exponent = text.lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 10.0 ** ((int(exponent) if exponent else 0) - decimals)


def compare(want, got, tol=1e-12):
    if len(want) != len(got):
        return f"{len(got)} rows, golden {len(want)}"
    for n, (a, b) in enumerate(zip(want, got)):
        fa, fb = a.split(","), b.split(",")
        if len(fa) != len(fb):
            return f"row {n}: {len(fb)} fields, golden {len(fa)}"
        for x, y in zip(fa, fb):
            try:
                fx, fy = float(x), float(y)
            except ValueError:
                if x != y:
                    return f"row {n}: text '{y}', golden '{x}'"
                continue
            if abs(fx - fy) > max(tol * max(abs(fx), abs(fy)), 1.000001 * last_digit_unit(x)):
                return f"row {n}: {fy!r} against golden {fx!r}"
    return None


def main():
    tt, write = sys.argv[1], "--write" in sys.argv
    passed = failed = 0
    with tempfile.TemporaryDirectory() as tmp:
        for name, args in RUNS.items():
            out = os.path.join(tmp, name + ".csv")
            subprocess.run([tt] + args + ["-o", out], check=False, capture_output=True)
            got = rows(open(out).read())
            path = os.path.join(GOLDEN, name + ".csv")
            if write:
                open(path, "w").write("\n".join(got) + "\n")
                continue
            why = compare(rows(open(path).read()), got)
            if why:
                failed += 1
                print(f"FAIL {name}: {why}")
            else:
                passed += 1
    if not write:
        print(f"golden outputs: {passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
