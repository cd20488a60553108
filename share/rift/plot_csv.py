#!/usr/bin/env python3
"""Plot columns of a Rift CSV file (e.g. a monitor log) to a PNG, optionally with reference curves.

The first non-comment line is the header; lines starting with '#' and blank lines are ignored.
Columns are selected by header name or by 0-based index.

Examples:
  plot_csv.py energy.csv --x time --y kinetic potential -o energy.png
  plot_csv.py front.csv --x t --y x_front --ref analytic.csv --ref-y x --ref-label "Ritter" \\
      --ref exp.csv --ref-x 0 --ref-y 1 --ref-label "experiment" -o front.png
"""
import argparse
import csv
import os
import sys

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:
    sys.stderr.write("plot_csv.py: error: %s; it needs numpy and matplotlib (Debian: apt install python3-matplotlib, "
                     "then run with /usr/bin/python3 if another python3 comes first in PATH)\n" % e)
    sys.exit(2)


def die(msg):
    sys.stderr.write("plot_csv.py: error: %s\n" % msg)
    sys.exit(2)


def read_csv(path, delimiter):
    """Return (header list, 2-D float array with one column per header entry)."""
    try:
        with open(path, newline="") as fp:
            lines = [ln for ln in fp if ln.strip() and not ln.lstrip().startswith("#")]
    except OSError as e:
        die("cannot read %s: %s" % (path, e.strerror))
    if not lines:
        die("%s has no header line (only comments or empty)" % path)
    rows = list(csv.reader(lines, delimiter=delimiter, skipinitialspace=True))
    header = [h.strip() for h in rows[0]]
    ncol = len(header)
    data = np.full((len(rows) - 1, ncol), np.nan)
    for i, row in enumerate(rows[1:]):
        for j, v in enumerate(row[:ncol]):
            try:
                data[i, j] = float(v)
            except ValueError:
                pass  # non-numeric cell: leave NaN (not plotted)
    return header, data


def column(header, data, spec, path):
    """Column spec by name, or by 0-based index when it is an integer that is not a header name."""
    if spec in header:
        j = header.index(spec)
    else:
        try:
            j = int(spec)
        except ValueError:
            die("%s has no column '%s'; available: %s" % (path, spec, ", ".join(header)))
        if j < 0:
            j += len(header)
        if not 0 <= j < len(header):
            die("column index %s out of range for %s (%d columns: %s)" % (spec, path, len(header), ", ".join(header)))
    return header[j], data[:, j]


def plottable(x, y, logx, logy):
    """Mask of finite points, dropping non-positive values on log axes (they would be clipped to the edge)."""
    ok = np.isfinite(x) & np.isfinite(y)
    if logx:
        ok &= x > 0
    if logy:
        ok &= y > 0
    return ok


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv", help="input CSV file (header line first)")
    p.add_argument("--x", default="0", help="x column (name or 0-based index; default 0)")
    p.add_argument("--y", nargs="+", default=None, help="one or more y columns (default: all columns but x)")
    p.add_argument("--ref", action="append", default=[], help="reference CSV file (repeatable)")
    p.add_argument("--ref-x", action="append", default=[], help="x column of the matching --ref (default: same as --x if present, else 0)")
    p.add_argument("--ref-y", action="append", default=[], help="y column of the matching --ref (default: first --y if present, else 1)")
    p.add_argument("--ref-label", action="append", default=[], help="legend label of the matching --ref (default: file name)")
    p.add_argument("--xlabel")
    p.add_argument("--ylabel")
    p.add_argument("--title")
    p.add_argument("--logx", action="store_true")
    p.add_argument("--logy", action="store_true")
    p.add_argument("--delimiter", default=",", help="field separator (default ',')")
    p.add_argument("--markers", choices=["auto", "yes", "no"], default="auto", help="draw markers on the data curves (auto: if at most 40 points)")
    p.add_argument("--dpi", type=int, default=120)
    p.add_argument("--size", default="7,4.5", help="figure size in inches W,H (default 7,4.5)")
    p.add_argument("-o", "--output", required=True, help="output PNG")
    a = p.parse_args(argv)

    for opt in ("ref_x", "ref_y", "ref_label"):
        if len(getattr(a, opt)) > len(a.ref):
            die("more --%s than --ref options; give each --ref its own --%s after it" % (opt.replace("_", "-"), opt.replace("_", "-")))
    try:
        size = tuple(float(s) for s in a.size.split(","))
        assert len(size) == 2
    except (ValueError, AssertionError):
        die("--size must be W,H in inches, e.g. 7,4.5")

    header, data = read_csv(a.csv, a.delimiter)
    xname, x = column(header, data, a.x, a.csv)
    yspecs = a.y if a.y else [h for h in header if h != xname]
    if not yspecs:
        die("%s has no column to plot besides x ('%s')" % (a.csv, xname))

    fig, ax = plt.subplots(figsize=size)
    ynames = []
    for ys in yspecs:
        yname, y = column(header, data, ys, a.csv)
        ynames.append(yname)
        ok = plottable(x, y, a.logx, a.logy)
        mark = a.markers == "yes" or (a.markers == "auto" and ok.sum() <= 40)
        ax.plot(x[ok], y[ok], marker="o" if mark else None, ms=4, lw=1.5, label=yname)

    styles = ["--", "-.", ":", (0, (5, 1, 1, 1))]
    for k, ref in enumerate(a.ref):
        rh, rd = read_csv(ref, a.delimiter)
        rxs = a.ref_x[k] if k < len(a.ref_x) else (xname if xname in rh else "0")
        rys = a.ref_y[k] if k < len(a.ref_y) else (ynames[0] if ynames[0] in rh else "1")
        _, rx = column(rh, rd, rxs, ref)
        ryname, ry = column(rh, rd, rys, ref)
        label = a.ref_label[k] if k < len(a.ref_label) else "%s (%s)" % (os.path.basename(ref), ryname)
        ok = plottable(rx, ry, a.logx, a.logy)
        ax.plot(rx[ok], ry[ok], ls=styles[k % len(styles)], color="k" if k == 0 else None, lw=1.3, label=label)

    if a.logx:
        ax.set_xscale("log")
    if a.logy:
        ax.set_yscale("log")
    ax.set_xlabel(a.xlabel if a.xlabel is not None else xname)
    if a.ylabel is not None:
        ax.set_ylabel(a.ylabel)
    elif len(ynames) == 1:
        ax.set_ylabel(ynames[0])
    if a.title:
        ax.set_title(a.title)
    ax.grid(True, which="major", alpha=0.4)
    if a.logx or a.logy:
        ax.grid(True, which="minor", alpha=0.15)
    if len(ynames) + len(a.ref) > 1:
        ax.legend(frameon=False)
    fig.tight_layout()
    try:
        fig.savefig(a.output, dpi=a.dpi)
    except OSError as e:
        die("cannot write %s: %s" % (a.output, e.strerror))
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
