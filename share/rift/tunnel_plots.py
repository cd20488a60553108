#!/usr/bin/env python3
"""Plots of a karst-tunnel run (tutorial ex13_tunnel): the paper's Figs. 11a-b, 12a-b, 13, 15 and 10a.

  tunnel_plots.py P_monitor.csv [--summary P_summary.md] [--h5 DIR/tunnel_*.h5 ... | --h5dir DIR] [-o OUTDIR]

From P_monitor.csv (columns t, water_level_m, cave_water_fraction, max_speed_water, max_speed_tunnel,
mean_speed_tunnel, n_water_tunnel, tensile, shear, Pt_kPa, ...):
  velocity.png  max water speed (and max / mean in the tunnel) vs time, the stages I-V shaded (read from the
                summary's "stages:" lines when --summary is given)
  level.png     water level in the cave vs time (and the fraction of the water left in the cave)
  cracks.png    cumulative tensile and shear crack counts vs time
  pt.png        impact pressure P_t (Eq. 18) vs time with the 100 kPa limit
From each HDF5 snapshot given with --h5 (or in --h5dir): snapshot_<time>.png, two panels: damage (rock intact grey, broken in
tension red, in shear blue, water light blue) and the water speed (colour; rock faint grey).
Needs numpy, matplotlib (and h5py for --h5): Debian python3-matplotlib python3-h5py; run with /usr/bin/python3.
"""
import argparse
import csv
import os
import re
import sys

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:
    sys.stderr.write("tunnel_plots.py: error: %s; it needs numpy and matplotlib (Debian: apt install python3-matplotlib "
                     "python3-h5py; run with /usr/bin/python3)\n" % e)
    sys.exit(2)

STAGES = ["I", "II", "III", "IV", "V"]
COLOURS = ["#e8f4e8", "#fff3cd", "#fde0c5", "#f8d0d0", "#e0e8f8"]


def die(msg):
    sys.stderr.write("tunnel_plots.py: error: %s\n" % msg)
    sys.exit(2)


def read_csv(path):
    try:
        with open(path) as f:
            rows = list(csv.reader(f))
    except OSError as e:
        die("cannot read %s: %s" % (path, e))
    if len(rows) < 2:
        die("%s has no data rows" % path)
    head = rows[0]
    need = ["t", "water_level_m", "max_speed_water", "tensile", "shear", "Pt_kPa"]
    for n in need:
        if n not in head:
            die("%s lacks column %s (is it an ex13_tunnel monitor file?)" % (path, n))
    data = np.array([[float(v) for v in r] for r in rows[1:] if r], dtype=float)
    return {n: data[:, i] for i, n in enumerate(head)}


def read_stages(path):
    """start times of I..V from the summary (None: not reached)"""
    st = [None] * 5
    if not path:
        return st
    try:
        txt = open(path).read()
    except OSError as e:
        die("cannot read %s: %s" % (path, e))
    for k, s in enumerate(STAGES):
        m = re.search(r"^\s*%s \S.*?starts ([0-9.eE+-]+) s" % s, txt, re.M)
        if m:
            st[k] = float(m.group(1))
    return st


def shade(ax, st, tend):
    for k in range(5):
        if st[k] is None:
            continue
        t1 = tend
        for j in range(k + 1, 5):
            if st[j] is not None:
                t1 = st[j]
                break
        ax.axvspan(st[k], t1, color=COLOURS[k], zorder=0)
        ax.text(0.5 * (st[k] + t1), 0.97, STAGES[k], transform=ax.get_xaxis_transform(), ha="center", va="top", fontsize=9)


def curves(d, st, out, title):
    t = d["t"]
    fig, ax = plt.subplots(figsize=(7, 4))
    shade(ax, st, t[-1])
    ax.plot(t, d["max_speed_water"], "k-", label="max speed, all water")
    if "max_speed_tunnel" in d:
        ax.plot(t, d["max_speed_tunnel"], "r--", label="max speed in the tunnel")
    if "p99_speed_water" in d:
        ax.plot(t, d["p99_speed_water"], "g:", label="99th percentile of the water speed")
    if "mean_speed_tunnel" in d:
        ax.plot(t, d["mean_speed_tunnel"], "b:", label="mean speed in the tunnel")
    ax.set_xlabel("t (s)"), ax.set_ylabel("speed (m/s)"), ax.set_title(title + ": inrush velocity (Fig. 11a)")
    ax.legend(loc="center right", fontsize=8)
    fig.tight_layout(), fig.savefig(os.path.join(out, "velocity.png"), dpi=120), plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4))
    shade(ax, st, t[-1])
    ax.plot(t, d["water_level_m"], "b-", label="water level")
    ax.set_xlabel("t (s)"), ax.set_ylabel("water level in the cave (m)"), ax.set_title(title + ": water level (Fig. 11b)")
    if "cave_water_fraction" in d:
        a2 = ax.twinx()
        a2.plot(t, 100 * d["cave_water_fraction"], "g--", label="water left in the cave")
        a2.set_ylabel("water left in the cave (%)", color="g")
    fig.tight_layout(), fig.savefig(os.path.join(out, "level.png"), dpi=120), plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4))
    shade(ax, st, t[-1])
    ax.plot(t, d["tensile"], "r-", label="tensile")
    ax.plot(t, d["shear"], "b-", label="shear")
    ax.plot(t, d["tensile"] + d["shear"], "k:", label="total")
    ax.set_xlabel("t (s)"), ax.set_ylabel("cumulative cracks"), ax.set_title(title + ": crack counts (Figs. 12, 13)")
    ax.legend(fontsize=8)
    fig.tight_layout(), fig.savefig(os.path.join(out, "cracks.png"), dpi=120), plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4))
    shade(ax, st, t[-1])
    ax.plot(t, d["Pt_kPa"], "m-", label="P_t = rho g H + rho vbar^2")
    ax.axhline(100, color="r", ls="--", label="100 kPa safety limit")
    ax.set_xlabel("t (s)"), ax.set_ylabel("P_t (kPa)"), ax.set_title(title + ": impact pressure on a person (Fig. 15)")
    ax.legend(fontsize=8)
    fig.tight_layout(), fig.savefig(os.path.join(out, "pt.png"), dpi=120), plt.close(fig)


def snapshot(path, out):
    try:
        import h5py
    except ImportError as e:
        die("%s (apt install python3-h5py)" % e)
    with h5py.File(path, "r") as f:
        for n in ("coordinates", "phase", "velocity"):
            if n not in f:
                die("%s has no /%s dataset" % (path, n))
        X = np.asarray(f["coordinates"][...])
        ph = np.asarray(f["phase"][...])
        v = np.asarray(f["velocity"][...])
        dm = np.asarray(f["damage"][...])[:, 0] if "damage" in f else np.zeros(len(ph))
        t = float(f.attrs.get("time", 0.0))
    sp = np.sqrt((v[:, :2] ** 2).sum(axis=1))
    water = ph == 0
    rock = ~water
    x, y = X[:, 0], X[:, 1]
    span = max(x.max() - x.min(), y.max() - y.min())
    # marker area (points^2) of one particle spacing, but at least 1: below a pixel the light grey rock vanishes (dp 0.2 m)
    s = max(1.0, (6.0 * 72 / span) ** 2 * 0.25 * (span / np.sqrt(len(x))) ** 2 / 1.0)
    fig, axs = plt.subplots(1, 2, figsize=(13, 6.2))
    ax = axs[0]
    d = np.rint(dm).astype(int)
    for code, col, lab in ((0, "0.75", "intact"), (1, "red", "tensile"), (2, "blue", "shear"), (4, "orange", "debris")):
        m = rock & (d == code)
        if m.any():
            ax.scatter(x[m], y[m], s=s, c=col, marker="s", linewidths=0, label=lab)
    ax.scatter(x[water], y[water], s=s, c="#7fc8ff", marker="s", linewidths=0, label="water")
    ax.set_title("damage, t = %.3f s" % t), ax.set_aspect("equal"), ax.legend(loc="lower left", fontsize=8, markerscale=4)
    ax = axs[1]
    ax.scatter(x[rock], y[rock], s=s, c="0.85", marker="s", linewidths=0)
    sc = ax.scatter(x[water], y[water], s=s, c=sp[water], cmap="jet", marker="s", linewidths=0, vmin=0)
    fig.colorbar(sc, ax=ax, label="water speed (m/s)", shrink=0.8)
    ax.set_title("water speed, t = %.3f s" % t), ax.set_aspect("equal")
    fig.tight_layout()
    name = os.path.join(out, "snapshot_%06.3f.png" % t)
    fig.savefig(name, dpi=110), plt.close(fig)
    return name


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv", help="P_monitor.csv written by ex13_tunnel")
    p.add_argument("--summary", help="P_summary.md (stage times for the shading)")
    p.add_argument("--h5", nargs="*", default=[], help="HDF5 snapshots to draw (damage and water speed)")
    p.add_argument("--h5dir", help="draw every *.h5 snapshot in this folder as well")
    p.add_argument("--title", default="karst tunnel")
    p.add_argument("-o", "--outdir", default=".", help="folder for the PNGs (default .)")
    a = p.parse_args(argv)
    os.makedirs(a.outdir, exist_ok=True)
    d = read_csv(a.csv)
    curves(d, read_stages(a.summary), a.outdir, a.title)
    made = ["velocity.png", "level.png", "cracks.png", "pt.png"]
    files = list(a.h5)
    if a.h5dir:
        import glob
        files += sorted(glob.glob(os.path.join(a.h5dir, "*.h5")))
    for h in files:
        made.append(os.path.basename(snapshot(h, a.outdir)))
    print("tunnel_plots.py: wrote %s in %s" % (", ".join(made), a.outdir))


if __name__ == "__main__":
    main()
