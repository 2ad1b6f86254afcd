"""Fits that say when they are poor, the same from Python and the CLI:

- the shipped data fitted with the default 0.4 m tyre (the 58 mm wheel
  forgotten) is "converged" only with warnings: a reduced chi-square of
  832 and kphi at its bound, in the report, the record and FitResult;
- a chi-square that overflows (a sigma of 1e-300) is an error, no record;
- plate data at one width cannot separate kc from kphi: their errors are
  infinite, not the pseudo-inverse's finite ones (kc was 70 575 +- 4 667
  against a truth of 1e5), and the record carries no covariance;
- Python reads the shipped CSV's raw columns as the CLI does, weighs the
  targets by the CLI's rule, and refuses newtons and metres without sigmas.
"""
import math
import os
import subprocess
import tomllib

import numpy as np
import pandas as pd
import pytest

import terratyre as tt

CLI = os.environ.get("TERRATYRE_CLI", "terratyre")
CLI_ENV = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
DATA = os.path.join(os.path.dirname(__file__), "..", "..", "data", "measured", "single_wheel_smooth_sand.csv")


def cli(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True, env=CLI_ENV)


def plate_rows(tmp_path, widths=(0.1,)):
    """Bekker loading curves (n 1.1, kc 1e5, kphi 1.5e6) with 1 % noise."""
    rng = np.random.default_rng(1)
    rows = []
    for b in widths:
        for z in np.linspace(0.005, 0.05, 20):
            p = (1e5 / b + 1.5e6) * z ** 1.1
            rows.append((b, z, p * (1 + 0.01 * rng.standard_normal()), 0.01 * p))
    path = tmp_path / "plate.csv"
    path.write_text("width_m,sinkage_m,pressure_Pa,pressure_std_Pa\n" + "".join(f"{b},{z!r},{p!r},{s!r}\n"
                                                                               for b, z, p, s in rows))
    return path, pd.DataFrame(rows, columns=["width", "sinkage", "pressure", "pressure_std"])


def test_a_fit_of_the_wrong_wheel_warns_everywhere(tmp_path):
    record = tmp_path / "x.toml"
    done = cli("fit", "--data", DATA, "--fit", "kphi,c,K", "-o", str(record))
    assert done.returncode == 0, done.stderr
    assert "warning: reduced chi-square 832.3 is far above 1" in done.stdout
    assert "warning: kphi = 0 is held at its lower bound" in done.stderr
    written = tomllib.loads(record.read_text())["terrain"][0]
    assert any("reduced chi-square 832.3" in w for w in written["fit_warnings"])
    # Python on the raw shipped table: the same columns, sigmas, optimum and warnings
    raw = pd.read_csv(DATA, comment="#")
    r = tt.fit(raw, ["kphi", "c", "K"], "LETE sand")
    assert r.sigma_origin["sinkage"].startswith("the scatter of repeats")
    for key in ("c", "K"):
        assert r.values[key] == pytest.approx(written[key], rel=1e-9)
    assert r.chi2 / r.dof == pytest.approx(832.3, rel=1e-4) and len(r.warnings) == len(written["fit_warnings"])


def test_an_overflowing_chi_square_is_an_error(tmp_path):
    path, frame = plate_rows(tmp_path, widths=(0.1, 0.2))
    record = tmp_path / "tiny.toml"
    done = cli("fit", "--data", str(path), "--terrain", "Dry sand", "--fit", "n,kphi", "--sigma", "pressure=1e-300",
               "-o", str(record))
    assert done.returncode != 0 and "the chi-square is inf" in done.stderr and not record.exists()
    with pytest.raises(tt.ModelError, match="chi-square is inf"):
        tt.fit(frame, ["n", "kphi"], "Dry sand", sigma={"pressure": 1e-300})


def test_one_plate_width_leaves_kc_and_kphi_unidentified(tmp_path):
    path, frame = plate_rows(tmp_path)
    record = tmp_path / "plate.toml"
    done = cli("fit", "--data", str(path), "--terrain", "Dry sand", "--fit", "n,kc,kphi", "-o", str(record))
    assert done.returncode == 0, done.stderr
    assert "the data do not separate kc, kphi" in done.stderr
    written = tomllib.loads(record.read_text())["terrain"][0]
    assert "covariance" not in written and any("do not separate" in w for w in written["fit_warnings"])
    r = tt.fit(frame, ["n", "kc", "kphi"], "Dry sand")
    assert math.isinf(r.std_errors["kc"]) and math.isinf(r.std_errors["kphi"]) and math.isfinite(r.std_errors["n"])
    # two widths tell them apart: finite errors that cover the truth
    path, frame = plate_rows(tmp_path, widths=(0.1, 0.2))
    r = tt.fit(frame, ["n", "kc", "kphi"], "Dry sand")
    assert not r.warnings, r.warnings
    for key, truth in (("kc", 1e5), ("kphi", 1.5e6)):
        assert abs(r.values[key] - truth) < 4 * r.std_errors[key], (key, r.values[key], r.std_errors[key])


def test_python_refuses_targets_it_cannot_weigh():
    """DP [N] and sinkage [m] with no sigma and no repeats: refused, as the CLI does."""
    rows = {"slip": [0.1, 0.2, 0.3, 0.4], "load": [20.0] * 4, "DP": [1.0, 2.0, 3.0, 3.5],
            "sinkage": [0.010, 0.011, 0.012, 0.013]}
    tyre = tt.Tyre(radius=0.058, width=0.05, lug_height=0.0)
    with pytest.raises(tt.InputError, match="each needs a standard deviation"):
        tt.fit(rows, ["kphi", "c"], "LETE sand", tyre, tt.Model("wong-reece"))
    with pytest.raises(tt.InputError, match="not a target"):
        tt.fit(rows, ["kphi"], "LETE sand", tyre, sigma={"pull": 1.0})
    for bad in (math.nan, -1.0, math.inf):  # a NaN was once taken as "not given"
        with pytest.raises(tt.InputError, match="positive finite"):
            tt.fit(rows, ["kphi"], "LETE sand", tyre, sigma={"DP": bad})
    with pytest.raises(tt.InputError, match="no column 'my_pull'"):
        tt.fit(rows, ["kphi"], "LETE sand", tyre, columns={"DP": "my_pull"})
