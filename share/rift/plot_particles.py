#!/usr/bin/env python3
"""Scatter plot of the particles in one Rift HDF5 output file (dir/basename_NNNNN.h5), coloured by a field.

The file holds /coordinates (N x 3) and one dataset per field (N, or N x bs), with root attributes
time, step and dim.  Fields with several components are shown as their magnitude unless
--component is given.  3-D files are projected onto the plane chosen by --axes.

Examples:
  plot_particles.py out/particles_00010.h5 -o p.png
  plot_particles.py out/particles_00010.h5 --field velocity --component 1 --phases 0 -o vy_water.png
"""
import argparse
import os
import sys

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.axes_grid1 import make_axes_locatable
    import h5py
except ImportError as e:
    sys.stderr.write("plot_particles.py: error: %s; it needs numpy, matplotlib and h5py (Debian: apt install "
                     "python3-matplotlib python3-h5py, then run with /usr/bin/python3 if another python3 comes first in PATH)\n" % e)
    sys.exit(2)


def die(msg):
    sys.stderr.write("plot_particles.py: error: %s\n" % msg)
    sys.exit(2)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("file", help="Rift HDF5 output file")
    p.add_argument("--field", help="field to colour by (default: pressure if present, else the first field)")
    p.add_argument("--component", type=int, help="component of a multi-component field (default: magnitude)")
    p.add_argument("--phase-field", default="phase", help="integer field holding the phase (default: phase)")
    p.add_argument("--phases", help="comma-separated phases to draw, e.g. 0,1 (default: all particles)")
    p.add_argument("--axes", choices=["xy", "xz", "yz"], help="projection plane (default xy; xz for 3-D files)")
    p.add_argument("--cmap", default="viridis")
    p.add_argument("--vmin", type=float)
    p.add_argument("--vmax", type=float)
    p.add_argument("--size", type=float, help="marker size in points^2 (default: scaled to the figure and particle spacing)")
    p.add_argument("--figsize", help="figure size in inches W,H (default: 7 wide, height from the data aspect ratio)")
    p.add_argument("--title", help="title (default: file name, time and step)")
    p.add_argument("--dpi", type=int, default=120)
    p.add_argument("-o", "--output", help="output PNG (default: the input name with .png)")
    a = p.parse_args(argv)

    try:
        f = h5py.File(a.file, "r")
    except OSError as e:
        die("cannot open %s as HDF5: %s" % (a.file, e))
    with f:
        if "coordinates" not in f:
            die("%s has no /coordinates dataset; is it a Rift output file?" % a.file)
        X = np.asarray(f["coordinates"][...], dtype=float)
        if X.ndim != 2 or X.shape[1] < 2:
            die("%s: /coordinates has shape %s, expected N x 3" % (a.file, X.shape))
        fields = [k for k in f.keys() if k != "coordinates" and isinstance(f[k], h5py.Dataset)]
        time = float(f.attrs["time"]) if "time" in f.attrs else None
        step = int(f.attrs["step"]) if "step" in f.attrs else None
        dim = int(f.attrs["dim"]) if "dim" in f.attrs else X.shape[1]
        if not fields:
            die("%s has no fields to colour by" % a.file)
        name = a.field if a.field else ("pressure" if "pressure" in fields else fields[0])
        if name not in fields:
            die("%s has no field '%s'; available: %s" % (a.file, name, ", ".join(fields)))
        v = np.asarray(f[name][...])
        phase = None
        if a.phases is not None:
            if a.phase_field not in fields:
                die("--phases given but %s has no phase field '%s'; choose one with --phase-field (fields: %s)" % (a.file, a.phase_field, ", ".join(fields)))
            phase = np.asarray(f[a.phase_field][...])
            if phase.ndim != 1 or not np.issubdtype(phase.dtype, np.integer):
                die("phase field '%s' must be a 1-component integer field" % a.phase_field)
    N = X.shape[0]
    if v.shape[0] != N:
        die("field '%s' has %d rows but there are %d particles" % (name, v.shape[0], N))

    label = name
    if v.ndim == 2 and v.shape[1] == 1:
        v = v[:, 0]
    if v.ndim == 2:
        if a.component is None:
            v = np.linalg.norm(v.astype(float), axis=1)
            label = "|%s|" % name
        else:
            if not 0 <= a.component < v.shape[1]:
                die("--component %d out of range: field '%s' has %d components" % (a.component, name, v.shape[1]))
            v = v[:, a.component]
            label = "%s[%d]" % (name, a.component)
    elif a.component not in (None, 0):
        die("field '%s' has a single component; drop --component" % name)
    v = v.astype(float)

    keep = np.ones(N, dtype=bool)
    if phase is not None:
        try:
            wanted = [int(s) for s in a.phases.split(",") if s.strip() != ""]
        except ValueError:
            die("--phases must be comma-separated integers, e.g. 0,1")
        keep = np.isin(phase, wanted)
    axes = a.axes if a.axes else ("xz" if dim == 3 else "xy")
    ia, ib = "xyz".index(axes[0]), "xyz".index(axes[1])
    xa, xb, v = X[keep, ia], X[keep, ib], v[keep]
    n = xa.size

    if n:
        lo_a, hi_a, lo_b, hi_b = xa.min(), xa.max(), xb.min(), xb.max()
        wa, wb = max(hi_a - lo_a, 1e-12), max(hi_b - lo_b, 1e-12)
        area = wa * wb if (hi_a > lo_a and hi_b > lo_b) else max(wa, wb) ** 2
        h = np.sqrt(area / n)  # typical particle spacing
        pad = max(0.03 * max(wa, wb), 0.6 * h)
    if a.figsize:
        try:
            figsize = tuple(float(s) for s in a.figsize.split(","))
            assert len(figsize) == 2
        except (ValueError, AssertionError):
            die("--figsize must be W,H in inches, e.g. 7,5")
    else:
        aspect = (wb + 2 * pad) / (wa + 2 * pad) if n else 1.0
        figsize = (7.0, float(np.clip(5.7 * aspect + 1.0, 2.5, 9.0)))
    fig, ax = plt.subplots(figsize=figsize)
    ax.set_aspect("equal")
    if n:
        ax.set_xlim(lo_a - pad, hi_a + pad)
        ax.set_ylim(lo_b - pad, hi_b + pad)
    sc = ax.scatter(xa, xb, c=v, s=1.0, cmap=a.cmap, vmin=a.vmin, vmax=a.vmax, marker="o", linewidths=0, rasterized=n > 20000)
    cax = make_axes_locatable(ax).append_axes("right", size="3%", pad=0.1)
    cb = fig.colorbar(sc, cax=cax)
    cb.set_label(label)
    ax.set_xlabel(axes[0])
    ax.set_ylabel(axes[1])
    if a.title is not None:
        ax.set_title(a.title)
    else:
        t = os.path.basename(a.file)
        if time is not None:
            t += "   t = %.6g" % time
        if step is not None:
            t += "   (step %d)" % step
        if phase is not None:
            t += "   phases %s" % a.phases
        ax.set_title(t)
    if not n:
        ax.text(0.5, 0.5, "no particles selected", transform=ax.transAxes, ha="center", va="center")
    fig.tight_layout()
    if a.size is not None:
        size = a.size
    elif n:
        # marker diameter ~ 0.9 particle spacing, in points of the final (equal-aspect) axes box
        fig.canvas.draw()
        bb = ax.get_window_extent()
        pts_per_unit = min(bb.width / (wa + 2 * pad), bb.height / (wb + 2 * pad)) * 72.0 / fig.dpi
        size = float(np.clip((0.9 * h * pts_per_unit) ** 2, 0.05, 400.0))
    else:
        size = 1.0
    sc.set_sizes([size])
    out = a.output if a.output else os.path.splitext(a.file)[0] + ".png"
    try:
        fig.savefig(out, dpi=a.dpi)
    except OSError as e:
        die("cannot write %s: %s" % (out, e.strerror))
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
