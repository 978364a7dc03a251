#!/usr/bin/env python3
"""Figure 5 analogue (offline SRBM): executed CoM trajectory of the leap vs the MPC predictions made at the
trigger and at lift-off, side view (x-z), with the body's pitch drawn as arrows along the body x axis.

Usage: planner_compare --scenario leap_platform --trajectory-dir DIR
       plot_leap.py DIR OUT.png [--planner tv_mpc]
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def body_x_axis(d):
    """World x and z components of the body x axis for quaternions (w, x, y, z)."""
    w, x, y, z = d["qw"], d["qx"], d["qy"], d["qz"]
    return 1 - 2 * (y * y + z * z), 2 * (x * z - w * y)


def arrows(ax, d, idx, color, scale=0.08, label=None):
    ux, uz = body_x_axis(d)
    for j, i in enumerate(idx):
        ax.annotate("", xy=(d["x_m"][i] + scale * ux[i], d["z_m"][i] + scale * uz[i]),
                    xytext=(d["x_m"][i], d["z_m"][i]),
                    arrowprops=dict(arrowstyle="->", color=color, lw=1.6))
    if label:
        ax.plot([], [], color=color, lw=1.6, label=label)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("out")
    ap.add_argument("--planner", default="tv_mpc")
    a = ap.parse_args()
    prefix = os.path.join(a.dir, "leap_platform_" + a.planner)
    ex = load(prefix + "_executed.csv")
    tr = load(prefix + "_predicted_trigger.csv")
    lo = load(prefix + "_predicted_liftoff.csv")

    fig, ax = plt.subplots(figsize=(8, 4.8))
    # Terrain: floor and the platform (0.2 m at x = 0.5, rising 20 deg towards +x, from x = 0.25).
    xs = np.linspace(-0.4, 1.0, 200)
    tilt = np.deg2rad(20.0)
    plat = 0.2 + (xs - 0.5) * np.tan(tilt)
    ax.fill_between(xs, -0.05, np.where(xs >= 0.25, np.maximum(plat, 0.0), 0.0), color="0.85", label="terrain")
    ax.plot(ex["x_m"], ex["z_m"], "k-", lw=2, label="executed CoM")
    ax.plot(tr["x_m"], tr["z_m"], "o--", color="tab:orange", ms=3, label="predicted at the trigger")
    ax.plot(lo["x_m"], lo["z_m"], "s:", color="tab:green", ms=3, label="predicted at lift-off")
    step = max(1, len(ex["t_s"]) // 14)
    arrows(ax, ex, range(0, len(ex["t_s"]), step), "0.4", label="executed orientation (body x)")
    arrows(ax, ex, [0], "tab:red", label="initial orientation")
    arrows(ax, tr, [len(tr["t_s"]) - 1], "tab:blue", label="predicted final orientation")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.set_aspect("equal")
    ax.set_xlim(-0.4, 1.0)
    ax.set_ylim(-0.05, 0.75)
    ax.set_title("Leap onto a 0.2 m platform tilted 20 deg (%s, OFFLINE SRBM)" % a.planner)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()
