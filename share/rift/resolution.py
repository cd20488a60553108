#!/usr/bin/env python3
"""What resolution do I need?  Reads the stored accuracy-cost table (share/rift/data/accuracy_cost_*.csv, written by
share/rift/accuracy.py: error, particles, steps and wall time of each case at three or more resolutions), fits the
observed convergence error = C r^-p over the resolutions where the error falls, and answers with the cheapest whole
resolution r expected to meet the requested error, with its predicted particles, steps and wall time.  The wall time
is the table's particle-steps (particles ~ r^a, steps ~ r^b, both fitted) over a throughput: the table's own
(its machine and date), or, with --calibrate BINDIR, the throughput of a short run of the case on this machine now.

When the table cannot answer it says why, and exits 2: the error does not fall with resolution over the table (it
converges to a model error, as the dam break's lead over the experiments does, or it does not converge), the
requested error is below what the fit may be extrapolated to (more than --max-extrapolation times the finest
resolution), or the case is not in the table.

Examples:
  resolution.py --case plate --error 5%
  resolution.py --case tank --error 1.05% --calibrate build
  resolution.py --list
"""
import argparse
import csv
import glob
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def load(path):
    rows = [r for r in csv.DictReader(l for l in open(path) if not l.startswith("#"))]
    cases = {}
    for r in rows:
        c = cases.setdefault(r["case"], {"exe": r["exe"], "res_option": r["res_option"], "res_name": r["res_name"], "pts": []})
        c["pts"].append(tuple(float(r[k]) for k in ("resolution", "particles", "steps", "wall_s", "error")))
    for c in cases.values():
        c["pts"].sort()
    return cases


def fit(xs, ys):
    """least squares of log y = log C + s log x: (C, s)"""
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    n, mx, my = len(lx), sum(lx) / len(lx), sum(ly) / len(ly)
    sxx = sum((a - mx) ** 2 for a in lx)
    s = sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sxx
    return math.exp(my - s * mx), s


def fail(msg):
    print("resolution.py: the tables cannot answer: " + msg)
    sys.exit(2)


def calibrate(bindir, case, c):
    """particle-steps/s of the coarsest tabulated run of the case, measured now (its RESULT line)"""
    exe = os.path.abspath(os.path.join(bindir, "tutorials", c["exe"]))
    if not os.access(exe, os.X_OK):
        sys.exit("resolution.py: --calibrate: no executable %s (build the tutorials first)" % exe)
    r0 = int(c["pts"][0][0])
    out = subprocess.run([exe, c["res_option"], str(r0)] + (["-ts_max_time", "6"] if case == "tank" else []),
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd="/tmp").stdout
    m = re.search(r"RESULT .*particles=(\d+) steps=(\d+) wall=([0-9.e+-]+)", out)
    if not m:
        sys.exit("resolution.py: --calibrate: %s printed no RESULT line:\n%s" % (exe, out[-2000:]))
    n, s, w = int(m.group(1)), int(m.group(2)), float(m.group(3))
    return n * s / w, "measured now: %s %s %d, %d particle-steps in %.2f s" % (c["exe"], c["res_option"], r0, n * s, w)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--case", help="the case (see --list)")
    p.add_argument("--error", help="the error wanted, e.g. 5%% or 0.05")
    p.add_argument("--table", default=None, help="the accuracy-cost table (default: the newest share/rift/data/accuracy_cost_*.csv)")
    p.add_argument("--calibrate", metavar="BINDIR", help="time a short run of the case from this build folder, for the wall-time prediction")
    p.add_argument("--max-extrapolation", type=float, default=4.0, help="refuse resolutions beyond this factor of the finest tabulated one (4)")
    p.add_argument("--list", action="store_true", help="list the cases and their tables")
    a = p.parse_args()
    tables = sorted(glob.glob(os.path.join(HERE, "data", "accuracy_cost_*.csv")))
    table = a.table or (tables[-1] if tables else None)
    if not table or not os.path.isfile(table):
        sys.exit("resolution.py: no accuracy-cost table (%s): run share/rift/accuracy.py and store its accuracy.csv there" % (table or os.path.join(HERE, "data")))
    cases = load(table)
    if a.list:
        for k, c in cases.items():
            print("%-12s %s: %s" % (k, c["res_name"], ", ".join("%g (error %.4g)" % (x[0], x[4]) for x in c["pts"])))
        return
    if not a.case or not a.error:
        p.error("give --case and --error (or --list)")
    if a.case not in cases:
        fail("no case '%s' in %s (cases: %s)" % (a.case, table, ", ".join(cases)))
    try:
        target = float(a.error[:-1]) / 100 if a.error.endswith("%") else float(a.error)
    except ValueError:
        sys.exit("resolution.py: --error %s: give a number, e.g. 5%% or 0.05" % a.error)
    if not target > 0:
        sys.exit("resolution.py: --error %s: the error wanted must be positive" % a.error)
    c = cases[a.case]
    pts, rn = c["pts"], c["res_name"]
    if len(pts) < 3:
        fail("case %s has %d resolutions in the table; a convergence fit needs three" % (a.case, len(pts)))
    r, N, S, W, E = zip(*pts)
    # the points where the error keeps falling, from the finest back
    k = len(pts) - 1
    while k > 0 and E[k - 1] > E[k]:
        k -= 1
    if len(pts) - k < 2:
        fail("the error of case %s does not fall with resolution (%s): it has converged to a model error or does not converge, so no resolution is expected to bring it to %g" % (a.case, ", ".join("%s %g: %.4g" % (rn, x, e) for x, e in zip(r, E)), target))
    fr = list(zip(r, E))[k:]
    C, s = fit([x for x, _ in fr], [e for _, e in fr])
    order = -s
    # the cheapest whole resolution expected to meet the target: the fit's (interpolated within the table or
    # extrapolated beyond it), or a tabulated one whose measured error meets it, whichever is smaller
    if order <= 0:
        fail("the fitted order of case %s is %.2f: the error does not fall" % (a.case, order))
    fitted = max(1, math.ceil((C / target) ** (1 / order) - 1e-9))
    tab = [x for x, e in zip(r, E) if e <= target and x >= r[k]]
    if tab and tab[0] <= fitted:
        need, how = int(tab[0]), "tabulated"
    else:
        need, how = fitted, "fitted, within the table" if fitted <= r[-1] else "fitted, extrapolated beyond %s %g" % (rn, r[-1])
        if need > a.max_extrapolation * r[-1]:
            fail("case %s would need %s = %d for %g (order %.2f), more than %g times the finest tabulated %s %g: too far to extrapolate" % (a.case, rn, need, target, order, a.max_extrapolation, rn, r[-1]))
    cn, sn = fit(r, N), fit(r, S)
    particles, steps = cn[0] * need ** cn[1], sn[0] * need ** sn[1]
    psps_table = fit(r, [n * s_ / w for n, s_, w in zip(N, S, W)])
    if a.calibrate:  # the throughput measured now at the coarsest resolution, scaled as the table's falls with resolution
        meas, src = calibrate(a.calibrate, a.case, c)
        psps = meas * (need / r[0]) ** psps_table[1]
        src += "; scaled to %s %d as in the table" % (rn, need)
    else:
        psps, src = psps_table[0] * need ** psps_table[1], "the table's throughput at that resolution (%s)" % os.path.basename(table)
    pred = dict(zip(r, E))[need] if how == "tabulated" else C * need ** s
    print("case %s, error %g: %s = %d (%s; expected error %.4g; observed order %.2f from %s %s)" % (a.case, target, rn, need, how, pred, order, rn, "-".join("%g" % x for x, _ in fr)))
    print("cost: about %.3g particles x %.3g steps = %.3g particle-steps, about %.3g s of wall time at %.3g particle-steps/s (%s)" % (particles, steps, particles * steps, particles * steps / psps, psps, src))
    print("run: %s %s %d" % (c["exe"], c["res_option"], need))


if __name__ == "__main__":
    main()
