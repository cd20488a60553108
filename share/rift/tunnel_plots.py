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
tension red, in shear blue, water light blue) and the water speed (colour; rock faint grey), zoomed on the region where the
water goes and the rock breaks (cave, wall, tunnel; --full: the whole section); crackmap.png, the cracks of the last
snapshot coloured by their time of failure and marked by mode; animation.gif, the snapshots in turn.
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


def read_h5(path):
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
        dm = np.asarray(f["damage"][...]) if "damage" in f else np.zeros((len(ph), 2))
        t = float(f.attrs.get("time", 0.0))
    return {"x": X[:, 0], "y": X[:, 1], "ph": ph, "sp": np.sqrt((v[:, :2] ** 2).sum(axis=1)), "mode": np.rint(dm[:, 0]).astype(int), "tfail": dm[:, 1], "t": t}


def region(snaps):
    """the region of interest: where the water goes and the rock breaks (cave, wall, tunnel), with a margin"""
    xs, ys = [], []
    for d in snaps:
        m = (d["ph"] == 0) | ((d["ph"] != 0) & (d["mode"] > 0))
        xs += [d["x"][m].min(), d["x"][m].max()] if m.any() else []
        ys += [d["y"][m].min(), d["y"][m].max()] if m.any() else []
    if not xs:
        return None
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    pad = max(3.0, 0.15 * max(x1 - x0, y1 - y0))
    d = snaps[0]
    return (max(d["x"].min(), x0 - pad), min(d["x"].max(), x1 + pad), max(d["y"].min(), y0 - pad), min(d["y"].max(), y1 + pad))


def marker_size(d, roi, width_in=6.0):
    """marker area (points^2) of about one particle spacing in the shown region, at least 1 (a pixel)"""
    x0, x1, y0, y1 = roi
    inside = (d["x"] >= x0) & (d["x"] <= x1) & (d["y"] >= y0) & (d["y"] <= y1)
    n = max(1, int(inside.sum()))
    span = max(x1 - x0, y1 - y0)
    dp = np.sqrt((x1 - x0) * (y1 - y0) / n)
    return max(1.0, (width_in * 72 * dp / span) ** 2)


def draw(fig, axs, d, roi, vmax=None):
    """the two panels of a snapshot: damage, and the water speed"""
    x, y, ph = d["x"], d["y"], d["ph"]
    water, rock = ph == 0, ph != 0
    s = marker_size(d, roi)
    ax = axs[0]
    for code, col, lab in ((0, "0.75", "intact"), (1, "red", "tensile"), (2, "blue", "shear"), (4, "orange", "debris")):
        m = rock & (d["mode"] == code)
        if m.any():
            ax.scatter(x[m], y[m], s=s, c=col, marker="s", linewidths=0, label=lab)
    ax.scatter(x[water], y[water], s=s, c="#7fc8ff", marker="s", linewidths=0, label="water")
    ax.set_title("damage, t = %.3f s" % d["t"]), ax.legend(loc="lower left", fontsize=8, markerscale=2)
    ax = axs[1]
    ax.scatter(x[rock], y[rock], s=s, c="0.85", marker="s", linewidths=0)
    sc = ax.scatter(x[water], y[water], s=s, c=d["sp"][water], cmap="jet", marker="s", linewidths=0, vmin=0, vmax=vmax)
    ax.set_title("water speed, t = %.3f s" % d["t"])
    for ax in axs:
        ax.set_xlim(roi[0], roi[1]), ax.set_ylim(roi[2], roi[3]), ax.set_aspect("equal"), ax.set_xlabel("x (m)"), ax.set_ylabel("y (m)")
    return sc


def snapshot(d, roi, out):
    fig, axs = plt.subplots(1, 2, figsize=(13, 6.2))
    sc = draw(fig, axs, d, roi)
    fig.colorbar(sc, ax=axs[1], label="water speed (m/s)", shrink=0.8)
    fig.tight_layout()
    name = os.path.join(out, "snapshot_%06.3f.png" % d["t"])
    fig.savefig(name, dpi=110), plt.close(fig)
    return name


def crackmap(d, roi, out):
    """the crack pattern of the last snapshot: broken particles coloured by the time they failed, marked by mode"""
    x, y, rock = d["x"], d["y"], d["ph"] != 0
    s = marker_size(d, roi)
    fig, ax = plt.subplots(figsize=(7.5, 6.5))
    m = rock & (d["mode"] == 0)
    ax.scatter(x[m], y[m], s=s, c="0.88", marker="s", linewidths=0, label="intact")
    broken = rock & (d["mode"] > 0)
    sc = None
    for code, mk, lab in ((1, "o", "tensile"), (2, "s", "shear"), (4, "D", "debris")):
        m = broken & (d["mode"] == code)
        if m.any():
            sc = ax.scatter(x[m], y[m], s=2.5 * s, c=d["tfail"][m], cmap="viridis", marker=mk, linewidths=0, label=lab,
                            vmin=0, vmax=max(d["t"], 1e-9))
    if sc is not None:
        fig.colorbar(sc, ax=ax, label="time of failure (s)", shrink=0.8)
    ax.set_xlim(roi[0], roi[1]), ax.set_ylim(roi[2], roi[3]), ax.set_aspect("equal")
    ax.set_title("cracks at t = %.3f s: mode (marker) and time of failure (colour)" % d["t"], fontsize=10)
    ax.legend(loc="lower left", fontsize=8, markerscale=2), ax.set_xlabel("x (m)"), ax.set_ylabel("y (m)")
    fig.tight_layout(), fig.savefig(os.path.join(out, "crackmap.png"), dpi=110), plt.close(fig)
    return "crackmap.png"


def animation(snaps, roi, out):
    """damage and water speed through the snapshots, as a GIF (matplotlib with Pillow, Debian python3-pil)"""
    try:
        from matplotlib.animation import FuncAnimation, PillowWriter
    except ImportError:
        return None
    vmax = max(float(d["sp"][d["ph"] == 0].max()) if (d["ph"] == 0).any() else 0 for d in snaps) or None
    fig, axs = plt.subplots(1, 2, figsize=(11, 5.2))

    def frame(k):
        for ax in axs:
            ax.clear()
        draw(fig, axs, snaps[k], roi, vmax)
        fig.tight_layout()

    try:
        FuncAnimation(fig, frame, frames=len(snaps)).save(os.path.join(out, "animation.gif"), writer=PillowWriter(fps=2), dpi=70)
    except Exception as e:  # no Pillow: the PNGs stay
        print("tunnel_plots.py: no animation (%s)" % e)
        plt.close(fig)
        return None
    plt.close(fig)
    return "animation.gif"


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv", help="P_monitor.csv written by ex13_tunnel")
    p.add_argument("--summary", help="P_summary.md (stage times for the shading)")
    p.add_argument("--h5", nargs="*", default=[], help="HDF5 snapshots to draw (damage and water speed)")
    p.add_argument("--h5dir", help="draw every *.h5 snapshot in this folder as well")
    p.add_argument("--title", default="karst tunnel")
    p.add_argument("-o", "--outdir", default=".", help="folder for the PNGs (default .)")
    p.add_argument("--full", action="store_true", help="draw the whole section (default: zoomed on where the water goes and the rock breaks)")
    a = p.parse_args(argv)
    os.makedirs(a.outdir, exist_ok=True)
    d = read_csv(a.csv)
    curves(d, read_stages(a.summary), a.outdir, a.title)
    made = ["velocity.png", "level.png", "cracks.png", "pt.png"]
    files = list(a.h5)
    if a.h5dir:
        import glob
        files += sorted(glob.glob(os.path.join(a.h5dir, "*.h5")))
    snaps = [read_h5(h) for h in files]
    if snaps:
        snaps.sort(key=lambda d: d["t"])
        full = (snaps[0]["x"].min(), snaps[0]["x"].max(), snaps[0]["y"].min(), snaps[0]["y"].max())
        roi = full if a.full else (region(snaps) or full)
        print("tunnel_plots.py: snapshots of x [%.4g, %.4g] m, y [%.4g, %.4g] m of the section's x [%.4g, %.4g], y [%.4g, %.4g]" % (roi + full))
        for d in snaps:
            made.append(os.path.basename(snapshot(d, roi, a.outdir)))
        made.append(crackmap(snaps[-1], roi, a.outdir))
        if len(snaps) > 1:
            g = animation(snaps, roi, a.outdir)
            if g:
                made.append(g)
    print("tunnel_plots.py: wrote %s in %s" % (", ".join(made), a.outdir))


if __name__ == "__main__":
    main()
