"""terratyre fit against SciPy: the same noisy plate (loading and
unloading) and shear-box data fitted by scipy.optimize.least_squares with
analytic Jacobians; the fitted values, standard errors and correlations of
the record terratyre writes must agree.  Then the record is read back:
terrains --show and a sweep's CSV header mark the fitted values.

Usage: /usr/bin/python3 scipy_fit_reference.py TERRATYRE"""
import os
import re
import subprocess
import sys
import tempfile

import numpy as np
from scipy.optimize import least_squares

TT = sys.argv[1]
from checks import check, finish


def run(args, cwd):
    p = subprocess.run([TT] + args, cwd=cwd, capture_output=True, text=True)
    if p.returncode != 0:
        print(p.stdout, p.stderr)
    return p


def read_record(path):
    """The values, fitted keys and covariance of a terratyre record."""
    text = open(path).read()
    values = {m.group(1): float(m.group(2))
              for m in re.finditer(r"^(\w+) = (-?[0-9.eE+-]+)$", text, re.M)}
    keys = re.search(r'^fitted = \[(.*)\]$', text, re.M).group(1)
    keys = [k.strip().strip('"') for k in keys.split(",")]
    cov = [float(v) for v in re.search(r"^covariance = \[(.*)\]$", text, re.M).group(1).split(",")]
    return values, keys, np.array(cov).reshape(len(keys), len(keys)), text


def compare(name, keys, x_tt, cov_tt, x_ref, cov_ref, value_tol, error_tol):
    se_tt, se_ref = np.sqrt(np.diag(cov_tt)), np.sqrt(np.diag(cov_ref))
    rel = np.abs(x_tt - x_ref) / np.abs(x_ref)
    check(np.all(rel < value_tol), f"{name}: values agree with SciPy to {rel.max():.2e} (< {value_tol:g})")
    rel_se = np.abs(se_tt - se_ref) / se_ref
    check(np.all(rel_se < error_tol),
          f"{name}: standard errors agree to {rel_se.max():.2e} (< {error_tol:g}): "
          + ", ".join(f"{k} {s:.4g}" for k, s in zip(keys, se_ref)))
    corr_tt = cov_tt / np.outer(se_tt, se_tt)
    corr_ref = cov_ref / np.outer(se_ref, se_ref)
    d = np.abs(corr_tt - corr_ref).max()
    check(d < error_tol, f"{name}: correlations agree to {d:.2e}")


def covariance(result, dof):
    j = result.jac
    chi2 = np.sum(result.fun ** 2)
    return np.linalg.inv(j.T @ j) * chi2 / dof


rng = np.random.default_rng(20261215)
with tempfile.TemporaryDirectory() as tmp:
    # ---- plate: Bekker loading at three widths, Wong's unloading at one ----
    n, kc, kphi, k0, au = 1.1, 990.0, 1.5284e6, 5e6, 2e8
    rows = []
    for b in (0.05, 0.1, 0.2):
        for z in np.arange(1, 11) * 0.005:
            rows.append((b, z, np.nan))
    for zu in (0.03, 0.04):
        for k in range(1, 6):
            rows.append((0.1, zu - 0.0005 * k, zu))
    rows = np.array(rows)
    b, z, zu = rows.T
    loading = np.isnan(zu)

    def plate(x):
        n_, kc_, kphi_, k0_, au_ = x
        k = kc_ / b + kphi_
        p = k * z ** n_
        zz = np.where(loading, z, zu)
        pu = k * zz ** n_
        return np.where(loading, p, pu - (k0_ + au_ * zz) * (zz - z))

    def plate_jac(x):
        n_, kc_, kphi_, k0_, au_ = x
        zz = np.where(loading, z, zu)
        k = kc_ / b + kphi_
        d = np.zeros((len(z), 5))
        d[:, 0] = k * zz ** n_ * np.log(zz)
        d[:, 1] = zz ** n_ / b
        d[:, 2] = zz ** n_
        d[:, 3] = np.where(loading, 0.0, -(zz - z))
        d[:, 4] = np.where(loading, 0.0, -zz * (zz - z))
        return d / sigma_p

    sigma_p = 500.0
    p_meas = plate([n, kc, kphi, k0, au]) + sigma_p * rng.standard_normal(len(z))
    csv = os.path.join(tmp, "plate.csv")
    with open(csv, "w") as f:
        f.write("# synthetic plate test: SI units\nwidth_m,sinkage_m,unload_from_m,pressure_Pa,pressure_std_Pa\n")
        for bi, zi, ui, pi in zip(b, z, zu, p_meas):
            f.write(f"{bi!r},{zi!r},{'' if np.isnan(ui) else repr(ui)},{pi!r},{sigma_p!r}\n")
    x0 = np.array([0.9, 3000.0, 1e6, 1e7, 1e8])
    ref = least_squares(lambda x: (plate(x) - p_meas) / sigma_p, x0, jac=plate_jac, method="lm",
                        x_scale="jac", ftol=1e-15, xtol=1e-15, gtol=1e-15)
    p = run(["fit", "--data", csv, "--set", "n=0.9", "--set", "kc=3000", "--set", "kphi=1e6", "--set", "k0=1e7",
             "--set", "Au=1e8", "--terrain", "Dry sand", "--fit", "n,kc,kphi,k0,Au", "--name", "plate fit",
             "--date", "2026-12-15", "-o", os.path.join(tmp, "plate.toml")], tmp)
    check(p.returncode == 0, "plate fit runs")
    if p.returncode == 0:
        values, keys, cov, text = read_record(os.path.join(tmp, "plate.toml"))
        x_tt = np.array([values[k] for k in keys])
        compare("plate", keys, x_tt, cov, ref.x, covariance(ref, len(z) - 5), 1e-6, 1e-4)
        check('fitted_source = "fitted to plate.csv, 2026-12-15"' in text, "the record says what it was fitted to")
        show = run(["terrains", "--terrain-file", os.path.join(tmp, "plate.toml"), "--show", "plate fit"], tmp)
        fitted_rows = [l for l in show.stdout.splitlines() if re.search(r"\bfitted\b", l) and not l.startswith("  fitted values")]
        check(show.returncode == 0 and len(fitted_rows) == 5, "terrains --show marks the five fitted values")
        sweep = run(["sweep", "--terrain-file", os.path.join(tmp, "plate.toml"), "--terrain", "plate fit",
                     "--load", "3000", "--slip", "0.2", "--stage", "wong-reece"], tmp)
        check(sweep.returncode == 0 and "kphi=1.5" in sweep.stdout and "(fitted)" in sweep.stdout,
              "a sweep's CSV header marks the fitted values")

    # ---- shear box: three normal stresses, Janosi-Hanamoto ----
    c, phi, K = 1040.0, np.radians(28.0), 0.025
    sig, j = np.meshgrid([1e4, 2e4, 4e4], 0.001 + 0.004 * np.arange(12), indexing="ij")
    sig, j = sig.ravel(), j.ravel()

    def shear(x):
        return (x[0] + sig * np.tan(x[1])) * -np.expm1(-j / x[2])

    def shear_jac(x):
        e = np.exp(-j / x[2])
        s = x[0] + sig * np.tan(x[1])
        return np.column_stack([1 - e, sig / np.cos(x[1]) ** 2 * (1 - e), -s * e * j / x[2] ** 2]) / sigma_s

    sigma_s = 200.0
    tau = shear([c, phi, K]) + sigma_s * rng.standard_normal(len(j))
    csv = os.path.join(tmp, "shear.csv")
    with open(csv, "w") as f:
        f.write("normal_stress_Pa,displacement_m,shear_stress_Pa\n")
        for si, ji, ti in zip(sig, j, tau):
            f.write(f"{si!r},{ji!r},{ti!r}\n")
    ref = least_squares(lambda x: (shear(x) - tau) / sigma_s, [3000.0, 0.4, 0.01], jac=shear_jac, method="lm",
                        x_scale="jac", ftol=1e-15, xtol=1e-15, gtol=1e-15)
    p = run(["fit", "--data", csv, "--terrain", "Dry sand", "--set", "c=3000", "--set", "phi=23",
             "--set", "K=0.01", "--fit", "c,phi,K", "--sigma", "shear=200", "-o", os.path.join(tmp, "shear.toml")],
            tmp)
    check(p.returncode == 0, "shear-box fit runs")
    if p.returncode == 0:
        values, keys, cov, _ = read_record(os.path.join(tmp, "shear.toml"))
        x_tt = np.array([values["c"], np.radians(values["phi"]), values["K"]])  # phi is written in degrees
        compare("shear box", keys, x_tt, cov, ref.x, covariance(ref, len(j) - 3), 1e-6, 1e-4)
        # unit weights (no sigma): the same values, the covariance still scaled by the scatter
        p2 = run(["fit", "--data", csv, "--terrain", "Dry sand", "--fit", "c,phi,K", "-o",
                  os.path.join(tmp, "shear_unit.toml")], tmp)
        v2, _, cov2, _ = read_record(os.path.join(tmp, "shear_unit.toml"))
        check(p2.returncode == 0 and abs(v2["c"] / values["c"] - 1) < 1e-6 and
              np.allclose(np.sqrt(np.diag(cov2)), np.sqrt(np.diag(cov)), rtol=1e-4),
              "unit weights give the same values and standard errors (relative sigma)")

sys.exit(finish("scipy fit reference"))
