#!/usr/bin/env python3
"""Hydraulic-fracturing studies with tutorial ex10_hydrofrac (the paper's double-flawed sample, docs/physics.md §8.1).

Subcommands:
  pressures    run ex10 at the flaw pressures P = 0, 4, 8 MPa (--pressures) at one resolution (--dp, --h-over-dp)
               and write to --outdir (default hydrofrac/):
                 hydrofrac.csv, hydrofrac.md   P, UCS, apparent E, cracks, flaw pressure at the peak, wall time,
                                               checks; the UCS drop from the lowest to the highest P against the
                                               paper's 6.5 MPa (docs/validation.md: within 20 %)
                 stress_strain.png             the stress-strain curves of all pressures
                 cracks_P<p>.png, cracks.png   final crack pattern of each run and all side by side: intact rock
                                               grey (platens darker), tensile cracks red, shear cracks blue, water
                 P<p>/                         each run: output.log, stress_strain.csv, cracks.csv, out/*.h5
  sensitivity  run ex10 at P = 4 MPa (--pressure) for every dp in --dp-list x h/dp in --h-list (the paper's
               Figs. 7-8) and write hydrofrac_sensitivity.{csv,md,png} to --outdir (default accuracy/): UCS,
               apparent E, their errors against the paper (|UCS - 17.6 MPa|/17.6 MPa, |E - 6.12 GPa|/6.12 GPa),
               the spread against the finest dp at the same h/dp, particles, steps and wall time per run.
  plot RUNDIR  only the PNGs of one finished run folder (stress_strain.csv and out/hydrofrac_*.h5 as written
               by 'pressures', or by ex10 -hf_csv RUNDIR/stress_strain.csv -rift_output_dir RUNDIR/out).

Runs are one at a time (one MPI rank each unless --mpiexec-np); wall times are those ex10 prints for its solve.
While a run goes, its progress line (-rift_monitor_progress, every --progress seconds) is printed here; the rest of
what it prints goes to its output.log.  The study resumes: a run whose last attempt ended well with the same command
(its mark run_done.txt holds the command) is not run again but read back from its output.log (--force reruns it),
and the tables are written to a temporary name and renamed, so Ctrl-C never leaves a half-written table.
Extra ex10 options go in --args, with an equals sign (they start with -): --args="-rift_hydrofrac_hold_pressure".

Examples:
  hydrofrac_study.py pressures --exe build/tutorials/ex10_hydrofrac --outdir build/hydrofrac --dp 1.6e-3
  hydrofrac_study.py sensitivity --exe build/tutorials/ex10_hydrofrac --outdir build/accuracy
  hydrofrac_study.py plot build/hydrofrac/P4
"""
import argparse
import csv
import glob
import io
import os
import re
import shlex
import shutil
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report  # noqa: E402  (beside this script: the study's report page)
from report import atomic_write  # noqa: E402  (an interrupted study, Ctrl-C, never leaves a half-written table)

PAPER_E = 6.12e9     # apparent modulus (Pa), the paper's §3
PAPER_UCS = 17.6e6   # UCS at P = 4 MPa (Pa)
PAPER_DROP = 6.5e6   # UCS(0) - UCS(8 MPa) (Pa)

RESULT_RE = re.compile(r"^RESULT P=(\S+) E=(\S+) ucs=(\S+) tensile=(\d+) shear=(\d+) rock=(\d+) water=(\d+) "
                       r"steps=(\d+) t=(\S+) wall=(\S+)(.*)$", re.M)
PW_RE = re.compile(r"^mean water pressure: (\S+) MPa at the start, (\S+) MPa at the peak", re.M)


def die(msg, code=1):
    sys.stderr.write("hydrofrac_study.py: error: %s\n" % msg)
    sys.exit(code)


def float_list(text):
    try:
        vals = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError("expected comma-separated numbers, got '%s'" % text)
    if not vals:
        raise argparse.ArgumentTypeError("empty list")
    return vals


def pyplot():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        return plt
    except ImportError as e:
        die("%s: the PNGs need matplotlib (Debian: apt install python3-matplotlib, then run with /usr/bin/python3 if "
            "another python3 comes first in PATH), or give --no-plot" % e, 2)


# ---- running ex10 ----------------------------------------------------------------------------------
def find_exe(a):
    if a.exe:
        path = os.path.abspath(a.exe)
    else:
        path = None
        for sub in ("tutorials", ""):
            p = os.path.abspath(os.path.join(a.bindir, sub, "ex10_hydrofrac"))
            if os.path.isfile(p):
                path = p
                break
        if path is None:
            die("cannot find ex10_hydrofrac under %s (tutorials/): build it (cmake --build <build> --target "
                "ex10_hydrofrac) or give --exe PATH" % a.bindir)
    if not (os.path.isfile(path) and os.access(path, os.X_OK)):
        die("--exe %s is not an executable file" % path)
    return path


def run_ex10(a, exe, opts, rundir, label):
    """Runs ex10 with opts in rundir; returns the parsed RESULT line as a dict."""
    os.makedirs(rundir, exist_ok=True)
    if a.progress > 0:
        opts = opts + ["-rift_monitor_progress", "%g" % a.progress, "-rift_monitor_progress_label", os.path.basename(rundir)]
    cmd = [exe] + opts + shlex.split(a.args)
    env = dict(os.environ)
    if a.mpiexec_np > 1:
        launcher = shutil.which(a.mpiexec)
        if not launcher:
            die("MPI launcher '%s' not found: give --mpiexec" % a.mpiexec)
        cmd = [launcher, "-n", str(a.mpiexec_np)] + cmd
        env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
            env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    pretty = " ".join(shlex.quote(c) for c in cmd)
    logpath, done = os.path.join(rundir, "output.log"), os.path.join(rundir, "run_done.txt")
    t0 = time.time()
    if not a.force and os.path.isfile(done) and open(done).read().strip() == pretty and os.path.isfile(logpath):
        out, rc = open(logpath).read(), 0  # complete with the same command: read back, not run again
        print("%s: complete (same command, %s): read back; --force reruns it" % (label, done), flush=True)
    else:
        if os.path.exists(done):
            os.remove(done)
        if os.path.isdir(os.path.join(rundir, "out")):
            shutil.rmtree(os.path.join(rundir, "out"))  # no stale snapshots of an earlier run
        print("%s ..." % label, flush=True)
        lines, expired = [], []
        try:
            proc = subprocess.Popen(cmd, cwd=rundir, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        except OSError as e:
            die("cannot run %s: %s" % (pretty, e))
        timer = None
        if a.timeout > 0:  # the run is stopped after --timeout seconds
            timer = threading.Timer(a.timeout, lambda: (expired.append(1), proc.kill()))
            timer.start()
        for line in proc.stdout:  # progress lines to the terminal, everything to the log
            lines.append(line)
            if line.startswith("progress"):
                print("  " + line, end="", flush=True)
        rc = proc.wait()
        if timer:
            timer.cancel()
        if expired:
            rc = "timeout after %g s" % a.timeout
        out = "".join(lines)
        atomic_write(logpath, "$ cd %s && %s\n%s" % (rundir, pretty, out))
    m = RESULT_RE.findall(out)
    if rc != 0 or not m:
        keep = [ln for ln in out.rstrip().splitlines() if "Configure options" not in ln]
        tail = "\n".join("    " + ln[:300] for ln in keep[-25:])
        print("%s: failed" % label, flush=True)
        msg = "%s failed (exit %s, %.1f s):\n  %s\nlast lines of %s:\n%s" % (label, rc, time.time() - t0, pretty, logpath, tail)
        # above the breakdown pressure the pressurisation alone cracks the sample and cannot come to rest (docs/flaws.md)
        breakdown = "Failure was on in the pre-stage" in out
        if not a.keep_going:
            die(msg)
        sys.stderr.write("hydrofrac_study.py: warning: %s\n(--keep-going: the run is tabulated as %s)\n" % (msg, "BREAKDOWN" if breakdown else "ERROR"))
        nan = float("nan")
        return dict(P_MPa=nan, ucs_MPa=nan, E_GPa=nan, tensile=0, shear=0, rock=0, water=0, steps=0, t_end_s=nan, wall_s=time.time() - t0,
                    pw_peak_MPa=nan, checks="BREAKDOWN" if breakdown else "ERROR", fails=[msg], dp_mm=nan, h_over_dp=nan, c_MPa=nan, Rt_MPa=nan, Emat_GPa=nan)
    P, E, ucs, nt, ns, nr, nw, steps, t, wall, rest = m[-1]
    extra = dict(kv.split("=", 1) for kv in rest.split() if "=" in kv)
    pw = PW_RE.findall(out)
    fails = [ln.strip() for ln in out.splitlines() if ln.rstrip().endswith("FAIL")]
    row = dict(P_MPa=float(P) / 1e6, ucs_MPa=float(ucs) / 1e6, E_GPa=float(E) / 1e9, tensile=int(nt), shear=int(ns),
               rock=int(nr), water=int(nw), steps=int(steps), t_end_s=float(t), wall_s=float(wall),
               pw_peak_MPa=float(pw[-1][1]) if pw else float("nan"), checks="FAIL" if fails else "PASS", fails=fails,
               dp_mm=1e3 * float(extra.get("dp", "nan")), h_over_dp=float(extra.get("hdp", "nan")),
               c_MPa=float(extra.get("c", "nan")) / 1e6, Rt_MPa=float(extra.get("Rt", "nan")) / 1e6,
               Emat_GPa=float(extra.get("Emat", "nan")) / 1e9)
    atomic_write(done, pretty + "\n")  # the mark of a complete run: its command
    print("%s: UCS %.3f MPa, E %.3f GPa, %d + %d cracks, %.1f s%s" % (label, row["ucs_MPa"], row["E_GPa"], row["tensile"], row["shear"],
                                                               row["wall_s"], "" if not fails else " (a check FAILed)"), flush=True)
    for f in fails:
        sys.stderr.write("hydrofrac_study.py: note: %s: %s\n" % (label, f))
    return row


def study_report(a, out, md, images, title, rundirs, name="report", rows=()):
    """<name>.html beside the tables: the study's Markdown table, every run's checks (prefixed by its run; a run that
    ended without a result is a FAIL of its own) and the pictures, one self-contained page (share/rift/report.py)"""
    failed = ["%s: the run ended without a result (%s): FAIL" % (os.path.basename(r["dir"]), r["checks"]) for r in rows
              if r.get("checks") in ("ERROR", "BREAKDOWN")]
    report.write_study(md, [(os.path.basename(d), os.path.join(d, "output.log")) for d in rundirs], images, title,
                       os.path.join(out, name + ".html"), failed)


def write_csv(path, rows, cols):
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(cols)
    for r in rows:
        w.writerow([("%.6g" % r[c]) if isinstance(r[c], float) else r[c] for c in cols])
    atomic_write(path, buf.getvalue())


# ---- plots -----------------------------------------------------------------------------------------
def read_curve(path):
    import numpy as np
    with open(path) as fp:
        lines = [ln for ln in fp if ln.strip() and not ln.startswith("#")]
    d = np.array([[float(v) for v in ln.split(",")] for ln in lines[1:]])
    return d[:, 1], d[:, 2]  # strain, stress (Pa)


def plot_stress_strain(plt, curves, path, title):
    """curves: list of (label, csv path)"""
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    emax = 0
    for label, p in curves:
        eps, sig = read_curve(p)
        ax.plot(1e3 * eps, sig / 1e6, lw=1.4, label=label)
        emax = max(emax, eps.max())
    e = [0, 0.8 * PAPER_UCS / PAPER_E]
    ax.plot([1e3 * v for v in e], [PAPER_E * v / 1e6 for v in e], "k:", lw=1, label="paper E = 6.12 GPa")
    ax.axhline(PAPER_UCS / 1e6, color="k", ls="--", lw=0.8, label="paper UCS at 4 MPa = 17.6 MPa")
    ax.set_xlabel("platen strain (1e-3)")
    ax.set_ylabel("axial stress (MPa)")
    ax.set_xlim(0, 1e3 * emax * 1.02)
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    ax.legend(frameon=False, fontsize=8)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def last_h5(outdir):
    files = sorted(glob.glob(os.path.join(outdir, "hydrofrac_[0-9]*.h5")))
    return files[-1] if files else None


def draw_cracks(ax, h5path, title):
    """intact sample grey, platens dark grey, tensile red, shear blue, water blue-green"""
    import numpy as np
    try:
        import h5py
    except ImportError as e:
        die("%s: the crack map needs h5py (Debian: apt install python3-h5py)" % e, 2)
    with h5py.File(h5path, "r") as f:
        X = np.asarray(f["coordinates"][...], dtype=float)
        ph = np.asarray(f["phase"][...])
        dmg = np.asarray(f["damage"][...])[:, 0] if "damage" in f else np.zeros(len(ph))
        grp = np.asarray(f["body"][...])[:, 1] if "body" in f else np.zeros(len(ph))
        t = float(f.attrs.get("time", float("nan")))
    water = ph == 0
    rock = ~water
    mode = np.rint(dmg).astype(int)
    cls = [("intact rock", rock & (mode == 0) & (grp == 0), "#c8c8c8"),
           ("platens", rock & (mode == 0) & (grp > 0), "#707070"),
           ("tensile crack", rock & (mode == 1), "#d62728"),
           ("shear crack", rock & (mode == 2), "#1f4fd6"),
           ("water", water, "#17becf")]
    x, y = 1e3 * X[:, 0], 1e3 * X[:, 1]
    lo_x, hi_x, lo_y, hi_y = x[rock].min(), x[rock].max(), y[rock].min(), y[rock].max()
    pad = 2.0
    ax.set_aspect("equal")
    ax.set_xlim(lo_x - pad, hi_x + pad)
    ax.set_ylim(lo_y - pad, hi_y + pad)
    fig = ax.figure
    fig.canvas.draw()
    bb = ax.get_window_extent()
    n = max(rock.sum(), 1)
    dp = np.sqrt((hi_x - lo_x) * (hi_y - lo_y) / n)
    ppu = min(bb.width / (hi_x - lo_x + 2 * pad), bb.height / (hi_y - lo_y + 2 * pad)) * 72.0 / fig.dpi
    s = float(np.clip((1.0 * dp * ppu) ** 2, 0.05, 200))
    for z, (label, m, col) in enumerate(cls):
        if m.any():  # cracks and water drawn over the rock
            ax.scatter(x[m], y[m], s=s, c=col, marker="s", linewidths=0, rasterized=True, zorder=1 + z)
    counts = "tensile %d, shear %d" % ((rock & (mode == 1)).sum(), (rock & (mode == 2)).sum())
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title("%s\n%s  (t = %.3g ms)" % (title, counts, 1e3 * t), fontsize=9)
    return [(label, col) for label, m, col in cls]


def plot_cracks(plt, runs, path):
    """runs: list of (title, h5 path); one panel each"""
    n = len(runs)
    fig, axs = plt.subplots(1, n, figsize=(3.6 * n + 0.4, 6.6), squeeze=False)
    from matplotlib.patches import Patch
    for ax, (title, h5) in zip(axs[0], runs):
        legend = draw_cracks(ax, h5, title)
    fig.legend(handles=[Patch(color=col, label=label) for label, col in legend], loc="lower center",
               ncol=5 if n > 1 else 3, frameon=False, fontsize=8)
    fig.tight_layout(rect=(0, 0.07 if n == 1 else 0.05, 1, 1))
    fig.savefig(path, dpi=130)
    plt.close(fig)


def plot_run(plt, rundir, title):
    ss = os.path.join(rundir, "stress_strain.csv")
    h5 = last_h5(os.path.join(rundir, "out"))
    made = []
    if os.path.isfile(ss):
        plot_stress_strain(plt, [(title, ss)], os.path.join(rundir, "stress_strain.png"), title)
        made.append(os.path.join(rundir, "stress_strain.png"))
    if h5:
        plot_cracks(plt, [(title, h5)], os.path.join(rundir, "cracks.png"))
        made.append(os.path.join(rundir, "cracks.png"))
    return made


# ---- subcommands -----------------------------------------------------------------------------------
def resolution_opts(a):
    o = []
    if a.dp:
        o += ["-rift_dp", "%.10g" % a.dp]
    if a.h_over_dp:
        o += ["-rift_h_over_dp", "%.10g" % a.h_over_dp]
    return o


def cmd_pressures(a):
    exe = find_exe(a)
    out = os.path.abspath(a.outdir)
    os.makedirs(out, exist_ok=True)
    rows = []
    for k, p in enumerate(a.pressures):
        tag = "P%g" % p
        rd = os.path.join(out, tag)
        case = os.path.join(os.path.dirname(os.path.abspath(__file__)), "cases", "hydrofrac_P%gMPa.opts" % p)
        # the paper's pressures are case files (share/rift/cases), the run a user makes by hand; others by option
        popts = ["-options_file", case] if os.path.isfile(case) else ["-rift_hydrofrac_pressure", "%.10g" % (p * 1e6)]
        opts = popts + resolution_opts(a) + \
               ["-hf_csv", os.path.join(rd, "stress_strain.csv"), "-hf_cracks_csv", os.path.join(rd, "cracks.csv"),
                "-rift_output_dir", os.path.join(rd, "out")]
        r = run_ex10(a, exe, opts, rd, "[%d/%d] P = %g MPa" % (k + 1, len(a.pressures), p))
        r["dir"], r["P_MPa"] = rd, p
        rows.append(r)
    cols = ["P_MPa", "ucs_MPa", "E_GPa", "tensile", "shear", "pw_peak_MPa", "rock", "water", "steps", "wall_s", "checks",
            "dp_mm", "h_over_dp", "c_MPa", "Rt_MPa", "Emat_GPa"]
    write_csv(os.path.join(out, "hydrofrac.csv"), rows, cols)
    r0 = next((r for r in rows if r["checks"] not in ("ERROR", "BREAKDOWN")), rows[0])
    lines = ["Hydraulic fracturing, ex10 at dp = %.3g mm, h/dp = %.4g; material c = %.4g MPa, R_t = %.4g MPa, E = %.4g GPa "
             "(%d rock + %d water particles, 1 run at a time%s)." % (r0["dp_mm"], r0["h_over_dp"], r0["c_MPa"], r0["Rt_MPa"],
                                                                     r0["Emat_GPa"], r0["rock"], r0["water"],
                                                                     ", %d ranks" % a.mpiexec_np if a.mpiexec_np > 1 else ", 1 rank"),
             "",
             "| flaw pressure (MPa) | UCS (MPa) | apparent E (GPa) | tensile / shear cracks | mean flaw pressure at the peak (MPa) | steps | wall (s) | checks |",
             "|---:|---:|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        lines.append("| %g | %.2f | %.2f | %d / %d | %.2f | %d | %.1f | %s |" % (r["P_MPa"], r["ucs_MPa"], r["E_GPa"], r["tensile"], r["shear"],
                                                                            r["pw_peak_MPa"], r["steps"], r["wall_s"], r["checks"]))
    lines.append("")
    ref = [r for r in rows if abs(r["P_MPa"] - 4) < 1e-9]
    if ref:
        lines.append("At P = 4 MPa: UCS error %+.1f %% against the paper's 17.6 MPa, E error %+.1f %% against 6.12 GPa (docs/validation.md aim: 2 %%)."
                     % (100 * (ref[0]["ucs_MPa"] / 17.6 - 1), 100 * (ref[0]["E_GPa"] / 6.12 - 1)))
    if len(rows) >= 2:
        lo, hi = min(rows, key=lambda r: r["P_MPa"]), max(rows, key=lambda r: r["P_MPa"])
        drop = lo["ucs_MPa"] - hi["ucs_MPa"]
        line = "UCS drop from P = %g to %g MPa: %.2f MPa" % (lo["P_MPa"], hi["P_MPa"], drop)
        if abs(lo["P_MPa"]) < 1e-9 and abs(hi["P_MPa"] - 8) < 1e-9:
            line += " (paper 6.5 MPa, error %+.0f %%; docs/validation.md aim: within 20 %%: %s)" % (
                100 * (drop / 6.5 - 1), "met" if abs(drop / 6.5 - 1) <= 0.2 else "not met")
        lines.append(line + ".")
    atomic_write(os.path.join(out, "hydrofrac.md"), "\n".join(lines) + "\n")
    print("wrote %s\nwrote %s" % (os.path.join(out, "hydrofrac.csv"), os.path.join(out, "hydrofrac.md")))
    if a.no_plot:
        study_report(a, out, os.path.join(out, "hydrofrac.md"), [], "Rift flawed sample: the flaw-pressure study", [r["dir"] for r in rows], rows=rows)
        return 0
    plt = pyplot()
    curves = [("P = %g MPa: UCS %.2f MPa" % (r["P_MPa"], r["ucs_MPa"]), os.path.join(r["dir"], "stress_strain.csv")) for r in rows
              if os.path.isfile(os.path.join(r["dir"], "stress_strain.csv")) and r["checks"] not in ("ERROR", "BREAKDOWN")]
    plot_stress_strain(plt, curves, os.path.join(out, "stress_strain.png"),
                       "ex10 hydrofrac, dp %.3g mm, c %.3g MPa, R_t %.3g MPa, E %.3g GPa" % (r0["dp_mm"], r0["c_MPa"], r0["Rt_MPa"], r0["Emat_GPa"]))
    panels = []
    for r in rows:
        if r["checks"] in ("ERROR", "BREAKDOWN"):
            continue
        h5 = last_h5(os.path.join(r["dir"], "out"))
        if not h5:
            sys.stderr.write("hydrofrac_study.py: warning: no HDF5 output in %s/out: no crack map\n" % r["dir"])
            continue
        title = "P = %g MPa, UCS %.2f MPa" % (r["P_MPa"], r["ucs_MPa"])
        plot_cracks(plt, [(title, h5)], os.path.join(out, "cracks_P%g.png" % r["P_MPa"]))
        panels.append((title, h5))
    if panels:
        plot_cracks(plt, panels, os.path.join(out, "cracks.png"))
    print("wrote %s/stress_strain.png, cracks.png and cracks_P<p>.png" % out)
    study_report(a, out, os.path.join(out, "hydrofrac.md"), [os.path.join(out, "stress_strain.png"), os.path.join(out, "cracks.png")],
                 "Rift flawed sample: the flaw-pressure study", [r["dir"] for r in rows], rows=rows)
    return 0


def cmd_sensitivity(a):
    exe = find_exe(a)
    out = os.path.abspath(a.outdir)
    os.makedirs(out, exist_ok=True)
    plan = [(dp, hf) for dp in a.dp_list for hf in a.h_list]
    rows = []
    cols = ["dp_mm", "h_over_dp", "h_mm", "particles", "steps", "wall_s", "ucs_MPa", "E_GPa", "error_ucs", "error_E",
            "spread_ucs_vs_finest_dp", "spread_E_vs_finest_dp", "tensile", "shear", "checks", "c_MPa", "Rt_MPa", "Emat_GPa"]
    csvpath = os.path.join(out, "hydrofrac_sensitivity.csv")
    for k, (dp, hf) in enumerate(plan):
        rd = os.path.join(out, "runs", "hydrofrac_dp%g_h%g" % (dp, hf))
        opts = ["-rift_hydrofrac_pressure", "%.10g" % (a.pressure * 1e6), "-rift_dp", "%.10g" % (dp * 1e-3),
                "-rift_h_over_dp", "%.10g" % hf, "-hf_csv", "stress_strain.csv", "-hf_cracks_csv", "cracks.csv"]
        r = run_ex10(a, exe, opts, rd, "[%d/%d] dp = %g mm, h/dp = %g" % (k + 1, len(plan), dp, hf))
        r.update(h_mm=dp * hf, particles=r["rock"] + r["water"], error_ucs=abs(r["ucs_MPa"] * 1e6 / PAPER_UCS - 1),
                 error_E=abs(r["E_GPa"] * 1e9 / PAPER_E - 1), spread_ucs_vs_finest_dp=float("nan"),
                 spread_E_vs_finest_dp=float("nan"), dir=rd)
        r["dp_mm"], r["h_over_dp"] = dp, hf
        rows.append(r)
        write_csv(csvpath, rows, cols)  # the finished runs survive a later failure
    dpmin = min(a.dp_list)
    for r in rows:
        f = [q for q in rows if q["dp_mm"] == dpmin and q["h_over_dp"] == r["h_over_dp"]]
        if f:
            r["spread_ucs_vs_finest_dp"] = r["ucs_MPa"] / f[0]["ucs_MPa"] - 1
            r["spread_E_vs_finest_dp"] = r["E_GPa"] / f[0]["E_GPa"] - 1
    write_csv(csvpath, rows, cols)
    r0 = next((r for r in rows if r["checks"] not in ("ERROR", "BREAKDOWN")), rows[0])
    lines = ["| dp (mm) | h/dp | h (mm) | particles | steps | wall (s) | UCS (MPa) | UCS error | E (GPa) | E error | UCS vs finest dp | E vs finest dp | cracks t/s |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append("| %g | %g | %.3g | %d | %d | %.1f | %.2f | %.1f %% | %.2f | %.1f %% | %+.1f %% | %+.1f %% | %d / %d |" % (
            r["dp_mm"], r["h_over_dp"], r["h_mm"], r["particles"], r["steps"], r["wall_s"], r["ucs_MPa"], 100 * r["error_ucs"],
            r["E_GPa"], 100 * r["error_E"], 100 * r["spread_ucs_vs_finest_dp"], 100 * r["spread_E_vs_finest_dp"], r["tensile"], r["shear"]))
    lines += ["",
              "ex10 at flaw pressure P = %g MPa, material c = %.4g MPa, R_t = %.4g MPa, E = %.4g GPa; one run at a time on 1 %s "
              "(wall = ex10's solve time, measured on a shared 2-core machine: expect +-30 %% between repeats)."
              % (a.pressure, r0["c_MPa"], r0["Rt_MPa"], r0["Emat_GPa"], "rank" if a.mpiexec_np == 1 else "of %d ranks" % a.mpiexec_np),
              "UCS error = |UCS - 17.6 MPa| / 17.6 MPa and E error = |E - 6.12 GPa| / 6.12 GPa (the paper's values at "
              "dp = 0.8 mm, h = 0.7 mm); 'vs finest dp' = relative difference to the run at dp = %g mm with the same h/dp." % dpmin]
    if any(r["checks"] != "PASS" for r in rows):
        lines.append("Runs with a FAILed check: " + ", ".join("dp %g h/dp %g" % (r["dp_mm"], r["h_over_dp"]) for r in rows if r["checks"] != "PASS") + ".")
    mdpath = os.path.join(out, "hydrofrac_sensitivity.md")
    atomic_write(mdpath, "\n".join(lines) + "\n")
    print("wrote %s\nwrote %s" % (csvpath, mdpath))
    rundirs = [os.path.join(out, "runs", "hydrofrac_dp%g_h%g" % (dp, hf)) for dp, hf in plan]
    if a.no_plot:
        study_report(a, out, mdpath, [], "Rift flawed sample: resolution sensitivity", rundirs, "hydrofrac_sensitivity_report")
        return 0
    plt = pyplot()
    fig, axs = plt.subplots(1, 3, figsize=(14, 4.3))
    for hf in a.h_list:
        pts = sorted((r["dp_mm"], r["ucs_MPa"], r["E_GPa"], r["wall_s"], r["error_ucs"]) for r in rows if r["h_over_dp"] == hf)
        lab = "h/dp %g" % hf
        axs[0].plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=lab)
        axs[1].plot([p[0] for p in pts], [p[2] for p in pts], "o-", label=lab)
        line, = axs[2].loglog([p[3] for p in pts], [max(p[4], 1e-4) for p in pts], "o-", label=lab)
        for p in pts:
            axs[2].annotate("%g" % p[0], (p[3], max(p[4], 1e-4)), textcoords="offset points", xytext=(4, 4), fontsize=7, color=line.get_color())
    axs[0].axhline(PAPER_UCS / 1e6, color="k", ls="--", lw=0.8, label="paper 17.6 MPa")
    axs[1].axhline(PAPER_E / 1e9, color="k", ls="--", lw=0.8, label="paper 6.12 GPa")
    axs[0].set(xlabel="dp (mm)", ylabel="UCS (MPa)", title="UCS at P = %g MPa" % a.pressure)
    axs[1].set(xlabel="dp (mm)", ylabel="apparent E (GPa)", title="apparent modulus")
    axs[2].set(xlabel="wall time of the solve (s)", ylabel="|UCS - 17.6 MPa| / 17.6 MPa", title="UCS error against cost (labels: dp mm)")
    for ax in axs:
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(frameon=False, fontsize=8)
    axs[0].invert_xaxis()
    axs[1].invert_xaxis()
    fig.tight_layout()
    png = os.path.join(out, "hydrofrac_sensitivity.png")
    fig.savefig(png, dpi=120)
    plt.close(fig)
    print("wrote %s" % png)
    study_report(a, out, mdpath, [png], "Rift flawed sample: resolution sensitivity", rundirs, "hydrofrac_sensitivity_report")
    return 0


def cmd_plot(a):
    plt = pyplot()
    rd = os.path.abspath(a.rundir)
    if not os.path.isdir(rd):
        die("%s is not a folder" % rd)
    made = plot_run(plt, rd, a.title or os.path.basename(rd))
    if not made:
        die("%s has neither stress_strain.csv nor out/hydrofrac_*.h5" % rd)
    print("wrote " + ", ".join(made))
    return 0


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd")
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--exe", help="ex10_hydrofrac executable (default: <bindir>/tutorials/ex10_hydrofrac)")
    common.add_argument("--bindir", default=".", help="build folder (default: .)")
    common.add_argument("--args", default="", help="extra ex10 options, after the study's own; write --args=\"-opt value ...\" (with '=': they start with -)")
    common.add_argument("--mpiexec-np", type=int, default=1, metavar="NP", help="MPI ranks per run (default 1)")
    common.add_argument("--mpiexec", default=os.environ.get("MPIEXEC", "mpiexec"), help="MPI launcher for NP > 1")
    common.add_argument("--timeout", type=float, default=0, help="seconds allowed per run, 0 = no limit")
    common.add_argument("--no-plot", action="store_true", help="no PNGs (no matplotlib needed)")
    common.add_argument("--keep-going", action="store_true", help="tabulate a failed run as ERROR and go on (default: stop)")
    common.add_argument("--force", action="store_true", help="rerun runs that are complete (by default a run whose last attempt had the same command and ended well is read back)")
    common.add_argument("--progress", type=float, default=30, help="seconds of wall time between a run's progress lines (-rift_monitor_progress; 0: none)")
    pp = sub.add_parser("pressures", parents=[common], help="P = 0, 4, 8 MPa at one resolution")
    pp.add_argument("--outdir", default="hydrofrac")
    pp.add_argument("--pressures", type=float_list, default=[0.0, 4.0, 8.0], help="flaw pressures in MPa (default 0,4,8)")
    pp.add_argument("--dp", type=float, help="particle spacing in m (default: the scene's 0.8e-3)")
    pp.add_argument("--h-over-dp", type=float, help="h/dp (default: the scene's 0.875)")
    ps = sub.add_parser("sensitivity", parents=[common], help="dp x h/dp at P = 4 MPa (the paper's Figs. 7-8)")
    ps.add_argument("--outdir", default="accuracy")
    ps.add_argument("--dp-list", type=float_list, default=[1.0, 0.8, 0.6], help="spacings in mm (default 1.0,0.8,0.6)")
    ps.add_argument("--h-list", type=float_list, default=[0.8125, 0.875, 0.9375, 1.0], help="h/dp values (default 0.8125,0.875,0.9375,1.0)")
    ps.add_argument("--pressure", type=float, default=4.0, help="flaw pressure in MPa (default 4)")
    pl = sub.add_parser("plot", help="PNGs of one run folder")
    pl.add_argument("rundir")
    pl.add_argument("--title")
    a = p.parse_args(argv)
    if a.cmd is None:
        p.print_help()
        return 2
    if a.cmd != "plot" and a.mpiexec_np < 1:
        p.error("--mpiexec-np must be at least 1")
    try:
        return {"pressures": cmd_pressures, "sensitivity": cmd_sensitivity, "plot": cmd_plot}[a.cmd](a)
    except KeyboardInterrupt:  # the running ex10 got the signal too; complete runs keep their mark
        die("interrupted; complete runs are kept and read back when the study is run again", 130)


if __name__ == "__main__":
    sys.exit(main())
