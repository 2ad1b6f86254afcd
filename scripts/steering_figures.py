#!/usr/bin/python3
"""The steering figures of docs/steering.md, from `terratyre sweep --slip-angle`:
lateral force and aligning moment against the slip angle at several slips
(the way tyre engineers read Pacejka curves), and the friction ellipse (F_y
against F_x over slips at fixed slip angles).
Usage (Debian's python3 with matplotlib): steering_figures.py TERRATYRE OUT_DIR
"""
import csv
import io
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TERRAINS = ("LETE sand", "Dry sand", "Sandy loam 1")
LOAD = 3000.0  # N per tyre


def sweep(tool, terrain, slips, angles):
    args = [tool, "sweep", "--terrain", terrain, "--load", repr(LOAD), "--slip", slips, "--slip-angle", angles]
    done = subprocess.run(args, capture_output=True, text=True, check=True)
    rows = [line for line in done.stdout.splitlines() if not line.startswith("#")]
    return [{k: (v if k in ("terrain", "stage", "status", "flags") else float(v)) for k, v in r.items()}
            for r in csv.DictReader(io.StringIO("\n".join(rows)))]


def curves(tool, out):
    fig, axes = plt.subplots(2, len(TERRAINS), figsize=(10, 6), sharex=True)
    for j, terrain in enumerate(TERRAINS):
        rows = sweep(tool, terrain, "0,0.1,0.3,0.6", "0:40:1")
        for slip in (0.0, 0.1, 0.3, 0.6):
            part = [r for r in rows if r["slip"] == slip and r["status"] == "ok"]
            beta = [r["slip_angle_deg"] for r in part]
            axes[0][j].plot(beta, [-r["Fy_N"] / LOAD for r in part], label=f"i = {slip:g}")
            axes[1][j].plot(beta, [r["Mz_Nm"] for r in part], label=f"i = {slip:g}")
        axes[0][j].set_title(f"{terrain}, {LOAD:g} N, full model", fontsize=10)
        axes[1][j].set_xlabel("slip angle [deg]")
    axes[0][0].set_ylabel("-F_y / W")
    axes[1][0].set_ylabel("M_z [N m]")
    axes[0][0].legend(fontsize=8)
    for a in axes.flat:
        a.grid(alpha=0.3)
    fig.suptitle("Lateral force and aligning moment against the slip angle (ISO 8855: F_y < 0 for beta > 0)")
    fig.tight_layout()
    fig.savefig(f"{out}/lateral_force_vs_slip_angle.png", dpi=120)


def ellipse(tool, out):
    fig, axes = plt.subplots(1, len(TERRAINS), figsize=(10, 3.8))
    for j, terrain in enumerate(TERRAINS):
        rows = sweep(tool, terrain, "-0.6:0.9:0.02", "0,2,5,10,20,40")
        for beta in (0, 2, 5, 10, 20, 40):
            part = [r for r in rows if r["slip_angle_deg"] == beta and r["status"] == "ok"]
            axes[j].plot([r["DP_N"] / LOAD for r in part], [-r["Fy_N"] / LOAD for r in part],
                         label=f"{beta:g} deg")
        axes[j].set_title(terrain, fontsize=10)
        axes[j].set_xlabel("F_x / W (slip -0.6 .. 0.9)")
        axes[j].grid(alpha=0.3)
    axes[0].set_ylabel("-F_y / W")
    axes[0].legend(fontsize=8, title="slip angle")
    fig.suptitle(f"Friction ellipse: F_y against F_x at {LOAD:g} N, full model, isotropic shear")
    fig.tight_layout()
    fig.savefig(f"{out}/friction_ellipse.png", dpi=120)


def main():
    tool, out = sys.argv[1], sys.argv[2]
    curves(tool, out)
    ellipse(tool, out)
    print(f"figures in {out}/")


if __name__ == "__main__":
    main()
