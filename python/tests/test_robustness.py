"""The extension as a hostile or careless caller drives it: impossible sizes,
objects that were never initialised, one QuarterCar from two threads, and
values that are not numbers.  Each case crashed, lost work or was taken
silently before."""
import threading

import numpy as np
import pytest

import terratyre as tt


@pytest.mark.parametrize("call", [tt.contact, tt.sinkage])
def test_a_broadcast_too_large_to_hold_is_a_memory_error_naming_it(call):
    first = "sinkage" if call is tt.contact else "load"
    args = {first: np.full((2**21, 1, 1), 0.05 if call is tt.contact else 3000.0),
            "slip": np.zeros((1, 2**20, 1)), "slip_angle": np.zeros((1, 1, 2**20))}
    with pytest.raises(MemoryError, match="2305843009213693952 items"):
        call("LETE sand", **args)


def test_a_quarter_car_made_by_new_alone_refuses_every_call():
    car = tt.QuarterCar.__new__(tt.QuarterCar)
    for call in (car.outputs, lambda: car.step(0.1), lambda: car.set_torque(100.0), lambda: car.t):
        with pytest.raises(tt.InputError, match="not initialised"):
            call()


def test_a_subclass_that_skips_init_refuses_every_call():
    class Lazy(tt.QuarterCar):
        def __init__(self):  # no super().__init__
            pass

    with pytest.raises(tt.InputError, match="not initialised"):
        Lazy().step(0.01)


def test_a_failed_reinit_leaves_a_car_that_refuses_until_initialised_again():
    car = tt.QuarterCar()
    car.step(0.05)
    with pytest.raises(tt.InputError, match="end_time"):
        car.__init__(text="[run]\nend_time = -1\n")
    with pytest.raises(tt.InputError, match="not initialised"):
        car.step(0.01)
    car.__init__()
    assert car.t == 0.0
    assert car.step(0.01)[0] == "ok"


def test_two_threads_stepping_one_car_take_turns_and_lose_no_step():
    car = tt.QuarterCar()

    def steps():
        for _ in range(25):
            car.step(0.01)

    threads = [threading.Thread(target=steps) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert car.t == pytest.approx(0.5, abs=1e-12)
    alone = tt.QuarterCar()
    for _ in range(50):
        alone.step(0.01)
    assert car.outputs() == alone.outputs()  # the same steps, in turn: the same state


def test_init_from_one_thread_while_another_steps_is_serialised():
    car = tt.QuarterCar()
    errors = []

    def steps():
        for _ in range(40):
            try:
                car.step(0.01)
            except tt.InputError as e:  # only between a failed and a good __init__: never here
                errors.append(e)

    def inits():
        for _ in range(20):
            car.__init__()

    threads = [threading.Thread(target=steps), threading.Thread(target=inits)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert 0.0 <= car.t <= 0.4 + 1e-12
    assert np.isfinite(list(car.outputs().values())).all()


@pytest.mark.parametrize("call, match", [
    (lambda: tt.contact("LETE sand", sinkage=10**400), "sinkage = 1000.* is too large for a double"),
    (lambda: tt.contact("LETE sand", sinkage="0.05"), "sinkage must be a number, not str"),
    (lambda: tt.contact("LETE sand", sinkage=["0.05", "0.06"]), "sinkage must be an array of numbers"),
    (lambda: tt.contact("LETE sand", sinkage=True), "sinkage must be a number, not bool"),
    (lambda: tt.contact("LETE sand", sinkage=np.array([True, False])), "sinkage must be an array of numbers"),
    (lambda: tt.contact("LETE sand", sinkage=0.05, slip=[0.1, None]), "slip must be an array of numbers"),
    (lambda: tt.contact("LETE sand", sinkage=0.05, slip=1j), "slip must be a number, not complex"),
    (lambda: tt.sinkage("LETE sand", load="3000"), "load must be a number, not str"),
    (lambda: tt.Tyre(radius=True), "radius must be a number, not bool"),
    (lambda: tt.Tyre(radius="0.4"), "radius must be a number, not str"),
    (lambda: tt.Terrain(n="1.1"), "n must be a number, not str"),
    (lambda: tt.Model(nodes=True), "nodes must be a number, not bool"),
    (lambda: tt.gradeability("LETE sand", weight=None), "weight must be a number, not NoneType"),
    (lambda: tt.max_drawbar_pull("LETE sand", load="5000"), "load must be a number, not str"),
    (lambda: tt.distribution("LETE sand", sinkage=np.array([])), "broadcast to no element"),
    (lambda: tt.distribution("LETE sand", sinkage=0.05, points=20.5), "points must be a whole number"),
    (lambda: tt.contact("LETE sand", sinkage=0.05, skid=-0.5), "skid -0.5 must be >= 0"),
    (lambda: tt.contact("LETE sand", sinkage=0.05, skid="0.5"), "skid must be a number, not str"),
])
def test_what_is_not_a_number_is_refused_by_name(call, match):
    with pytest.raises(tt.InputError, match=match):
        call()


def test_a_binary_file_as_a_scenario_is_refused_by_name(tmp_path):
    path = tmp_path / "binary.toml"
    path.write_bytes(bytes(range(256)))
    with pytest.raises(tt.InputError, match="is not UTF-8 text"):
        tt.simulate(path)
    with pytest.raises(tt.InputError, match="is not UTF-8 text"):
        tt.QuarterCar(path)


def test_numpy_numbers_of_every_width_still_pass():
    ref = tt.contact("LETE sand", sinkage=0.05, slip=0.2)["W_N"]
    for x in (np.float32(0.05), np.float64(0.05), np.array(0.05), np.array([0.05], dtype=np.float32)):
        got = np.ravel(tt.contact("LETE sand", sinkage=x, slip=np.int64(0) + 0.2)["W_N"])[0]
        assert got == pytest.approx(ref, rel=1e-6)  # float32 rounds the sinkage
    assert tt.contact("LETE sand", sinkage=np.array([1, 2]) * 0.025)["W_N"].shape == (2,)


def test_a_scenario_reads_its_files_from_its_own_folder(tmp_path):
    folder = tmp_path / "ex"
    folder.mkdir()
    (folder / "scenario.toml").write_text('[torque]\nkind = "series"\nfile = "series.csv"\n[run]\nend_time = 0.5\n')
    (folder / "series.csv").write_text("0,300\n10,300\n")
    (tmp_path / "exseries.csv").write_text("0,3000\n10,3000\n")  # the folder's name and the file's, run together
    run = tt.simulate(folder / "scenario.toml")
    assert set(np.asarray(run["torque_Nm"])) == {300.0}
    car = tt.QuarterCar(folder / "scenario.toml")
    car.step(0.1)
    assert car.outputs()["torque_Nm"] == 300.0


def test_names_that_are_not_utf8_read_back_and_messages_show_control_characters_escaped(tmp_path):
    path = tmp_path / "latin1.toml"
    path.write_bytes(b'[[terrain]]\nname = "Sable \xe9tal\xe9"\nunits = "SI"\nn = 1\nkc = 1e3\nkphi = 1e6\n'
                     b'c = 1e3\nphi = 30\nK = 0.02\n')
    (terrain,) = tt.terrains(path)
    assert terrain.name == "Sable \\xe9tal\\xe9"
    assert tt.contact(terrain, model=tt.Model("front"), sinkage=0.05)["W_N"] > 0
    with pytest.raises(tt.InputError) as e:
        tt.simulate(text='[terrain]\nname = "LETE\x1b[2J sand"\n')
    assert "\x1b" not in str(e.value) and "0x1b" in str(e.value)
    with pytest.raises(tt.InputError) as e:
        tt.Terrain.library("x", file=path).name
    assert "\x1b" not in str(e.value)


def test_a_text_column_in_fit_data_is_refused_by_name():
    """Text in a column fit reads is refused by name; other columns (a trial's
    name, a note) are not read, as by the CLI."""
    data = {"normal": [1000.0, 2000.0], "displacement": [0.01, 0.02], "shear": ["5e3 Pa", 9.0e3], "note": ["a", "b"]}
    with pytest.raises(tt.InputError, match="column 'shear' is not numbers"):
        tt.fit(data, ["c"], "LETE sand")


def test_a_missing_optional_module_names_its_debian_package(monkeypatch):
    import importlib

    real = importlib.import_module

    def without_pandas(name, *args):
        if name == "pandas":
            raise ModuleNotFoundError("No module named 'pandas'", name="pandas")
        return real(name, *args)

    monkeypatch.setattr(importlib, "import_module", without_pandas)
    with pytest.raises(tt.MissingModule, match="apt-get install python3-pandas"):
        tt.contact("LETE sand", sinkage=[0.05], dataframe=True)
