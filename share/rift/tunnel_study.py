#!/usr/bin/env python3
"""The karst-tunnel study of the paper's Table 3 (docs/physics.md §8.2): 12 distinct cases of (D, K, R), each one run of
tutorial ex13_tunnel, then a table (markdown + CSV) of the hazard-summary figures and per-scenario plots
(max water speed, water level and crack counts vs time, one curve per case).

  tunnel_study.py run EXE OUTDIR [--dp 0.2] [--np 1] [--jobs 1] [--mpiexec mpiexec] [--tmax 2] [--only I,II,III]
                  [--strength-scale S] [--extra "..."]
  tunnel_study.py table OUTDIR        (tabulate and plot the runs already in OUTDIR)

--strength-scale S multiplies Table 2's particle strengths c and R_t (-rift_tunnel_strength_scale): with Table 2's
values no case cracks in Rift (the largest failure index of the wall at K = 1 is about 0.07), so the study runs with
a calibrated S as well; --jobs N runs N cases at once (each on --np ranks).
The table has one row per case (with the wall time), and tunnel_trends.md checks the paper's trends (docs/physics.md
§8.2) one by one: reproduced or not.

Scenario I: D = 1, K = 1.4, R = 2, 4, 6, 8; II: D = 1, 1.5, 2, 2.5, K = 1.4, R = 6; III: D = 1, R = 6,
K = 0.6, 0.8, 1, 1.2, 1.4, 1.6.  (D = 1, K = 1.4, R = 6 belongs to all three: 12 distinct runs.)
The paper's resolution dp = 0.2 m takes hours per case here; --dp 0.5 is about 5 minutes per case on 1 rank.
"""
import argparse
import csv
import io
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

SCEN = {"I": [(1, 1.4, R) for R in (2, 4, 6, 8)],
        "II": [(D, 1.4, 6) for D in (1, 1.5, 2, 2.5)],
        "III": [(1, K, 6) for K in (0.6, 0.8, 1, 1.2, 1.4, 1.6)]}


def tag(c):
    return "D%g_K%g_R%g" % c


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report  # noqa: E402  (beside this script: the run report, and its atomic_write)
from report import atomic_write  # noqa: E402  (an interrupted study, Ctrl-C, never leaves a half-written table)


CASES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "cases")


def case_file(c):
    """The case's options file (share/rift/cases/tunnel_<tag>.opts): the study runs what a user runs by hand."""
    f = os.path.join(CASES, "tunnel_%s.opts" % tag(c))
    if not os.path.isfile(f):
        sys.exit("tunnel_study.py: no case file %s (the Table 3 cases are in %s)" % (f, CASES))
    return f


def cases(only):
    seen, out = set(), []
    for s in only:
        for c in SCEN[s]:
            if c not in seen:
                seen.add(c), out.append(c)
    return out


def parse_summary(path):
    txt = open(path).read()
    g = lambda pat: (re.search(pat, txt, re.M).group(1) if re.search(pat, txt, re.M) else "")
    r = {"inrush": g(r"^inrush .*?: (yes|no)"), "inrush_starts": g(r"^inrush starts .*?: (.*)$"),
         "first_crack": g(r"^first crack: (.*)$"),
         "face_filled": g(r"^tunnel face filled .*?: (.*)$"),
         "peak_speed_m_s": g(r"^peak max water speed (\S+) m/s"), "peak_time_s": g(r"^peak max water speed \S+ m/s at (\S+) s"),
         "peak_over_free_fall": g(r"the peak water speed is (\S+) of it"),
         "level_drop_m": g(r"drop (\S+) m;"), "tensile": g(r"^cracks: (\d+) tensile"), "shear": g(r"(\d+) shear"),
         "peak_Pt_kPa": g(r"peak (\S+) kPa"), "peak_Pt_time_s": g(r"peak \S+ kPa at (\S+) s"),
         "time_above_limit_s": g(r"time above \S+ kPa: (\S+) s"),
         "failure_index_wall": g(r"^closest to failure .*?, (\S+) at \S+ s in the wall"),
         "failure_index_free": g(r"^closest to failure .*?: (\S+ at \S+ s) in all free rock"),
         "strength_scale": g(r"strength scale S = (\S+),"), "particles": g(r"dp = \S+ m, (\d+) particles"),
         "steps": g(r"^(\d+) steps in"), "wall_s": g(r"steps in (\S+) s wall")}
    for k, s in enumerate(["I", "II", "III", "IV", "V"]):
        r["stage_" + s] = g(r"^\s*%s \S.*?starts (.*)$" % s)
    return r


def table(outdir, only):
    rows = []
    for c in cases(only):
        p = os.path.join(outdir, tag(c), "tunnel_summary.md")
        if not os.path.exists(p):
            continue
        r = {"D_m": c[0], "K": c[1], "R_m": c[2]}
        r.update(parse_summary(p))
        rows.append(r)
    if not rows:
        sys.exit("tunnel_study.py: no finished case in %s" % outdir)
    trends(outdir, rows)
    keys = list(rows[0].keys())
    buf = io.StringIO()
    w = csv.DictWriter(buf, keys, lineterminator="\n")
    w.writeheader(), w.writerows(rows)
    atomic_write(os.path.join(outdir, "tunnel_study.csv"), buf.getvalue())
    atomic_write(os.path.join(outdir, "tunnel_study.md"), "| " + " | ".join(keys) + " |\n|" + "---|" * len(keys) + "\n" +
                 "".join("| " + " | ".join(str(r[k]) for k in keys) + " |\n" for r in rows))
    try:
        import numpy as np
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("tunnel_study.py: no matplotlib: table only")
        return
    for s in only:
        fig, axs = plt.subplots(1, 3, figsize=(15, 4))
        for c in SCEN[s]:
            p = os.path.join(outdir, tag(c), "tunnel_monitor.csv")
            if not os.path.exists(p):
                continue
            d = np.genfromtxt(p, delimiter=",", names=True)
            lab = "D=%g K=%g R=%g" % c
            axs[0].plot(d["t"], d["max_speed_water"], label=lab)
            axs[1].plot(d["t"], d["water_level_m"] - d["water_level_m"][0], label=lab)
            axs[2].plot(d["t"], d["tensile"] + d["shear"], label=lab)
        for a, yl in zip(axs, ["max water speed (m/s)", "water level change (m)", "cracks (tensile + shear)"]):
            a.set_xlabel("t (s)"), a.set_ylabel(yl), a.legend(fontsize=7)
        fig.suptitle("scenario %s" % s), fig.tight_layout()
        fig.savefig(os.path.join(outdir, "scenario_%s.png" % s), dpi=110), plt.close(fig)
    study_report(outdir, only)
    print("tunnel_study.py: %d cases: tunnel_study.md, tunnel_study.csv, tunnel_trends.md, scenario_*.png, report.html in %s" % (len(rows), outdir))


def study_report(outdir, only):
    """report.html: the trends, the table, every case's checks (prefixed by the case) and the scenario plots"""
    md = os.path.join(outdir, "report_summary.md")
    atomic_write(md, "# Table 3 study\n\n## The paper's trends\n\n" + open(os.path.join(outdir, "tunnel_trends.md")).read() +
                 "\n## The cases\n\n" + open(os.path.join(outdir, "tunnel_study.md")).read())
    report.write_study(md, [(tag(c), os.path.join(outdir, tag(c), "tunnel_summary.md")) for c in cases(only)],
                       [os.path.join(outdir, "scenario_*.png")], "Rift karst tunnel: the Table 3 study", os.path.join(outdir, "report.html"))


def num(v, none=float("inf")):
    """a time or figure of the table as a float; 'not reached' and empty as `none`"""
    try:
        return float(str(v).split()[0])
    except (ValueError, IndexError):
        return none


def nondecreasing(v):
    return all(b >= a for a, b in zip(v, v[1:]))


def trends(outdir, rows):
    """The paper's trends (docs/physics.md §8.2), each checked on the rows: reproduced / not reproduced / not testable"""
    by = {(r["D_m"], r["K"], r["R_m"]): r for r in rows}
    out = []

    def say(what, ok, why):
        out.append("| %s | %s | %s |" % (what, "reproduced" if ok is True else ("NOT reproduced" if ok is False else "not testable"), why))

    def series(keys):
        return [by[k] for k in keys if k in by]

    ref = by.get((1, 1, 6))
    if ref:
        tc = num(ref["first_crack"])
        say("reference R 6, D 1, K 1: elastic until about 0.05 s, then cracks", 0.02 <= tc <= 0.2 if tc < float("inf") else False, "first crack %s" % ref["first_crack"])
        tf = num(ref["face_filled"])
        say("reference: water fills the tunnel face at about 1.25 s", abs(tf - 1.25) <= 0.25 if tf < float("inf") else False, "face filled %s" % ref["face_filled"])
        nst = sum(1 for s in ["I", "II", "III", "IV", "V"] if num(ref.get("stage_" + s, "")) < float("inf"))
        say("reference: five stages in the max-velocity and level curves", nst == 5, "%d of 5 stages detected" % nst)
    for label, keys, var in [("II: thicker wall (larger D) delays or prevents inrush", [(D, 1.4, 6) for D in (1, 1.5, 2, 2.5)], "D"),
                             ("III: stronger wall (smaller K) delays or prevents inrush", [(1, K, 6) for K in (1.6, 1.4, 1.2, 1, 0.8, 0.6)], "K")]:
        s = series(keys)
        if len(s) < 2:
            say(label, None, "fewer than two cases")
            continue
        t = [num(r["inrush_starts"]) for r in s]
        say(label, nondecreasing(t), ", ".join("%s %s: %s" % (var, r["D_m"] if var == "D" else r["K"], r["inrush_starts"]) for r in s))
    r25 = by.get((2.5, 1.4, 6))
    if r25:
        say("II: D = 2.5 m stays stable (no inrush)", r25["inrush"] == "no", "inrush %s, %s tensile + %s shear cracks" % (r25["inrush"], r25["tensile"], r25["shear"]))
    r06 = by.get((1, 0.6, 6))
    if r06:
        say("III: K = 0.6 has no inrush (Fig. 15)", r06["inrush"] == "no", "inrush %s" % r06["inrush"])
    s = series([(1, K, 6) for K in (0.6, 0.8, 1, 1.2, 1.4, 1.6)])
    if len(s) >= 2:
        t = [num(r["first_crack"]) for r in s]
        fin = set(v for v in t if v < float("inf"))  # all cracking at the same sample resolves no trend
        say("III: weaker rock (larger K) cracks earlier", nondecreasing(t[::-1]) and len(fin) > 1, ", ".join("K %s: %s" % (r["K"], r["first_crack"]) for r in s))
        n = [num(r["tensile"], 0) for r in s]
        say("III: tensile cracks increase as the strength decreases (K up)", nondecreasing(n), ", ".join("K %s: %s" % (r["K"], r["tensile"]) for r in s))
    s = series([(1, 1.4, R) for R in (2, 4, 6, 8)])
    if len(s) >= 2:
        n = [num(r["tensile"], 0) + num(r["shear"], 0) for r in s]
        say("I: larger cave R gives more cracks", nondecreasing(n), ", ".join("R %s: %d" % (r["R_m"], v) for r, v in zip(s, n)))
        v = [num(r["peak_speed_m_s"], 0) for r in s]
        say("I: larger R gives a lower peak velocity", nondecreasing(v[::-1]), ", ".join("R %s: %s m/s" % (r["R_m"], r["peak_speed_m_s"]) for r in s))
        p = [num(r["peak_Pt_kPa"], 0) for r in s]
        say("I: smaller R gives a higher peak P_t", nondecreasing(p[::-1]), ", ".join("R %s: %s kPa" % (r["R_m"], r["peak_Pt_kPa"]) for r in s))
    r2 = by.get((1, 1.4, 2))
    if r2:
        say("I: R = 2 m: P_t stays below 100 kPa", num(r2["peak_Pt_kPa"], 0) < 100, "peak P_t %s kPa" % r2["peak_Pt_kPa"])
    wet = [r for r in rows if r["inrush"] == "yes"]
    if wet:
        ok = all(num(r["peak_Pt_kPa"], 0) > 100 and num(r["peak_Pt_time_s"]) - num(r["inrush_starts"]) <= 1.0 + 1e-9 for r in wet)
        say("once inrush occurs P_t exceeds 100 kPa and peaks within 1 s (of the start of the inrush)", ok,
            "; ".join("D %s K %s R %s: %s kPa at %s s (inrush from %s)" % (r["D_m"], r["K"], r["R_m"], r["peak_Pt_kPa"], r["peak_Pt_time_s"], r["inrush_starts"]) for r in wet))
    atomic_write(os.path.join(outdir, "tunnel_trends.md"), "| paper's trend (docs/physics.md §8.2) | Rift | figures |\n|---|---|---|\n" + "\n".join(out) + "\n")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mode", choices=["run", "table"])
    p.add_argument("args", nargs="+", help="run: EXE OUTDIR; table: OUTDIR")
    p.add_argument("--dp", type=float, default=0.2, help="particle spacing (m; the paper's 0.2)")
    p.add_argument("--np", type=int, default=1)
    p.add_argument("--mpiexec", default="mpiexec")
    p.add_argument("--tmax", type=float, default=2.0)
    p.add_argument("--only", default="I,II,III", help="scenarios to run, e.g. III")
    p.add_argument("--jobs", type=int, default=1, help="cases run at once")
    p.add_argument("--strength-scale", type=float, default=1.0, help="factor S on Table 2's c and R_t (-rift_tunnel_strength_scale)")
    p.add_argument("--extra", default="", help="more ex13_tunnel options, e.g. --extra \"-rift_relax_time 3\"; one option without a value needs the =: --extra=-rift_view")
    p.add_argument("--force", action="store_true", help="rerun cases that are complete (by default a case whose last run had the same command and ended well is skipped)")
    p.add_argument("--checkpoint-steps", type=int, default=2000, help="steps between a case's checkpoints (0: none); a case interrupted after one continues from it when the study runs again with the same command")
    a = p.parse_args()
    only = [s.strip() for s in a.only.split(",") if s.strip()]
    for s in only:
        if s not in SCEN:
            sys.exit("tunnel_study.py: unknown scenario %s (I, II, III)" % s)
    if a.mode == "table":
        table(a.args[0], only)
        return
    if len(a.args) != 2:
        sys.exit("tunnel_study.py run EXE OUTDIR")
    exe, outdir = a.args
    if a.jobs < 1 or a.np < 1 or a.dp <= 0 or a.tmax <= 0 or a.strength_scale <= 0:
        sys.exit("tunnel_study.py: --jobs, --np, --dp, --tmax and --strength-scale must be positive")

    def one(c):
        d = os.path.join(outdir, tag(c))
        os.makedirs(d, exist_ok=True)
        cmd = ([a.mpiexec, "--oversubscribe", "-n", str(a.np)] if a.np > 1 else []) + [exe,
               "-options_file", case_file(c), "-rift_dp", str(a.dp), "-ts_max_time", str(a.tmax),
               "-rift_tunnel_strength_scale", repr(a.strength_scale),
               "-tunnel_monitor_interval", "20", "-tunnel_prefix", os.path.join(d, "tunnel"),
               "-rift_monitor_progress", "30", "-rift_monitor_progress_label", tag(c)] + a.extra.split()
        ck = os.path.join(d, "checkpoint.h5")
        if a.checkpoint_steps > 0:
            cmd += ["-rift_checkpoint_interval", str(a.checkpoint_steps), "-rift_checkpoint_file", ck]
        done, line = os.path.join(d, "case_done.txt"), " ".join(cmd)
        started = os.path.join(d, "case_started.txt")
        if not a.force and os.path.isfile(done) and open(done).read().strip() == line:
            print("tunnel_study.py: case %s complete (same command, %s): skipped; --force reruns it" % (tag(c), done), flush=True)
            return 0
        # an interrupted case (started with the same command, a checkpoint on disk, no mark of completion) continues
        # from its last checkpoint; ex13 continues its monitor CSV and takes its history back from it
        resume = (not a.force and a.checkpoint_steps > 0 and os.path.isfile(ck) and os.path.isfile(started)
                  and open(started).read().strip() == line)
        run = cmd + (["-rift_restart", ck] if resume else [])
        print("tunnel_study.py: case %s%s: %s" % (tag(c), " (continued from its checkpoint)" if resume else "", " ".join(run)), flush=True)
        if os.path.exists(done):
            os.remove(done)
        if not resume and os.path.exists(ck):
            os.remove(ck)  # a checkpoint of another command
        atomic_write(started, line + "\n")
        with open(os.path.join(d, "run.log"), "a" if resume else "w") as log:
            # standard output to the log; standard error to the log too, its progress lines also to the terminal
            proc = subprocess.Popen(run, stdout=log, stderr=subprocess.PIPE, text=True)
            for line in proc.stderr:
                log.write(line), log.flush()
                if line.startswith("progress"):
                    print("tunnel_study.py: " + line, end="", flush=True)
            rc = proc.wait()
        if rc != 0:
            print("tunnel_study.py: case %s failed (exit %d), see %s/run.log" % (tag(c), rc, d), flush=True)
        else:
            atomic_write(done, line + "\n")  # the mark of a complete case: its command
        return rc

    try:
        with ThreadPoolExecutor(max_workers=a.jobs) as ex:
            rcs = list(ex.map(one, cases(only)))
    except KeyboardInterrupt:  # the running cases got the signal too; complete ones keep their mark
        sys.exit("tunnel_study.py: interrupted; complete cases are kept and skipped when the study is run again")
    table(outdir, only)
    if any(rcs):
        sys.exit("tunnel_study.py: %d case(s) failed" % sum(1 for r in rcs if r))


if __name__ == "__main__":
    main()
