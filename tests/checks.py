"""What the Python test scripts share: a check that records its outcome, and
the closing line that ctest's log and the CI summary read.

    from checks import check, finish
    check(abs(got - want) < 1e-9, f"W = {got} against {want}")
    sys.exit(finish("my test"))
"""
import sys

failures = []
_passed = [0]


def check(ok, what, quiet=False):
    """Records one check; prints it unless quiet (a failure always prints)."""
    if ok:
        _passed[0] += 1
    else:
        failures.append(what)
    if not ok or not quiet:
        print(("ok: " if ok else "FAIL: ") + what, flush=True)
    return ok


def finish(name):
    """Prints 'name: N passed, M failed' and returns the exit status (1 when
    anything failed or nothing was checked)."""
    print(f"{name}: {_passed[0]} passed, {len(failures)} failed", flush=True)
    return 1 if failures or _passed[0] == 0 else 0


if __name__ == "__main__":
    sys.exit("checks.py is a module for the test scripts")
