"""The Python package against the command line (the same C library through
another door): every number equal as the CLI prints it, over all terrains
and stages; broadcasting; threads; bad input.  TERRATYRE_CLI names the
terratyre executable of the same build."""
import csv
import io
import math
import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import terratyre as tt

CLI = os.environ.get("TERRATYRE_CLI", "terratyre")
# a sanitized run preloads the ASan runtime into python; the CLI links its own
CLI_ENV = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
STAGES = ("front", "return", "wong-reece", "tread", "full")
# the printf formats of the CLI's contact/sinkage CSV, by column
FORMATS = {"efficiency": "%.6g", "theta_f_deg": "%.8g", "theta_r_deg": "%.8g", "theta_m_deg": "%.8g",
           "deflection_m": "%.6g", "contact_length_m": "%.8g", "contact_area_m2": "%.8g", "passes": "%d",
           "evaluations": "%d"}


def cli_rows(*args):
    done = subprocess.run([CLI, *args], capture_output=True, text=True, env=CLI_ENV)
    assert done.returncode in (0, 1), done.stderr
    rows = [line for line in done.stdout.splitlines() if not line.startswith("#")]
    return list(csv.DictReader(io.StringIO("\n".join(rows))))


def printed(column, value):
    return FORMATS.get(column, "%.10g") % value


def assert_same_as_cli(result, row, index=()):
    for column, text in row.items():
        if column in ("terrain", "stage"):
            continue
        value = result[column][index] if index != () else result[column]
        if column in ("status", "flags"):
            assert value == text, column
        elif text == "":  # a value that does not exist (an immobilised row): NaN in Python
            assert math.isnan(value), column
        else:
            assert printed(column, value) == text, column


@pytest.mark.parametrize("stage", STAGES)
def test_contact_equals_the_cli_on_every_terrain(stage):
    model = tt.Model(stage)
    sinkages = np.array([0.01, 0.06, 0.15])
    slips = np.array([-0.4, 0.0, 0.3, 0.9])
    for terrain in tt.terrains():
        result = tt.contact(terrain, model=model, sinkage=sinkages[:, None], slip=slips[None, :])
        assert result["W_N"].shape == (3, 4)
        for i, z in enumerate(sinkages):
            for j, s in enumerate(slips):
                if (i + j) % 3:  # a third of the grid through the CLI keeps the test quick
                    continue
                row = cli_rows("contact", "--terrain", terrain.name, "--stage", stage, "--sinkage", repr(z),
                               "--slip", repr(s), "--csv")[0]
                assert_same_as_cli(result, row, (i, j))


@pytest.mark.parametrize("stage", STAGES)
def test_sinkage_equals_the_cli_on_every_terrain(stage):
    model = tt.Model(stage)
    for k, terrain in enumerate(tt.terrains()):
        load, slip = (1500.0, 5493.6)[k % 2], (0.0, 0.2, -0.3)[k % 3]
        result = tt.sinkage(terrain, model=model, load=load, slip=slip)
        row = cli_rows("sinkage", "--terrain", terrain.name, "--stage", stage, "--load", repr(load), "--slip",
                       repr(slip), "--csv")[0]
        assert_same_as_cli(result, row)


def test_slip_angle_equals_the_cli_and_is_odd():
    beta = math.radians(12.0)
    for terrain in ("LETE sand", "Dry sand", "Compact sand"):
        left = tt.contact(terrain, sinkage=0.03, slip=0.2, slip_angle=beta)
        right = tt.contact(terrain, sinkage=0.03, slip=0.2, slip_angle=-beta)
        row = cli_rows("contact", "--terrain", terrain, "--sinkage", "0.03", "--slip", "0.2", "--slip-angle", "12",
                       "--csv")[0]
        for column in ("W_N", "DP_N", "M_Nm", "Fy_N", "Mz_Nm", "bulldozing_N"):
            assert printed(column, left[column]) == row[column], column
        assert left["Fy_N"] < 0 and right["Fy_N"] == -left["Fy_N"] and right["W_N"] == left["W_N"]
        assert tt.contact(terrain, sinkage=0.03, slip=0.2)["Fy_N"] == 0.0
        flat = tt.contact(terrain, tt.Tyre(), tt.Model(bulldozing="none"), sinkage=0.03, slip=0.2, slip_angle=beta)
        assert flat["bulldozing_N"] == 0.0 and left["bulldozing_N"] < 0
        assert abs(flat["Fy_N"] - (left["Fy_N"] - left["bulldozing_N"])) <= 1e-12 * abs(left["Fy_N"])
        balanced = tt.sinkage(terrain, load=3000.0, slip=np.array([0.1, 0.3]), slip_angle=beta)
        assert np.all(balanced["Fy_N"] < 0) and np.allclose(balanced["W_N"], 3000.0, rtol=1e-9)


def test_slip_angle_broadcasts_with_sinkage_and_slip():
    """A grid of slip angles against sinkages: each element equals its own
    scalar call, the angle is reported back, and a bad angle is named."""
    z = np.array([[0.02], [0.04]])
    beta = np.radians([-20.0, 0.0, 5.0, 30.0])
    grid = tt.contact("LETE sand", sinkage=z, slip=0.2, slip_angle=beta)
    assert grid["Fy_N"].shape == (2, 4)
    for i in range(2):
        for j in range(4):
            one = tt.contact("LETE sand", sinkage=float(z[i, 0]), slip=0.2, slip_angle=float(beta[j]))
            for column in ("W_N", "DP_N", "Fy_N", "Mz_Nm", "slip_angle_deg"):
                assert grid[column][i, j] == one[column], column
    assert np.allclose(grid["slip_angle_deg"][0], [-20.0, 0.0, 5.0, 30.0], rtol=1e-15)
    balanced = tt.sinkage(["LETE sand", "Dry sand"], load=3000.0, slip=0.2, slip_angle=beta)
    assert balanced["Fy_N"].shape == (2, 4) and np.allclose(balanced["W_N"], 3000.0, rtol=1e-9)
    assert np.all(np.sign(balanced["Fy_N"][:, [0, 2, 3]]) == [1, -1, -1])
    with pytest.raises(tt.InputError, match=r"element 1 .*slip angle = 2 rad"):
        tt.contact("LETE sand", sinkage=0.03, slip=0.2, slip_angle=[0.1, 2.0])
    with pytest.raises(tt.InputError, match="do not broadcast"):
        tt.contact("LETE sand", sinkage=[0.02, 0.03], slip=0.2, slip_angle=[0.1, 0.2, 0.3])


def test_array_and_scalar_calls_agree_bit_for_bit():
    z = np.linspace(0.005, 0.2, 40)
    arrays = tt.contact("Dry sand", sinkage=z, slip=0.25)
    for i in range(0, 40, 7):
        one = tt.contact("Dry sand", sinkage=float(z[i]), slip=0.25)
        for column in ("W_N", "DP_N", "M_Nm", "r_star_m"):
            assert arrays[column][i] == one[column]


def test_zero_dimensional_and_one_element_arrays():
    one = tt.contact("LETE sand", sinkage=0.05, slip=0.3)
    for z in (np.array(0.05), np.array([0.05]), np.float64(0.05)):
        r = tt.contact("LETE sand", sinkage=z, slip=np.array(0.3))
        assert np.shape(r["W_N"]) == np.shape(z) and float(np.ravel(r["W_N"])[0]) == one["W_N"]
        assert np.ravel(r["status"])[0] == "ok"


def test_keyword_terrain_equals_the_library_record():
    lete = tt.Terrain.library("lete-sand")
    values = {k: v for k, v in lete.values.items() if not math.isnan(v)}
    mine = tt.Terrain(law="bekker", **values)
    a = tt.contact(lete, sinkage=0.05, slip=0.3)
    b = tt.contact(mine, sinkage=0.05, slip=0.3)
    assert a["W_N"] == b["W_N"] and a["DP_N"] == b["DP_N"]
    assert lete.provenance["K"] == "assumed" and lete.provenance["n"] == "measured"


def test_broadcasting_and_terrain_lists():
    r = tt.sinkage(["LETE sand", "Dry sand", "Sandy loam 6"], load=5493.6, slip=np.array([0.0, 0.5]))
    assert r["z0_m"].shape == (3, 2)
    assert list(r["terrain"]) == ["LETE sand", "Dry sand", "Sandy loam 6"]
    assert list(r["status"][2]) == ["immobilised", "immobilised"]  # a status, not an exception
    assert np.all(r["max_load_N"][2] < 5493.6)
    with pytest.raises(tt.InputError, match="do not broadcast"):
        tt.contact("LETE sand", sinkage=np.ones(3), slip=np.ones(4))


def test_skid_is_the_towed_wheel_convention():
    a = tt.contact("Compact sand", model=tt.Model("wong-reece", exit="none", braking="towed"), sinkage=0.04,
                   skid=0.25)
    b = tt.contact("Compact sand", model=tt.Model("wong-reece", exit="none", braking="towed"), sinkage=0.04,
                   slip=-0.2)
    assert a["DP_N"] == b["DP_N"] and a["slip"] == -0.2


def test_distribution_equals_the_cli():
    stresses, forces = tt.distribution("LETE sand", model=tt.Model("return"), sinkage=0.06, slip=0.2, points=9)
    rows = cli_rows("distribution", "--terrain", "LETE sand", "--stage", "return", "--sinkage", "0.06", "--slip",
                    "0.2", "--points", "9")
    assert len(rows) == 9
    for i, row in enumerate(rows):
        for column in ("pressure_Pa", "shear_Pa", "depth_m"):
            assert "%.10g" % stresses[column][i] == row[column]
    assert "%.10g" % forces["W_N"] == rows[0]["W_N"]


def test_distribution_broadcasts():
    stresses, forces = tt.distribution("LETE sand", sinkage=np.array([0.03, 0.06]), slip=np.array([[0.0], [0.5]]),
                                       points=11)
    assert stresses["pressure_Pa"].shape == (2, 2, 11) and forces["W_N"].shape == (2, 2)
    one, row = tt.distribution("LETE sand", sinkage=0.06, slip=0.5, points=11)
    assert np.array_equal(stresses["shear_Pa"][1, 1], one["shear_Pa"]) and forces["W_N"][1, 1] == row["W_N"]


def test_simulate_equals_the_cli(tmp_path):
    run = tt.simulate()
    assert run.status == "ok"
    out = tmp_path / "sim.csv"
    subprocess.run([CLI, "simulate", "-o", str(out)], check=True, capture_output=True, env=CLI_ENV)
    rows = list(csv.DictReader(io.StringIO("\n".join(
        line for line in out.read_text().splitlines() if not line.startswith("#")))))
    assert len(rows) == len(run["t_s"])
    for i in (0, 1, 500, len(rows) - 1):
        for column in ("t_s", "v_mps", "hub_sinkage_m", "Fz_N", "E_soil_J"):
            assert "%.10g" % run[column][i] == rows[i][column], (i, column)


def test_simulate_runs_the_single_track_like_the_cli(tmp_path):
    """[single_track] runs the steering vehicle (it once ran the quarter car),
    every column as the CLI prints it, under the CLI's column names."""
    scenario = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "lane_change.toml")
    run = tt.simulate(scenario)
    out = tmp_path / "lane.csv"
    subprocess.run([CLI, "simulate", scenario, "-o", str(out)], check=True, capture_output=True, env=CLI_ENV)
    rows = list(csv.DictReader(io.StringIO("\n".join(
        line for line in out.read_text().splitlines() if not line.startswith("#")))))
    assert run.status == "ok" and list(run.columns) == list(rows[0])
    assert len(rows) == len(run["t_s"]) and abs(run["Y_m"][-1]) > 0.5
    eight = ("steer_deg", "slip_front", "slip_rear", "beta_front_deg", "beta_rear_deg")  # the CLI's %.8g
    for i in (0, 40, len(rows) - 1):
        for column, text in rows[i].items():
            assert ("%.8g" if column in eight else "%.10g") % run[column][i] == text, (i, column)
    with pytest.raises(tt.InputError, match="single_track"):
        tt.QuarterCar(scenario)


def test_simulate_resolves_files_beside_the_scenario(tmp_path):
    """A torque series named in a scenario is read from the scenario's folder:
    a file of the folder's name joined without its separator is not read."""
    folder = tmp_path / "case"
    folder.mkdir()
    (folder / "series.csv").write_text("0,300\n10,300\n")
    (tmp_path / "caseseries.csv").write_text("0,3000\n10,3000\n")  # the decoy
    (folder / "run.toml").write_text('[torque]\nkind = "series"\nfile = "series.csv"\n[run]\nend_time = 0.2\n')
    run = tt.simulate(folder / "run.toml")
    assert np.all(run["torque_Nm"] == 300.0)


def test_simulate_reports_immobilisation_as_a_status():
    run = tt.simulate(text='[terrain]\nname = "Sandy loam 6"\n[run]\nend_time = 2\n')
    assert run.status == "immobilised" and "sinkage_limit" in run.message


def test_quarter_car_steps_like_the_whole_run():
    """Stepping RK4 in 10 ms steps lands on the whole run's rows (RK4 ends a sub-step on each row)."""
    text = "[run]\nintegrator = \"rk4\"\nstep = 0.001\nend_time = 0.5\noutput_interval = 0.01\n"
    whole = tt.simulate(text=text)
    car = tt.QuarterCar(text=text)
    for k in range(1, 51):
        assert car.step(0.01) == ("ok", "")
        out = car.outputs()
        assert abs(car.t - whole["t_s"][k]) < 1e-12
        assert out["hub_sinkage_m"] == pytest.approx(whole["hub_sinkage_m"][k], rel=1e-12, abs=1e-15)
    car.set_torque(0.0)
    with pytest.raises(tt.InputError, match="dt = -1"):
        car.step(-1.0)


def test_threads_run_in_parallel_and_agree():
    z = np.linspace(0.01, 0.15, 3000)
    expected = tt.contact("LETE sand", sinkage=z, slip=0.3)["W_N"]
    results, ticks = [None] * 3, [0]

    def work(k):
        results[k] = tt.contact("LETE sand", sinkage=z, slip=0.3)["W_N"]

    threads = [threading.Thread(target=work, args=(k,)) for k in range(3)]
    for t in threads:
        t.start()
    while any(t.is_alive() for t in threads):  # the GIL is free while C loops
        ticks[0] += 1
    for t in threads:
        t.join()
    for r in results:
        assert np.array_equal(r, expected)
    assert ticks[0] > 1000


@pytest.mark.parametrize("call, match", [
    (lambda: tt.contact("LETE sand", sinkage=float("nan")), "sinkage = nan"),
    (lambda: tt.contact("LETE sand", sinkage=0.5), r"outside \(0, 0.4\]"),
    (lambda: tt.contact("LETE sand", sinkage=np.array([0.05, -1.0])), "element 1"),
    (lambda: tt.contact("LETE sand", sinkage=0.05, slip=2.0), r"slip = 2 is outside \[-1, 1\]"),
    (lambda: tt.contact("LETE sand", sinkage="deep"), "sinkage must be a number, not str"),
    (lambda: tt.contact("LETE sand", sinkage=0.05, slip_angle=None), "slip_angle must be a number, not NoneType"),
    (lambda: tt.sinkage("LETE sand", load=3000.0, slip_angle=[0.1, float("nan")]), r"element 1 .*slip angle = nan"),
    (lambda: tt.contact("Moon dust", sinkage=0.05), "unknown terrain 'Moon dust'"),
    (lambda: tt.contact(42, sinkage=0.05), "terrain must be a name"),
    (lambda: tt.Tyre(radius=-1), "radius = -1"),
    (lambda: tt.Tyre(diameter=1), "no value 'diameter'"),
    (lambda: tt.Model("full", exit="sideways"), "exit = 'sideways' is not one of"),
    (lambda: tt.Model("front", exit="lambda", lambda_=0.9), "bekker-front has none"),
    (lambda: tt.Model("full", nodes=1000), "nodes = 1000"),
    (lambda: tt.Terrain(law="bekker", n=1.1, kc=990), "needs kphi"),
    (lambda: tt.Terrain(law="bekker", n=1.1, kc=990, kphi=1e6, c=1e3, phi=0.5, K=float("nan")), "K = nan"),
    (lambda: tt.Terrain(law="mud"), "law = 'mud' is not one of"),
    (lambda: tt.sinkage("LETE sand", load=-5.0), "load = -5"),
    (lambda: tt.distribution("LETE sand", sinkage=0.05, points=1), "points = 1"),
    (lambda: tt.simulate(text="[run]\nend_time = -1\n"), "end_time"),
])
def test_bad_input_raises_naming_the_value(call, match):
    with pytest.raises(tt.InputError, match=match):
        call()


def test_a_missing_value_is_named_by_the_model_that_reads_it():
    bare = tt.Terrain(law="bekker", n=1.1, kc=990, kphi=1.5e6, c=1040, phi=math.radians(28), K=0.025)
    assert tt.contact(bare, model=tt.Model("front"), sinkage=0.05)["W_N"] > 0
    with pytest.raises(tt.InputError, match="no k0"):
        tt.contact(bare, model=tt.Model("return"), sinkage=0.05)


def test_dataframe_and_the_walkthrough(tmp_path):
    frame = tt.sinkage(["LETE sand", "Dry sand"], load=5493.6, slip=np.array([0.0, 0.3]), dataframe=True)
    assert list(frame["terrain"]) == ["LETE sand", "LETE sand", "Dry sand", "Dry sand"]
    assert frame["W_N"].tolist() == pytest.approx([5493.6] * 4, rel=1e-10)
    script = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python_walkthrough.py")
    done = subprocess.run([sys.executable, script, str(tmp_path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    for name in ("load_and_pull_with_return", "sinkage_at_quarter_car_load", "constant_torque"):
        assert (tmp_path / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


DATA = os.path.join(os.path.dirname(__file__), "..", "..", "data", "measured")
WHEEL = dict(radius=0.058, width=0.05, lug_height=0.0)


def test_fit_is_the_cli_fit(tmp_path):
    """The measured smooth-wheel trials fitted from Python and by the CLI:
    the same values and standard errors (the same core)."""
    import pandas

    data = pandas.read_csv(os.path.join(DATA, "single_wheel_smooth_sand.csv"), comment="#")
    frame = {"slip": data.slip, "load": data.load_N, "DP": data.drawbar_pull_N, "sinkage": data.sinkage_m,
             "DP_std": np.full(len(data), 0.4), "sinkage_std": np.full(len(data), 7e-4)}
    start = tt.Terrain.library("Smooth sand hand-tuned", os.path.join(DATA, "smooth_sand_start.toml"))
    model = tt.Model("wong-reece", sinkage_limit=1.0)
    keys = ["n1", "n2", "c", "K"]
    r = tt.fit(frame, keys, start, tt.Tyre(**WHEEL), model, cross_validate=True)
    assert r.converged and r.starts_agreeing >= 1 and r.dof == 2 * 27 - 4
    assert r.terrain.provenance["n2"] == "fitted" and r.cv_unpredicted == 0
    assert r.rmse["DP"] < 1.5 and set(r.cv_rmse) == {"DP", "sinkage"}
    np.testing.assert_allclose(r.correlation, r.correlation.T, atol=1e-12)
    record = tmp_path / "fitted.toml"
    done = subprocess.run([CLI, "fit", "--data", os.path.join(DATA, "single_wheel_smooth_sand.csv"),
                           "--terrain-file", os.path.join(DATA, "smooth_sand_start.toml"),
                           "--terrain", "Smooth sand hand-tuned", "--tyre", "radius=0.058", "--tyre", "width=0.05",
                           "--tyre", "lug_height=0", "--stage", "wong-reece", "--sinkage-limit", "1",
                           "--sigma", "DP=0.4,sinkage=7e-4", "--fit", ",".join(keys), "-o", str(record)],
                          capture_output=True, text=True, env=CLI_ENV)
    assert done.returncode == 0, done.stderr
    cli = tt.Terrain.library("single_wheel_smooth_sand", str(record))
    for k in keys:
        assert r.values[k] == pytest.approx(cli.values[k], rel=1e-9)
    # the fitted terrain predicts through the same calls as any other
    assert tt.sinkage(r.terrain, tt.Tyre(**WHEEL), model, load=23.0, slip=-1.0)["status"] == "ok"


def test_fitted_record_gives_the_cli_fitted_set_up(tmp_path):
    """tt.fitted(FILE) returns the record's terrain, tyre and model: the same
    rows as the CLI's --fitted FILE, and other rows than the defaults."""
    record = tmp_path / "fitted.toml"
    done = subprocess.run([CLI, "fit", "--data", os.path.join(DATA, "single_wheel_smooth_sand.csv"),
                           "--terrain-file", os.path.join(DATA, "smooth_sand_start.toml"),
                           "--terrain", "Smooth sand hand-tuned", "--tyre", "radius=0.058", "--tyre", "width=0.05",
                           "--tyre", "lug_height=0", "--tyre", "lug_friction=0.3", "--stage", "wong-reece",
                           "--sinkage-limit", "1", "--exit", "lambda", "--lambda", "0.2", "--nodes", "24",
                           "--fit", "kphi,c", "-o", str(record)], capture_output=True, text=True, env=CLI_ENV)
    assert done.returncode == 0, done.stderr
    terrain, tyre, model = tt.fitted(record)
    assert tyre.radius == 0.058 and model.stage == "wong-reece" and model.options["exit"] == "lambda"
    assert terrain.provenance["kphi"] == "fitted"
    slips = np.array([-0.6, 0.0, 0.5])
    result = tt.sinkage(terrain, tyre, model, load=21.0, slip=slips)
    for i, slip in enumerate(slips):
        (row,) = cli_rows("sinkage", "--fitted", str(record), "--load", "21", "--slip", str(slip), "--csv")
        assert_same_as_cli(result, row, (i,))
    plain = tt.sinkage(terrain, load=21.0, slip=slips)
    assert not np.allclose(plain["z0_m"], result["z0_m"])
    with pytest.raises(tt.InputError, match="a fitted record holds one"):
        tt.fitted(os.path.join(DATA, "smooth_sand_start.toml"))


def test_total_slip_drives_the_exponent_under_a_slip_angle():
    """slip_sinkage = total: under a slip angle the bekker-slip exponent reads
    the slip of the hub's whole velocity, (r w - |v|) / max(r w, |v|) with
    |v| / (r w) = kappa / cos(beta) (docs/steering.md), so the contact equals
    that of a fixed exponent n + n_growth |s_total|; straight ahead nothing
    changes, bit for bit."""
    soil = tt.Terrain.library("LETE sand").with_values(law="bekker-slip", n1=0.2, n2=0.6, gamma=15000.0)
    total = tt.Model("wong-reece", slip_sinkage="total")
    plain = tt.Model("wong-reece")
    for slip, deg in ((0.3, 0.0), (0.3, 40.0), (0.0, 30.0), (-0.4, 60.0), (0.6, 75.0)):
        beta = math.radians(deg)
        a = tt.contact(soil, model=total, sinkage=0.04, slip=slip, slip_angle=beta)
        kappa = 1 - slip if slip >= 0 else 1 / (1 + slip)
        q = kappa / math.cos(beta)
        s_total = 1 - q if q <= 1 else 1 / q - 1
        growth = 0.6 if s_total < 0 else 0.2
        fixed = soil.with_values(law="bekker", n=soil.values["n"] + growth * abs(s_total))
        b = tt.contact(fixed, model=plain, sinkage=0.04, slip=slip, slip_angle=beta)
        for k in ("W_N", "DP_N", "M_Nm", "Fy_N", "Mz_Nm"):
            assert a[k] == pytest.approx(b[k], rel=1e-12, abs=1e-12), (slip, deg, k)
        if deg == 0.0:
            c = tt.contact(soil, model=plain, sinkage=0.04, slip=slip)
            assert all(a[k] == c[k] for k in ("W_N", "DP_N", "M_Nm"))
        elif slip == 0.3:  # the test can fail: the longitudinal slip alone gives another contact
            assert tt.contact(soil, model=plain, sinkage=0.04, slip=slip, slip_angle=beta)["W_N"] != a["W_N"]


def test_lateral_slip_grows_the_exponent_by_ny():
    """ny: under a slip angle the bekker-slip exponent grows by ny |v_y| /
    max(r w, |v|) (docs/steering.md), |v_y| / (r w) = kappa tan(beta): the
    contact equals that of the fixed exponent formed from the formula; a
    terrain without ny, or straight ahead, is unchanged bit for bit."""
    soil = tt.Terrain.library("LETE sand").with_values(law="bekker-slip", n1=0.2, n2=0.6, gamma=15000.0)
    digging = soil.with_values(ny=0.3)
    model = tt.Model("wong-reece", slip_sinkage="total", bulldozing="wall-travel", wall_friction="soil")
    plain = tt.Model("wong-reece", bulldozing="wall-travel", wall_friction="soil")
    for slip, deg in ((0.3, 40.0), (0.0, 30.0), (-0.4, 60.0), (0.6, 75.0), (-1.0, 20.0)):
        beta = math.radians(deg)
        a = tt.contact(digging, model=model, sinkage=0.04, slip=slip, slip_angle=beta)
        if slip <= -1.0:
            s_total, s_lateral = -1.0, abs(math.sin(beta))
        else:
            kappa = 1 - slip if slip >= 0 else 1 / (1 + slip)
            q = kappa / math.cos(beta)
            s_total = 1 - q if q <= 1 else 1 / q - 1
            s_lateral = kappa * math.tan(beta) / max(1.0, q)
        n = soil.values["n"] + (0.6 if s_total < 0 else 0.2) * abs(s_total) + 0.3 * s_lateral
        b = tt.contact(soil.with_values(law="bekker", n=n), model=plain, sinkage=0.04, slip=slip, slip_angle=beta)
        for k in ("W_N", "DP_N", "M_Nm", "Fy_N", "Mz_Nm"):
            assert a[k] == pytest.approx(b[k], rel=1e-12, abs=1e-12), (slip, deg, k)
        without = tt.contact(soil, model=model, sinkage=0.04, slip=slip, slip_angle=beta)
        assert without["W_N"] != a["W_N"]
    straight = [tt.contact(t, model=model, sinkage=0.04, slip=0.3)["W_N"] for t in (soil, digging)]
    assert straight[0] == straight[1]


def test_theta_m_coefficients_linear_in_the_slip_angle():
    """c1b, c2b: under a slip angle theta_m = (c1 + c1b |beta| + (c2 + c2b
    |beta|) i) (theta_f + theta_r) - theta_r: the contact equals that of a
    terrain with those c1, c2 (docs/steering.md); straight ahead unchanged."""
    soil = tt.Terrain.library("LETE sand")
    tilted = soil.with_values(c1b=-0.35, c2b=0.4)
    model = tt.Model("wong-reece", bulldozing="wall-travel")
    for slip, deg in ((0.3, 40.0), (-0.4, -60.0), (0.7, 10.0)):
        beta = math.radians(deg)
        a = tt.contact(tilted, model=model, sinkage=0.04, slip=slip, slip_angle=beta)
        same = soil.with_values(c1=soil.values["c1"] - 0.35 * abs(beta), c2=soil.values["c2"] + 0.4 * abs(beta))
        b = tt.contact(same, model=model, sinkage=0.04, slip=slip, slip_angle=beta)
        for k in ("W_N", "DP_N", "M_Nm", "Fy_N", "Mz_Nm", "theta_m_deg"):
            assert a[k] == pytest.approx(b[k], rel=1e-12, abs=1e-12), (slip, deg, k)
        assert a["theta_m_deg"] != tt.contact(soil, model=model, sinkage=0.04, slip=slip, slip_angle=beta)["theta_m_deg"]
    straight = [tt.contact(t, model=model, sinkage=0.04, slip=0.3) for t in (soil, tilted)]
    assert straight[0]["W_N"] == straight[1]["W_N"] and straight[0]["theta_m_deg"] == straight[1]["theta_m_deg"]


def test_fit_under_a_slip_angle_recovers_its_soil(tmp_path):
    """Rows made by the model itself at known values, under slip angles, with
    the speeds a testbed logs (the slip column from the total speed, as the
    measured file's): the fit recovers the values from DP, F_y and sinkage,
    and the CLI reads the same file to the same values."""
    truth = tt.Terrain.library("LETE sand").with_values(law="bekker-slip", kphi=2.0e6, c=900.0, n1=0.15, n2=0.3,
                                                          gamma=13000.0)
    tyre, model = tt.Tyre(**WHEEL), tt.Model("wong-reece", sinkage_limit=1.0, slip_sinkage="total")
    rows = []
    for deg in (0.0, 20.0, 45.0, 70.0):
        for slip in (-0.5, -0.2, 0.1, 0.4, 0.7):
            travel = 0.01
            along = travel * math.cos(math.radians(deg))
            rim = along / (1 - slip) if slip >= 0 else along * (1 + slip)
            r = tt.sinkage(truth, tyre, model, load=20.0, slip=slip, slip_angle=math.radians(deg))
            total = (rim - travel) / max(rim, travel)
            rows.append((deg, total, travel, rim, r["DP_N"], r["Fy_N"], r["z0_m"]))
    path = tmp_path / "angled.csv"
    with open(path, "w") as f:
        f.write("slip_angle_deg,slip,load_N,carriage_speed_m_s,rim_speed_m_s,Fx_N,Fy_N,sinkage_m\n")
        for deg, total, travel, rim, dp, fy, z in rows:
            f.write(f"{deg!r},{total!r},20,{travel!r},{rim!r},{dp!r},{fy!r},{z!r}\n")
    import pandas
    data = pandas.read_csv(path)
    start = truth.with_values(kphi=1.5e6, c=600.0, n1=0.05)
    keys = ["kphi", "c", "n1"]
    fitted = tt.fit(data, keys, start, tyre, model, sigma={"DP": 1.0, "Fy": 1.0, "sinkage": 0.001})
    for k in keys:
        assert fitted.values[k] == pytest.approx(truth.values[k], rel=1e-6), k
    assert fitted.rmse["Fy"] < 1e-6 and set(fitted.rmse) == {"DP", "Fy", "sinkage"}
    out = tmp_path / "fit.toml"
    wheel = [a for k, v in WHEEL.items() for a in ("--tyre", f"{k}={v}")]
    done = subprocess.run([CLI, "fit", "--data", str(path), "--terrain", "LETE sand", "--set", "law=bekker-slip",
                           "--set", "kphi=1.5e6", "--set", "c=600", "--set", "n1=0.05", "--set", "n2=0.3",
                           "--set", "gamma=13000", *wheel, "--stage", "wong-reece", "--sinkage-limit", "1",
                           "--slip-sinkage", "total", "--sigma", "DP=1,Fy=1,sinkage=0.001", "--fit", ",".join(keys),
                           "-o", str(out)], capture_output=True, text=True, env=CLI_ENV)
    assert done.returncode == 0, done.stderr
    cli = tt.fitted(out)[0]
    for k in keys:
        assert cli.values[k] == pytest.approx(fitted.values[k], rel=1e-9), k


def test_fit_recovers_a_shear_box_and_refuses_bad_data():
    sig, j = np.meshgrid([1e4, 2e4, 4e4], np.linspace(0.001, 0.045, 12), indexing="ij")
    truth = tt.Terrain("bekker", n=1.1, kc=990, kphi=1.5284e6, c=1040, phi=math.radians(28), K=0.025)
    tau = (1040 + sig * math.tan(math.radians(28))) * -np.expm1(-j / 0.025)
    data = {"normal": sig.ravel(), "displacement": j.ravel(), "shear": tau.ravel()}
    r = tt.fit(data, ["c", "phi", "K"], truth.with_values(c=3000.0, phi=0.3, K=0.01))
    assert r.values["c"] == pytest.approx(1040, rel=1e-6) and r.values["K"] == pytest.approx(0.025, rel=1e-6)
    with pytest.raises(tt.InputError, match="1 measured values for 3 parameters"):
        tt.fit({k: v[:1] for k, v in data.items()}, ["c", "phi", "K"], truth)
    with pytest.raises(tt.InputError, match="does not read k1"):
        tt.fit(data, ["c", "k1"], truth)
    with pytest.raises(tt.InputError, match="kind 'bevameter'"):
        tt.fit(data, ["c"], truth, kind="bevameter")
    bad = dict(data, shear=np.where(np.arange(36) == 4, np.nan, data["shear"]))
    with pytest.raises(tt.InputError, match="line 5: the row has no measured value"):
        tt.fit(bad, ["c", "phi", "K"], truth)


def test_gradeability_is_the_cli_gradeability():
    g = tt.gradeability("LETE sand", None, tt.Model("wong-reece"), weight=5493.6)
    row = cli_rows("gradeability", "--terrain", "LETE sand", "--stage", "wong-reece")[0]
    assert g["status"] == "ok" and printed("slope_deg", g["slope_deg"]) == row["slope_deg"]
    assert g["DP_N"] == pytest.approx(5493.6 * math.sin(math.radians(g["slope_deg"])), rel=1e-6)
    assert tt.gradeability("Snow 2", None, tt.Model("wong-reece"), weight=5493.6)["status"] == "immobilised"
    with pytest.raises(tt.InputError, match="slip_max = 1"):
        tt.gradeability("LETE sand", weight=5000, slip_max=1.0)


def test_answers_not_to_trust_blindly_are_flagged_and_missing_ones_are_nan():
    """The README's first case returns more work than the wheel put in (the
    capped elastic return): flagged in CSV, JSON and Python.  An immobilised
    row has no sinkage or forces: empty in CSV, null in JSON, NaN in Python."""
    import json

    args = ["sinkage", "--load", "5493.6", "--slip", "0"]
    row = cli_rows(*args, "--csv")[0]
    assert float(row["efficiency"]) > 1 and row["flags"] == "exit_capped;efficiency_above_1"
    done = subprocess.run([CLI, "--format", "json", "--header", "none", *args], capture_output=True, text=True,
                          env=CLI_ENV)
    assert json.loads(done.stdout.splitlines()[-1])["flags"] == "exit_capped;efficiency_above_1"
    assert tt.sinkage("LETE sand", load=5493.6, slip=0.0)["flags"] == "exit_capped;efficiency_above_1"
    assert "efficiency_above_1" not in tt.sinkage("LETE sand", load=5493.6, slip=0.3)["flags"]
    stuck = ["sinkage", "--terrain", "Sandy loam 6", "--load", "9000"]
    row = cli_rows(*stuck, "--csv")[0]
    assert row["status"] == "immobilised" and row["z0_m"] == row["W_N"] == row["DP_N"] == row["efficiency"] == ""
    assert float(row["max_load_N"]) > 0
    done = subprocess.run([CLI, "--format", "json", "--header", "none", *stuck], capture_output=True, text=True,
                          env=CLI_ENV)
    record = json.loads(done.stdout.splitlines()[-1])
    assert record["z0_m"] is None and record["DP_N"] is None and record["max_load_N"] > 0
    r = tt.sinkage("Sandy loam 6", load=9000.0)
    assert r["status"] == "immobilised" and math.isnan(r["z0_m"]) and math.isnan(r["DP_N"]) and r["max_load_N"] > 0


def test_one_slip_angle_range_everywhere():
    """89.9 deg is the largest slip angle in the library, the CLI, Python and
    the FMU (whose slip_angle declares max 1.5690509975 rad)."""
    ok = tt.contact("LETE sand", sinkage=0.03, slip=0.1, slip_angle=math.radians(89.9))
    assert math.isfinite(ok["Fy_N"])
    with pytest.raises(tt.InputError, match=r"outside \[-89.9, 89.9\] deg"):
        tt.contact("LETE sand", sinkage=0.03, slip=0.1, slip_angle=math.radians(89.95))
    done = subprocess.run([CLI, "contact", "--sinkage", "0.03", "--slip-angle", "89.95"], capture_output=True,
                          text=True, env=CLI_ENV)
    assert done.returncode == 2 and "89.9" in done.stderr
