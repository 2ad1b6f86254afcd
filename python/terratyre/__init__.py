"""terratyre: an off-road tyre on soft terrain, from Python.

The C library does the work.  This package only names things:

- ``Terrain``, ``Tyre`` and ``Model`` are validated once, by the library's
  own parameter tables;
- ``contact``, ``sinkage`` and ``distribution`` take numbers or numpy
  arrays, which broadcast.  They loop in C with the GIL released.
- ``simulate`` runs a quarter-car scenario;
- ``fit`` calibrates terrain values to measurements (``terratyre fit``).

Results are mappings from the CLI's CSV column names (``W_N``, ``DP_N``,
``M_Nm``, ``status``, ...) to arrays, or to floats for a scalar call.
All values are in SI units; angles are in radians except the ``*_deg``
result columns.

    >>> import terratyre as tt
    >>> r = tt.contact("LETE sand", sinkage=0.05, slip=0.2)
    >>> round(r["W_N"])
    16410
"""
import math
import os

import numpy as np

from . import _native
from ._optional import MissingModule, need


class Error(Exception):
    """Every error terratyre raises."""


class InputError(Error, ValueError):
    """A value outside what the model allows; the message names it and the range."""


class ModelError(Error, RuntimeError):
    """The model could not answer (a run whose state stopped being finite)."""


_native.set_errors(Error, InputError, ModelError)
_TABLES = _native.tables()
__version__ = _TABLES["version"]
CHOICES = {k: tuple(v) for k, v in _TABLES["choices"].items()}
"""The names each model choice takes (``CHOICES["exit"]``, ...), from the C tables."""


def slip_from_skid(skid):
    """Slip i for Wong & Reece's towed-wheel skid S = v/(r omega) - 1 >= 0: i = -S/(1+S)."""
    skid = np.asarray(skid, dtype=float)
    return -skid / (1.0 + skid)


class Terrain:
    """A soil: a pressure-sinkage law and its values in SI (phi in rad).

    Build one from keyword arguments, ``Terrain(law="bekker", n=1.1, kc=990, ...)``,
    or take one from a library with ``Terrain.library("LETE sand")``.
    ``provenance`` records where each value came from: measured, assumed,
    override, or "not given".  k0, Au, c1 and c2 are optional; a model that
    reads a missing one refuses and names it.
    """

    def __init__(self, law="bekker", name="custom", source="keyword arguments", **values):
        self.values = {k: _real(k, v) for k, v in values.items()}
        self._packed = _native.pack_terrain(law, self.values)
        self.name, self.law, self.source = name, law, source
        self.provenance = {k: "override" for k in values}

    @classmethod
    def _from_record(cls, record):
        t = cls.__new__(cls)
        t._packed = record["packed"]
        t.name, t.law, t.source = record["name"], record["law"], record["source"]
        t.values = dict(record["values"])
        t.provenance = dict(record["provenance"])
        return t

    @classmethod
    def library(cls, name, file=None):
        """The terrain called name (case, spaces, - and _ ignored) in the built-in library or a file."""
        want = _normalise(name)
        for record in _library(file):
            if _normalise(record["name"]) == want:
                return cls._from_record(record)
        raise InputError(f"unknown terrain {name!r}; terratyre.terrains() lists the names")

    def with_values(self, law=None, **values):
        """A copy with values replaced (SI), and optionally another law."""
        merged = {k: v for k, v in self.values.items() if not np.isnan(v)}
        merged.update(values)
        t = Terrain(law or self.law, self.name, self.source, **merged)
        t.provenance = dict(self.provenance)
        t.provenance.update({k: "override" for k in values})
        return t

    def __repr__(self):
        return f"Terrain({self.name!r}, law={self.law!r})"


def _normalise(name):
    return "".join(ch.lower() for ch in name if ch.isalnum())


_BUILTIN = None


def _library(file=None):
    global _BUILTIN
    if file is not None:
        return _native.library(os.fspath(file))
    if _BUILTIN is None:  # parsed once; the records are immutable
        _BUILTIN = _native.library(None)
    return _BUILTIN


def terrains(file=None):
    """Every terrain of the built-in library (or of a terrain file)."""
    return [Terrain._from_record(r) for r in _library(file)]


def fitted(file):
    """The set-up of a fitted record (``terratyre fit -o FILE``): ``(terrain, tyre, model)``.

    The record carries the terrain it fitted and the tyre and model its wheel
    rows were predicted with, so that ``contact(*fitted(FILE), ...)`` repeats
    the fit's set-up exactly (the CLI's ``--fitted FILE``).  Change the tyre
    with ``Tyre(**{**tyre.values, "lug_height": 0.005})`` and the model with
    ``Model(model.stage, **{**model.options, "tread": True})``.  A record
    without its set-up (a plain terrain file, or one written before records
    carried it) raises InputError.
    """
    record = _native.fitted(os.fspath(file))
    settings = {("lambda_" if k == "lambda" else k): v for k, v in record["settings"].items()}
    return (Terrain._from_record(record["terrain"]), Tyre(**record["tyre"]),
            Model(record["stage"], **record["switches"], **settings))


class Tyre:
    """The tyre: the library's defaults with keyword overrides in SI
    (radius, width, lug_height, lug_fraction, lug_friction, stiffness)."""

    def __init__(self, **values):
        self.values = {k: _real(k, v) for k, v in values.items()}
        self._packed = _native.pack_tyre(self.values)
        self.radius = float(np.frombuffer(self._packed[:8], dtype=np.float64)[0])

    def __repr__(self):
        return f"Tyre({', '.join(f'{k}={v}' for k, v in self.values.items())})"


_SWITCHES = ("pressure", "exit", "theta_m", "base_shear", "braking", "math", "lateral_shear", "bulldozing",
             "slip_sinkage", "wall_friction", "tread", "pneumatic")


class Model:
    """A model stage with switches and settings as keyword arguments.

    ``Model("full")``, ``Model("return", tread=True)``,
    ``Model("wong-reece", exit="lambda", lambda_=0.9)``.  The switches take
    the names in ``CHOICES``.  The numeric settings are in SI (nodes,
    sinkage_limit, exit_angle [rad], ...).  ``lambda`` is spelled
    ``lambda_``.  The library refuses a combination that it would not read,
    and the error names the conflict.
    """

    def __init__(self, stage="full", **options):
        switches = {k: v for k, v in options.items() if k in _SWITCHES}
        settings = {("lambda" if k == "lambda_" else k): v for k, v in options.items() if k not in _SWITCHES}
        self.stage, self.options = stage, dict(options)
        self._packed = _native.pack_model(stage, switches, settings)

    def __repr__(self):
        opts = "".join(f", {k}={v!r}" for k, v in self.options.items())
        return f"Model({self.stage!r}{opts})"


_DEFAULT_TYRE = None
_DEFAULT_MODEL = None


def _resolve(terrain, tyre, model):
    global _DEFAULT_TYRE, _DEFAULT_MODEL
    if tyre is None:
        _DEFAULT_TYRE = _DEFAULT_TYRE or Tyre()
        tyre = _DEFAULT_TYRE
    if model is None:
        _DEFAULT_MODEL = _DEFAULT_MODEL or Model()
        model = _DEFAULT_MODEL
    elif isinstance(model, str):
        model = Model(model)
    if not isinstance(tyre, Tyre) or not isinstance(model, Model):
        raise InputError("tyre must be a terratyre.Tyre and model a terratyre.Model or a stage name")
    if isinstance(terrain, str):
        terrain = Terrain.library(terrain)
    if not isinstance(terrain, Terrain):
        raise InputError(f"terrain must be a name or a terratyre.Terrain, not {type(terrain).__name__}")
    return terrain, tyre, model


def _over_terrains(fn, terrain, tyre, model, a, slip, beta, dataframe):
    """One terrain, or a list of them stacked along a new first axis."""
    if isinstance(terrain, (list, tuple)):
        if not terrain:
            raise InputError("the list of terrains is empty")
        parts = [fn(*_resolve(t, tyre, model), a, slip, beta) for t in terrain]
        out = {k: np.stack([np.asarray(p[k]) for p in parts]) for k in parts[0]}
        out["terrain"] = np.array([_resolve(t, tyre, model)[0].name for t in terrain], dtype=object)
    else:
        t, y, m = _resolve(terrain, tyre, model)
        out = fn(t, y, m, a, slip, beta)
    return _as_frame(out) if dataframe else out


def _as_frame(out):
    pandas = need("pandas", "dataframe=True")

    cols = {k: np.ravel(v) for k, v in out.items() if k != "terrain"}
    n = len(cols["W_N"])
    if "terrain" in out:  # repeat each terrain's name over its block of rows
        cols = {"terrain": np.repeat(out["terrain"], n // len(out["terrain"])), **cols}
    return pandas.DataFrame(cols)


def _slip_of(slip, skid):
    if skid is None:
        return slip
    if slip is not None and np.any(np.asarray(slip) != 0):
        raise InputError("give slip or skid, not both")
    skid = _number(skid, "skid")
    if np.any(np.asarray(skid) < 0) or np.any(np.isnan(skid)):
        raise InputError(f"skid {skid!r:.60} must be >= 0 (S = v/(r omega) - 1 of a towed wheel; a driven wheel "
                         "takes slip)")
    return slip_from_skid(skid) if np.ndim(skid) else float(slip_from_skid(skid))


def contact(terrain, tyre=None, model=None, *, sinkage, slip=0.0, skid=None, slip_angle=0.0, dataframe=False):
    """Forces at a hub sinkage [m] and slip (or Wong & Reece skid).

    sinkage, slip and slip_angle are numbers or arrays that broadcast.  The
    result maps the CLI's CSV columns to arrays (floats for scalars); a list
    of terrains adds a first axis.  dataframe=True returns a pandas DataFrame.
    slip_angle [rad] (ISO 8855, > 0 moving left) gives Fy_N, Mz_Nm and
    bulldozing_N (docs/steering.md), 0 at 0, and slip_angle_deg.
    """
    if (type(sinkage) is float and type(slip) is float and type(slip_angle) is float and skid is None
            and not dataframe and type(terrain) is Terrain and type(tyre) is Tyre and type(model) is Model):
        return _native.contact(terrain._packed, tyre._packed, model._packed, sinkage, slip, slip_angle)  # fast path
    slip = _slip_of(slip, skid)
    return _over_terrains(lambda t, y, m, a, s, b: _native.contact(t._packed, y._packed, m._packed, a, s, b),
                          terrain, tyre, model, _number(sinkage, "sinkage"), _number(slip, "slip"),
                          _number(slip_angle, "slip_angle"), dataframe)


def sinkage(terrain, tyre=None, model=None, *, load, slip=0.0, skid=None, slip_angle=0.0, dataframe=False):
    """The smallest hub sinkage that carries load [N] at slip: the load balance.

    A wheel that no sinkage within the limit can carry is a status,
    "immobilised", with the largest load carried in max_load_N.  It does not
    raise.  load, slip and slip_angle [rad] broadcast as in contact().
    """
    slip = _slip_of(slip, skid)
    return _over_terrains(lambda t, y, m, a, s, b: _native.sinkage(t._packed, y._packed, m._packed, a, s, b),
                          terrain, tyre, model, _number(load, "load"), _number(slip, "slip"),
                          _number(slip_angle, "slip_angle"), dataframe)


def _real(name, x):
    """One number as a float: Python and NumPy ints and floats only (a
    bool, a string or None is refused, as is a value beyond a double)."""
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, (int, float, np.integer, np.floating)):
        raise InputError(f"{name} must be a number, not {type(x).__name__} {x!r:.60}")
    try:
        return float(x)
    except OverflowError:
        raise InputError(f"{name} = {x!r:.60} is too large for a double (at most about 1.8e308)") from None


def _number(x, name="value"):
    """Python numbers pass as floats (the C scalar fast path); arrays of
    ints or floats as float arrays.  Booleans, strings, None, objects and
    complex numbers are refused by name."""
    if not isinstance(x, (list, tuple, np.ndarray)):
        return _real(name, x)
    try:
        a = np.asarray(x)
    except (TypeError, ValueError, OverflowError):
        raise InputError(f"{name} must be numbers or arrays of numbers, not {x!r:.60}") from None
    if a.dtype.kind not in "iuf":
        raise InputError(f"{name} must be an array of numbers, not of {a.dtype} (for example {a.ravel()[:1]!r:.60})")
    return a.astype(float)


def distribution(terrain, tyre=None, model=None, *, sinkage, slip=0.0, points=181):
    """Normal and shear stress along the contact.

    Returns (stresses, forces).  stresses maps theta_deg, radius_m, depth_m,
    pressure_Pa, shear_Pa, lug_pressure_Pa and lug_shear_Pa to arrays of
    points samples from the exit to the entry; forces is the contact's row.
    With arrays of sinkage and slip (broadcast), stresses have the broadcast
    shape plus a last axis of points, and forces the broadcast shape.
    """
    t, y, m = _resolve(terrain, tyre, model)
    z, s = _number(sinkage, "sinkage"), _number(slip, "slip")
    if isinstance(points, bool) or not isinstance(points, (int, np.integer)):
        raise InputError(f"points must be a whole number, not {type(points).__name__} {points!r:.60}")
    if isinstance(z, float) and isinstance(s, float):
        return _native.distribution(t._packed, y._packed, m._packed, z, s, int(points))
    try:
        z, s = np.broadcast_arrays(z, s)
    except ValueError:
        raise InputError(f"sinkage {np.shape(z)} and slip {np.shape(s)} do not broadcast together") from None
    if z.size == 0:
        raise InputError(f"sinkage {np.shape(z)} and slip {np.shape(s)} broadcast to no element")
    parts = [_native.distribution(t._packed, y._packed, m._packed, float(a), float(b), int(points))
             for a, b in zip(z.ravel(), s.ravel())]
    shape = z.shape
    stresses = {k: np.stack([p[0][k] for p in parts]).reshape(shape + (int(points),)) for k in parts[0][0]}
    forces = {k: np.array([p[1][k] for p in parts], dtype=object if k in ("status", "flags") else float).reshape(shape)
              for k in parts[0][1]}
    return stresses, forces


class Simulation:
    """A quarter-car run: the rows (columns of the CLI's simulate CSV) and how it ended."""

    def __init__(self, columns, status, message, evaluations):
        self.columns, self.status, self.message, self.evaluations = columns, status, message, evaluations

    def __getitem__(self, key):
        return self.columns[key]

    def dataframe(self):
        pandas = need("pandas", "Simulation.dataframe()")

        return pandas.DataFrame(self.columns)

    def __repr__(self):
        n = len(self.columns["t_s"])
        return f"Simulation({self.status!r}, {n} rows, t_end={self.columns['t_s'][-1]:g} s)"


def _scenario_args(scenario, text):
    """(text, name, base_dir) for the C reader: a path, a text, or the default."""
    if scenario is not None and text is not None:
        raise InputError("give a scenario path or its text, not both")
    if scenario is None:
        return text or "", "scenario text", None
    path = os.fspath(scenario)
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise InputError(f"cannot read the scenario {path}: {e.strerror}") from None
    except UnicodeDecodeError as e:
        raise InputError(f"the scenario {path} is not UTF-8 text (byte {e.start}); a scenario is a TOML file") from None
    return text if text.strip() else "# empty: the defaults\n", path, os.path.dirname(os.path.abspath(path))


class QuarterCar(_native.QuarterCar):
    """A scenario's quarter car, advanced step by step (co-simulation).

        car = terratyre.QuarterCar("examples/ramp_torque.toml")   # or text=..., or nothing
        car.set_torque(800.0)             # a constant drive torque from now [N m]
        status, message = car.step(0.01)  # integrate 10 ms with the scenario's integrator
        car.outputs()["hub_sinkage_m"], car.t
    """

    def __init__(self, scenario=None, text=None):
        super().__init__(*_scenario_args(scenario, text))


def simulate(scenario=None, text=None):
    """Runs a scenario file (path), scenario text, or the built-in default (the
    report's set-up) and returns a Simulation.  Immobilisation is a status."""
    return Simulation(*_native.simulate(*_scenario_args(scenario, text)))


def gradeability(terrain, tyre=None, model=None, *, weight, slip_max=0.9):
    """The steepest slope the wheel climbs at steady speed (``terratyre
    gradeability``): a dict of status, slope_deg, grade_pct, slip, normal_load_N,
    DP_N, z0_m, level_DP_N, level_slip.  weight [N] is the load on the wheel;
    a wheel that cannot pull on level ground has status "immobilised", slope 0."""
    t, y, m = _resolve(terrain, tyre, model)
    return _native.gradeability(t._packed, y._packed, m._packed, _real("weight", weight), _real("slip_max", slip_max))


def max_drawbar_pull(terrain, tyre=None, model=None, *, load, slip_max=0.9):
    """The largest drawbar pull over slip in [0, slip_max] at normal load
    [N] (a 0.05 grid refined by Brent's search to 1e-7 in slip): a dict of
    status ("ok", or "immobilised" when a slip of the grid cannot carry the
    load), DP_N, slip, z0_m, evaluations."""
    t, y, m = _resolve(terrain, tyre, model)
    return _native.max_drawbar_pull(t._packed, y._packed, m._packed, _real("load", load), _real("slip_max", slip_max))


_FIT_INPUTS = ("slip", "load", "sinkage", "width", "unload_from", "normal", "displacement", "slip_angle",
               "travel_speed", "rim_speed")
_FIT_TARGETS = ("DP", "torque", "sinkage", "load", "pressure", "shear", "Fy")
_FIT_KINDS = ("wheel", "plate", "shear")


class FitResult:
    """What ``fit`` gives back.

    ``terrain`` is the start with the fitted values in (provenance "fitted");
    ``values``, ``std_errors`` and ``bootstrap_std`` map each fitted key to SI
    values; ``covariance`` and ``correlation`` are arrays in the order of
    ``keys``; ``rmse`` (and ``cv_rmse``) map each target to its RMSE;
    ``predictions`` (and ``cv_predictions``) map each target to one value per
    row (NaN where the row has no such target).  ``warnings`` lists what a
    converged fit still says about itself (a reduced chi-square far above 1,
    values at bounds, values the data do not separate, whose standard errors
    are then infinite), as the CLI's report and record do; ``sigma_origin``
    says how each target was weighed.
    """

    def __init__(self, start, keys, raw):
        self.keys = list(keys)
        self.values = dict(zip(keys, raw["values"].tolist()))
        self.std_errors = dict(zip(keys, raw["std_errors"].tolist()))
        self.covariance, self.correlation = raw["covariance"], raw["correlation"]
        for k in ("chi2", "dof", "rmse", "condition", "iterations", "evaluations", "starts_run", "starts_agreeing",
                  "converged", "message", "warnings", "sigma_origin"):
            setattr(self, k, raw[k])
        self.predictions = {t: raw["predictions"][:, i] for i, t in enumerate(_FIT_TARGETS)}
        self.bootstrap_std = dict(zip(keys, raw["bootstrap_std"].tolist())) if "bootstrap_std" in raw else None
        self.cv_rmse = raw.get("cv_rmse")
        self.cv_predictions = ({t: raw["cv_predictions"][:, i] for i, t in enumerate(_FIT_TARGETS)}
                               if "cv_predictions" in raw else None)
        self.cv_unpredicted = raw.get("cv_unpredicted", 0)
        self.terrain = start.with_values(**self.values)
        self.terrain.provenance.update({k: "fitted" for k in keys})

    def __repr__(self):
        vals = ", ".join(f"{k}={v:.6g}+-{self.std_errors[k]:.3g}" for k, v in self.values.items())
        return f"FitResult({'converged' if self.converged else 'NOT CONVERGED'}: {vals})"


def _fit_columns(data, columns):
    """The columns fit reads, under their keys: columns maps a key to the
    data's column name (the CLI's --columns KEY=HEADER); otherwise the
    first of the header names the CLI knows for it (drawbar_pull_N for DP,
    ...).  Other columns are not read, as by the CLI."""
    names = list(data.keys())
    table = _native.fit_columns()
    columns = dict(columns or {})
    for key, header in columns.items():
        if key not in dict(table):
            raise InputError(f"columns: {key!r} is not a column fit reads ({', '.join(k for k, _ in table)})")
        if header not in names:
            raise InputError(f"columns: {key}={header!r}, but the data has no column {header!r}")
    found = {}
    for key, aliases in table:
        header = columns.get(key) or next((a for a in aliases.split(",") if a in names), None)
        if header is not None:
            found[key] = data[header]
    if "kind" in names:
        found["kind"] = data["kind"]
    return found


def _fit_table(data, kind, columns=None):
    """The rows of data (a mapping of column names to arrays, or a
    DataFrame; _fit_columns) as the extension's table: kind, group, inputs,
    measured, sigma (NaN where no _std column gives it)."""
    data = _fit_columns(data, columns)
    cols = {}
    for k in data.keys():
        if k in ("kind", "group"):
            continue
        try:
            cols[k] = np.asarray(data[k], dtype=float)
        except (TypeError, ValueError):
            raise InputError(f"fit: column {k!r} is not numbers (for example {list(data[k])[:1]!r:.60})") from None
    n = len(next(iter(cols.values()))) if cols else 0
    if n == 0:
        raise InputError("fit needs at least one row of data")
    if "kind" in data.keys():
        kinds = [str(k) for k in data["kind"]]
    elif kind is None:
        kinds = [("wheel" if "slip" in cols else "plate" if "pressure" in cols else "shear")] * n
    else:
        kinds = [kind] * n
    bad = sorted(set(kinds) - set(_FIT_KINDS))
    if bad:
        raise InputError(f"kind {bad[0]!r} is not one of {', '.join(_FIT_KINDS)}")
    kind_id = np.array([_FIT_KINDS.index(k) for k in kinds], dtype=float)
    nan = np.full(n, np.nan)
    if "group" in data.keys():
        labels = [str(g) for g in data["group"]]
    else:  # the CLI's conditions: a wheel's slip, a plate's width, a shear test's normal stress
        key = {"wheel": "slip", "plate": "width", "shear": "normal"}
        labels = [f"{k}|{np.round(cols.get(key[k], nan)[i], 2 if k == 'wheel' else 6)}" for i, k in enumerate(kinds)]
        if "slip_angle" in cols:  # and the slip angle, to the degree (the slip from the speeds, as the CLI)
            beta = np.radians(cols["slip_angle"])
            along = cols.get("travel_speed", nan) * np.cos(beta)
            rim = cols.get("rim_speed", nan)
            with np.errstate(divide="ignore", invalid="ignore"):
                frame = np.where(rim >= along, np.where(rim > 0, 1 - along / rim, 0.0), rim / along - 1)
            slip = np.where(np.isfinite(frame), frame, cols.get("slip", nan))
            labels = [f"{lab}|{np.round(slip[i], 2)}|{np.round(cols['slip_angle'][i])}" if kinds[i] == "wheel"
                      else lab for i, lab in enumerate(labels)]
    group = np.unique(labels, return_inverse=True)[1].astype(float)
    table = [kind_id, group]
    wheel_by_sinkage = np.array([k == "wheel" for k in kinds]) & ~np.isfinite(cols.get("load", nan))
    for k in _FIT_INPUTS:
        v = cols.get(k, nan)
        if k == "sinkage":  # a wheel's sinkage is an input only when it has no load
            v = np.where(np.array([kk != "wheel" for kk in kinds]) | wheel_by_sinkage, v, np.nan)
        table.append(v)
    measured, sigma = [], []
    for t in _FIT_TARGETS:
        v = cols.get(t, nan)
        if t == "sinkage":
            v = np.where(np.array([kk == "wheel" for kk in kinds]) & ~wheel_by_sinkage, v, np.nan)
        if t == "load":
            v = np.where(wheel_by_sinkage, v, np.nan)
        measured.append(v)
        sigma.append(cols.get(t + "_std", np.full(n, np.nan)))
    return np.column_stack(table + measured + sigma)


def fit(data, fit, terrain, tyre=None, model=None, *, kind=None, columns=None, sigma=None, loss="linear",
        loss_scale=1.0, starts=8, seed=1, max_iterations=200, absolute_sigma=False, bootstrap=0,
        cross_validate=False):
    """Least-squares fit of terrain values to measurements (``terratyre fit``).

    data maps column names to arrays (a dict or a DataFrame, such as the
    shipped CSV read by pandas): slip, load or sinkage for wheel rows; width,
    sinkage, unload_from for plate rows; normal, displacement for shear-box
    rows; the measured DP, torque, sinkage, load, pressure, shear or Fy (NaN
    where a row lacks one) and their KEY_std standard deviations; optionally
    kind and group.  Under a slip angle: slip_angle in degrees, as in the
    data files (slip_angle_deg), and with travel_speed and rim_speed
    [m/s] (carriage_speed_m_s, rim_speed_m_s) the wheel-frame slip is
    formed from the speeds (docs/steering.md), as the CLI does.  The CLI's header names are read too (drawbar_pull_N for
    DP, load_N, sinkage_m, ...), and columns = {"DP": "my_pull"} names others
    (the CLI's --columns).  sigma = {"DP": 2.0} sets a target's standard
    deviation (the CLI's --sigma); a target without either takes the
    scatter of repeated conditions, and a fit of several targets refuses
    one it cannot weigh (newtons and metres do not add).  fit lists the
    terrain keys to fit; terrain is the start.  Returns a FitResult; a fit
    that does not converge has converged False and its best point; warnings
    says what a converged fit still cannot be trusted for.
    """
    t, y, m = _resolve(terrain, tyre, model)
    keys = [fit] if isinstance(fit, str) else list(fit)
    asked = dict(sigma or {})
    bad = [k for k in asked if k not in _FIT_TARGETS]
    if bad:
        raise InputError(f"sigma: {bad[0]!r} is not a target ({', '.join(_FIT_TARGETS)})")
    given = {k: _real(f"sigma {k}", v) for k, v in asked.items()}
    bad = [k for k, v in given.items() if not (0 < v < math.inf)]
    if bad:
        raise InputError(f"sigma {bad[0]} = {given[bad[0]]!r}: a standard deviation is a positive finite number")
    asked = [given.get(k, math.nan) for k in _FIT_TARGETS]
    raw = _native.fit(t._packed, y._packed, m._packed, _fit_table(data, kind, columns), keys, loss,
                      float(loss_scale), int(starts), int(seed), int(max_iterations), int(bool(absolute_sigma)),
                      int(bootstrap), int(bool(cross_validate)), asked)
    return FitResult(t, keys, raw)


__all__ = ["Error", "InputError", "ModelError", "Terrain", "Tyre", "Model", "terrains", "contact", "sinkage",
           "distribution", "simulate", "Simulation", "QuarterCar", "slip_from_skid", "fit", "FitResult", "gradeability",
           "max_drawbar_pull", "CHOICES", "fitted",
           "__version__"]
