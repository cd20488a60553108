#!/usr/bin/env python3
"""Accuracy-versus-cost study of the Rift validation cases.

Runs every case of the CASES table at several resolutions, parses the last line each program
prints,
    RESULT error=<e> particles=<N> steps=<S> wall=<seconds>
and writes to --outdir
    accuracy.csv  case,resolution,particles,steps,wall_s,error,particle_steps_per_s
    accuracy.md   the same as a markdown table (for docs/performance.md), with the error definitions
    accuracy.png  error against wall time, log-log, one line per case, points labelled by resolution
Each run works in its own folder outdir/runs/<case>_<resolution>/ (its CSV files and output.log).

Examples:
  accuracy.py --bindir build --outdir build/accuracy
  accuracy.py --bindir build --cases tank --tank-res 10,15,20 --tank-args "-ts_max_time 1"
  accuracy.py --bindir build --mpiexec-np 2 --cases dambreak --dambreak-res 25,50

Adding a case (rock plate, Brazilian disc, ...) is one entry in CASES below; it gets its own
--<name>-res and --<name>-args options.  The program must take its resolution as one integer
option and print the RESULT line.
"""
import argparse
import csv
import math
import os
import re
import shlex
import shutil
import subprocess
import sys
import time
from collections import namedtuple

Case = namedtuple("Case", "name exe res_option res_name default_res args error")

# ---- the studied cases: one entry each ------------------------------------------------------
CASES = [
    Case(name="tank", exe="ex1_tank", res_option="-rift_tank_nh", res_name="H/dp",
         default_res=(10, 20, 40), args=("-ts_max_time", "6"),
         error="largest error of the band-averaged pressure profile against rho g (H - y), "
               "as a fraction of rho g H (hydrostatic tank, t = 6 s)"),
    Case(name="dambreak", exe="ex2_dambreak", res_option="-rift_dambreak_nx", res_name="a/dp",
         default_res=(20, 40, 80), args=(),
         error="|mean relative lead of the surge front| over the Martin-Moyce and Koshizuka-Oka "
               "experiments (dam break, t = 1.5 s)"),
    Case(name="plate", exe="ex5_plate", res_option="-rift_plate_nh", res_name="H/dp",
         default_res=(6, 10, 14), args=(),
         error="|relative error of the period of the first bending mode| against linear beam "
               "theory, T = 0.2541 s (oscillating cantilever plate, Gray et al. 2001)"),
    Case(name="disc", exe="ex6_disc", res_option="-rift_disc_n", res_name="D/dp",
         default_res=(20, 40, 80), args=(),
         error="largest error of the stress along both diameters at half the failure load, in units "
               "of sigma0 = 2P/(pi D), against elasticity (horizontal: point-load solution; vertical: "
               "Hondros for the platen flats) (Brazilian disc)"),
    Case(name="compression", exe="ex8_compression", res_option="-rift_compression_n", res_name="W/dp",
         default_res=(10, 20, 40), args=(),
         error="|relative error of the apparent modulus| from gauge rows against E/(1 - nu^2) "
               "(uniaxial compression, plane strain)"),
    Case(name="slit", exe="ex12_slit", res_option="-rift_slit_na", res_name="a/dp",
         default_res=(5, 10, 20), args=("-slit_convergence", "0", "-slit_tol_raw", "1", "-slit_csv", "none"),
         error="RMS error of the opening of a pressurised slit against Sneddon's (4p/E') sqrt(a^2 - x^2), "
               "relative to the RMS of the theory (free block of side 10 a, KGD state at t = 10 s)"),
]
# -----------------------------------------------------------------------------------------------

COLUMNS = ["case", "resolution", "particles", "steps", "wall_s", "error", "particle_steps_per_s"]
RESULT_RE = re.compile(r"^RESULT error=(\S+)(?: \w+=\S+)*? particles=(\d+) steps=(\d+) wall=(\S+)\s*$", re.M)
SUBDIRS = ("", "tutorials", "tests", os.path.join("tests", "bench"))


def die(msg, code=1):
    sys.stderr.write("accuracy.py: error: %s\n" % msg)
    sys.exit(code)


def int_list(text):
    try:
        vals = [int(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError("expected comma-separated integers, got '%s'" % text)
    if not vals or any(v <= 0 for v in vals):
        raise argparse.ArgumentTypeError("expected positive integers, got '%s'" % text)
    return vals


def parse_args(argv):
    names = [c.name for c in CASES]
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog="cases: " + "; ".join("%s (%s, %s %s)" % (c.name, c.exe, c.res_option, c.res_name)
                                                             for c in CASES))
    p.add_argument("--cases", default=",".join(names),
                   help="comma-separated cases to run (default: %(default)s)")
    for c in CASES:
        p.add_argument("--%s-res" % c.name, type=int_list, default=list(c.default_res), metavar="N,N,...",
                       help="%s resolutions, %s %s (default: %s)" % (c.name, c.res_option, c.res_name,
                                                                   ",".join(map(str, c.default_res))))
        p.add_argument("--%s-args" % c.name, default="", metavar="'OPTIONS'",
                       help="extra options of %s, after the defaults '%s' (so they override them)"
                            % (c.exe, " ".join(c.args)))
    p.add_argument("--bindir", default=".",
                   help="folder with the executables (also searched: its %s subfolders; default: .)"
                        % ", ".join(s for s in SUBDIRS if s))
    p.add_argument("--exe", action="append", default=[], metavar="CASE=PATH",
                   help="executable of one case (overrides --bindir; repeatable)")
    p.add_argument("--outdir", default="accuracy", help="output folder (default: %(default)s)")
    p.add_argument("--mpiexec-np", type=int, default=1, metavar="NP",
                   help="MPI ranks per run; 1 runs the program directly (default: 1)")
    p.add_argument("--mpiexec", default=os.environ.get("MPIEXEC", "mpiexec"),
                   help="MPI launcher used when NP > 1 (default: $MPIEXEC or mpiexec)")
    p.add_argument("--timeout", type=float, default=0, help="seconds allowed per run, 0 = no limit")
    p.add_argument("--no-plot", action="store_true", help="skip accuracy.png (no matplotlib needed)")
    a = p.parse_args(argv)
    a.case_list = []
    for n in [s.strip() for s in a.cases.split(",") if s.strip()]:
        if n not in names:
            p.error("unknown case '%s' in --cases; known: %s" % (n, ", ".join(names)))
        if n not in [c.name for c in a.case_list]:
            a.case_list.append(next(c for c in CASES if c.name == n))
    if not a.case_list:
        p.error("--cases is empty")
    if a.mpiexec_np < 1:
        p.error("--mpiexec-np must be at least 1")
    a.exe_map = {}
    for spec in a.exe:
        n, sep, path = spec.partition("=")
        if not sep or n not in names:
            p.error("--exe takes CASE=PATH with CASE one of %s, got '%s'" % (", ".join(names), spec))
        a.exe_map[n] = path
    return a


def find_exe(case, args):
    if case.name in args.exe_map:
        path = os.path.abspath(args.exe_map[case.name])
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            die("--exe %s=%s is not an executable file" % (case.name, path))
        return path
    tried = []
    for sub in SUBDIRS:
        path = os.path.abspath(os.path.join(args.bindir, sub, case.exe))
        tried.append(path)
        if os.path.isfile(path) and os.access(path, os.X_OK):
            return path
    die("cannot find the %s executable '%s'; looked for\n  %s\nbuild it (cmake --build <build> --target %s) "
        "or give --bindir <build> or --exe %s=PATH" % (case.name, case.exe, "\n  ".join(tried), case.exe, case.name))


def run_one(case, exe, res, args, rundir):
    cmd = [exe, case.res_option, str(res)] + list(case.args) + shlex.split(getattr(args, "%s_args" % case.name))
    env = dict(os.environ)
    if args.mpiexec_np > 1:
        launcher = shutil.which(args.mpiexec)
        if not launcher:
            die("MPI launcher '%s' not found: give --mpiexec" % args.mpiexec)
        cmd = [launcher, "-n", str(args.mpiexec_np)] + cmd
        env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")  # Open MPI: more ranks than cores
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
            env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    os.makedirs(rundir, exist_ok=True)
    logpath = os.path.join(rundir, "output.log")
    pretty = " ".join(shlex.quote(c) for c in cmd)
    t0 = time.time()
    try:
        proc = subprocess.run(cmd, cwd=rundir, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              universal_newlines=True, timeout=args.timeout if args.timeout > 0 else None)
        out, rc = proc.stdout, proc.returncode
    except subprocess.TimeoutExpired as e:
        out = e.stdout if isinstance(e.stdout, str) else (e.stdout or b"").decode(errors="replace")
        rc = "timeout after %g s" % args.timeout
    except OSError as e:
        die("cannot run %s: %s" % (pretty, e))
    with open(logpath, "w") as fp:
        fp.write("$ cd %s && %s\n%s" % (rundir, pretty, out))
    # the last lines, without PETSc's configure line, each cut to 300 characters
    keep = [ln if len(ln) <= 300 else ln[:300] + " ..." for ln in out.rstrip().splitlines() if "Configure options" not in ln]
    tail = "\n".join("    " + ln for ln in keep[-25:])
    if rc != 0 or not RESULT_RE.search(out):
        print(" failed", flush=True)
    if rc != 0:
        die("run %s %s=%d failed (exit %s) after %.1f s:\n  %s\nlast lines of %s:\n%s"
            % (case.name, case.res_name, res, rc, time.time() - t0, pretty, logpath, tail))
    m = RESULT_RE.findall(out)
    if not m:
        die("run %s %s=%d printed no 'RESULT error=... particles=... steps=... wall=...' line:\n  %s\n"
            "last lines of %s:\n%s" % (case.name, case.res_name, res, pretty, logpath, tail))
    e, n, s, w = m[-1]
    try:
        err, npart, steps, wall = float(e), int(n), int(s), float(w)
    except ValueError:
        die("run %s %s=%d: cannot read the RESULT line 'RESULT error=%s particles=%s steps=%s wall=%s' (%s)"
            % (case.name, case.res_name, res, e, n, s, w, logpath))
    fails = [ln.strip() for ln in out.splitlines() if ln.rstrip().endswith("FAIL") or "(FAIL)" in ln]
    return dict(case=case.name, resolution=res, particles=npart, steps=steps, wall_s=wall, error=err,
                particle_steps_per_s=npart * steps / wall if wall > 0 else float("nan"), fails=fails)


def fmt(row, col):
    v = row[col]
    if col == "wall_s":
        return "%.3f" % v
    if col == "error":
        return "%.4e" % v
    if col == "particle_steps_per_s":
        return "%.4e" % v
    return str(v)


def write_csv(path, rows):
    with open(path, "w", newline="") as fp:
        w = csv.writer(fp)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([fmt(r, c) for c in COLUMNS])


def observed_order(rows):
    """Order of convergence between the two finest resolutions, or None."""
    pts = sorted((r["resolution"], r["error"]) for r in rows)
    if len(pts) < 2:
        return None
    (r1, e1), (r2, e2) = pts[-2], pts[-1]
    if e1 <= 0 or e2 <= 0 or r1 == r2:
        return None
    return math.log(e1 / e2) / math.log(r2 / r1)


def write_md(path, rows, cases, np):
    right = {"resolution", "particles", "steps", "wall_s", "error", "particle_steps_per_s"}
    lines = ["| " + " | ".join(COLUMNS) + " |",
             "|" + "|".join("---:" if c in right else "---" for c in COLUMNS) + "|"]
    for r in rows:
        lines.append("| " + " | ".join(fmt(r, c) for c in COLUMNS) + " |")
    lines.append("")
    lines.append("Runs on %d MPI rank%s; wall_s is the time of the solve; particle_steps_per_s = particles x steps / wall_s "
                 "(all ranks)." % (np, "" if np == 1 else "s"))
    for c in cases:
        mine = [r for r in rows if r["case"] == c.name]
        p = observed_order(mine)
        order = "; observed order between the two finest resolutions %.2f" % p if p is not None else ""
        lines.append("- **%s**: resolution = %s (`%s`); error = %s%s." % (c.name, c.res_name, c.res_option, c.error, order))
    with open(path, "w") as fp:
        fp.write("\n".join(lines) + "\n")


def write_png(path, rows, cases):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        die("%s: accuracy.png needs matplotlib (Debian: apt install python3-matplotlib, then run with /usr/bin/python3 "
            "if another python3 comes first in PATH), or give --no-plot; accuracy.csv and accuracy.md are written" % e, 2)
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    for c in cases:
        pts = sorted((r["resolution"], r["wall_s"], r["error"]) for r in rows if r["case"] == c.name)
        bad = [p for p in pts if p[1] <= 0 or p[2] <= 0]
        if bad:
            sys.stderr.write("accuracy.py: warning: %s: %d point(s) with zero wall time or error left out of the log-log plot\n"
                             % (c.name, len(bad)))
        pts = [p for p in pts if p[1] > 0 and p[2] > 0]
        if not pts:
            continue
        line, = ax.loglog([p[1] for p in pts], [p[2] for p in pts], "o-", label="%s (%s)" % (c.name, c.res_name))
        for res, w, e in pts:
            ax.annotate(str(res), (w, e), textcoords="offset points", xytext=(5, 5), fontsize=8, color=line.get_color())
    ax.set_xlabel("wall time of the solve [s]")
    ax.set_ylabel("error")
    ax.set_title("Rift: error against cost")
    ax.grid(True, which="both", alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    exes = {c.name: find_exe(c, args) for c in args.case_list}
    outdir = os.path.abspath(args.outdir)
    os.makedirs(outdir, exist_ok=True)
    csvpath = os.path.join(outdir, "accuracy.csv")
    plan = [(c, r) for c in args.case_list for r in getattr(args, "%s_res" % c.name)]
    rows = []
    for k, (c, res) in enumerate(plan):
        print("[%d/%d] %s %s = %d ..." % (k + 1, len(plan), c.name, c.res_name, res), end="", flush=True)
        row = run_one(c, exes[c.name], res, args, os.path.join(outdir, "runs", "%s_%d" % (c.name, res)))
        rows.append(row)
        write_csv(csvpath, rows)  # the finished runs survive a later failure
        print(" error %.3e, %d particles, %d steps, %.2f s" % (row["error"], row["particles"], row["steps"], row["wall_s"]))
        for f in row["fails"]:
            sys.stderr.write("accuracy.py: note: %s %s=%d: a check of the program failed: %s\n" % (c.name, c.res_name, res, f))
    mdpath = os.path.join(outdir, "accuracy.md")
    write_md(mdpath, rows, args.case_list, args.mpiexec_np)
    print("wrote %s\nwrote %s" % (csvpath, mdpath))
    if not args.no_plot:
        pngpath = os.path.join(outdir, "accuracy.png")
        write_png(pngpath, rows, args.case_list)
        print("wrote %s" % pngpath)
    return 0


if __name__ == "__main__":
    sys.exit(main())
