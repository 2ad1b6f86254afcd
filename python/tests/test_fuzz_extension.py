"""A seeded fuzz of the extension's argument handling: random shapes (0-d,
empty, broadcasting or not), dtypes (floats of every width and byte order,
ints, bools, text, objects, complex), strides, NaN, inf and -0, over
contact, sinkage, distribution and gradeability, and random call orders on
QuarterCar objects (new, init, re-init with a bad scenario, step,
set_torque, outputs).  Every call must return a result whose numbers are
finite, or raise terratyre.Error (or MemoryError for a size it cannot
hold): never crash, never hang, never another exception.  The suite runs it
under ASan + UBSan too (tests/python_package.sh sanitize).

TT_FUZZ_CALLS sets the number of calls (default 4000); TT_FUZZ_SEED the seed.
"""
import os

import numpy as np
import pytest

import terratyre as tt

CALLS = int(os.environ.get("TT_FUZZ_CALLS", "4000"))
SEED = int(os.environ.get("TT_FUZZ_SEED", "20261218"))
RIGID = tt.Model("tread")
SPECIALS = [0.0, -0.0, np.nan, np.inf, -np.inf, 1e-300, 1e300, -1.0, 0.05, 0.2, 5.0, 3000.0]


def random_value(rng, centre):
    """A number, array or something else, around a plausible centre."""
    kind = rng.integers(0, 14)
    if kind == 0:
        return float(rng.choice(SPECIALS))
    if kind == 1:
        return centre * float(rng.uniform(0.0, 2.0))
    if kind == 2:
        return int(rng.integers(-3, 4))
    if kind == 3:
        return [True, False, "x", None, 1j, b"0.1", object()][rng.integers(0, 7)]
    shape = tuple(int(n) for n in rng.integers(0, 4, size=rng.integers(0, 4)))
    values = np.asarray(centre * rng.uniform(0.0, 2.0, size=shape))
    if rng.random() < 0.2 and values.size:
        values.flat[rng.integers(0, values.size)] = rng.choice(SPECIALS)
    dtype = [np.float64, np.float32, ">f8", "<f4", np.int32, np.int64, np.uint8, np.bool_, np.complex128,
             object, "U4", np.float16][rng.integers(0, 12)]
    with np.errstate(all="ignore"):
        a = values.astype(dtype)
    if rng.random() < 0.2 and a.ndim:
        a = np.repeat(a, 2, axis=0)[::2]  # a strided view
    if rng.random() < 0.1 and a.ndim:
        a = a.tolist()
    return a


# an immobilised row's values that do not exist are NaN (empty in the CLI's CSV)
UNANSWERED = ("z0_m", "soil_sinkage_m", "W_N", "DP_N", "M_Nm", "thrust_N", "compaction_N", "efficiency",
              "theta_f_deg", "theta_r_deg", "theta_m_deg", "r_star_m", "deflection_m", "contact_length_m",
              "contact_area_m2", "Fy_N", "Mz_Nm", "bulldozing_N")


def finite_numbers(result):
    """Every number of a result is finite, but for what an immobilised row
    does not have, which is NaN there and only there."""
    if isinstance(result, dict) and "status" in result and "z0_m" in result:
        stuck = np.asarray(result["status"]) == "immobilised"
        for k in (k for k in UNANSWERED if k in result):
            v = np.asarray(result[k], dtype=float)
            if not (np.isnan(v[stuck]).all() and np.isfinite(v[~stuck]).all()):
                return False
        result = {k: v for k, v in result.items() if k not in UNANSWERED}
    items = result.values() if isinstance(result, dict) else result
    for v in items:
        if isinstance(v, (dict, tuple, list)):
            if not finite_numbers(v):
                return False
        elif isinstance(v, (float, np.ndarray)) and np.asarray(v).dtype.kind == "f":
            if not np.isfinite(v).all():
                return False
    return True


def one_call(rng, cars):
    what = rng.integers(0, 10)
    if what < 3:
        return tt.contact("LETE sand", None, RIGID, sinkage=random_value(rng, 0.05), slip=random_value(rng, 0.3),
                          slip_angle=random_value(rng, 0.1))
    if what < 5:
        return tt.sinkage("Dry sand", None, RIGID, load=random_value(rng, 2000.0), slip=random_value(rng, 0.3))
    if what == 5:
        return tt.distribution("LETE sand", None, RIGID, sinkage=random_value(rng, 0.05),
                               slip=random_value(rng, 0.3), points=int(rng.integers(-2, 40)))
    if what == 6 and rng.random() < 0.05:  # a gradeability is a few hundred load balances
        return tt.gradeability("LETE sand", None, RIGID, weight=random_value(rng, 3000.0))
    return quarter_car_call(rng, cars)


def quarter_car_call(rng, cars):
    if not cars or rng.random() < 0.05:
        cars.append(tt.QuarterCar.__new__(tt.QuarterCar) if rng.random() < 0.3 else tt.QuarterCar())
        del cars[:-4]
    car = cars[rng.integers(0, len(cars))]
    action = rng.integers(0, 6)
    if action == 0:
        return car.step(float(rng.choice([1e-4, 1e-3, 0.01, -1.0, np.nan, 2e6])))
    if action == 1:
        return car.set_torque(float(rng.choice([0.0, 500.0, -300.0, np.inf, 1e12])))
    if action == 2:
        return car.outputs()
    if action == 3:
        return car.__init__(text=["[run]\nend_time = -1\n", "[torque]\nvalue = 600\n", "", "[x"][rng.integers(0, 4)])
    return car.t


def test_random_calls_return_finite_numbers_or_raise_terratyre_errors():
    rng = np.random.default_rng(SEED)
    cars, done, refused = [], 0, 0
    for i in range(CALLS):
        try:
            result = one_call(rng, cars)
        except (tt.Error, MemoryError):
            refused += 1
            continue
        except Exception as e:  # noqa: BLE001 (any other exception is the finding)
            pytest.fail(f"call {i} (seed {SEED}) raised {type(e).__name__}: {e}")
        if result is not None and not isinstance(result, float):
            assert finite_numbers(result), f"call {i} (seed {SEED}) returned a non-finite number: {result}"
        done += 1
    assert done > CALLS // 4 and refused > CALLS // 20  # both paths were exercised
