#!/usr/bin/python3
"""The strength scale S against the paper's stability brackets (issue 14 item 3, docs/strength.md).

The paper's own logic for particle strengths is a calibration on a simulated test; its tunnel figures also fix four
brackets: at K = 1.4, D = 2 m fails and D = 2.5 m holds; at D = 1 m, K = 0.8 fails and K = 0.6 holds (R = 6 m).
This script measures both sides from the relaxed start (docs/starts.md: failure off until equilibrium):

  run     the four bracket cases for each S of --scales, 2 s each from the relaxed state of their D (written once,
          -rift_relax_file), and a table: inrush (the hazard summary's), cracks, first crack, face filled

  bisect  the critical S of one thickness D at one K by bisection in log S, from the same relaxed state: a run fails
          when any rock particle breaks by --tmax (every failing case of the 2 s runs broke its first particle within
          0.004 s of t0, and every holding one broke none in 2 s; docs/strength.md), down to a relative width --tol

  tunnel_brackets.py run EXE OUTDIR --scales 0.02,0.03,0.04 [--dp 0.5] [--jobs 1] [--tmax 2] [--cases 0,1,2,3]
  tunnel_brackets.py bisect EXE OUTDIR --D 1 --K 0.8 --lo 0.02 --hi 0.04 [--tol 0.02] [--dp 0.5] [--tmax 0.5] [--np 1]
                          [--stop-at-crack]

Since both strengths go as S/K, a case fails or holds by K/S alone: each case has a critical K/S, and the brackets
hold for an S iff it lies between the critical values they imply.
"""
import argparse
import os
import signal
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tunnel_study import parse_summary  # noqa: E402  one parser of the hazard summary

CASES = [(2.0, 1.4, "fails"), (2.5, 1.4, "holds"), (1.0, 0.8, "fails"), (1.0, 0.6, "holds")]  # (D, K, the paper)


EXTRA = []  # --extra: more ex13_tunnel options, for the relaxation and every run (e.g. -rift_relax_water held)


MPI = []  # --np N > 1: mpiexec -n N before the program


def tunnel_cmd(exe, dp, D, relaxed_file, prefix, *more):
    """ex13_tunnel at dp with wall thickness D, relaxed into (or from) relaxed_file, its outputs at prefix"""
    return MPI + [exe, "-rift_dp", str(dp), "-rift_tunnel_thickness", str(D), "-rift_relax_time", "3",
                  "-rift_relax_file", relaxed_file, "-tunnel_prefix", prefix, *more] + EXTRA


def relaxed(exe, outdir, D, dp):
    """the relaxed state of thickness D (R 6 m, the paper's fill): written once, read by every later run"""
    f = os.path.join(outdir, "relaxed_D%g_dp%g.h5" % (D, dp))
    log = os.path.join(outdir, "relax_D%g_dp%g.log" % (D, dp))
    if not os.path.exists(f):
        cmd = tunnel_cmd(exe, dp, D, f, os.path.join(outdir, "relax_D%g_dp%g" % (D, dp)), "-ts_max_time", "0.001")
        with open(log, "w") as out:
            if subprocess.call(cmd, stdout=out, stderr=subprocess.STDOUT):
                sys.exit("tunnel_brackets.py: the relaxation of D = %g failed, see %s" % (D, log))
    return f, log


def run(exe, outdir, dp, scales, jobs, tmax, only):
    files = {D: relaxed(exe, outdir, D, dp)[0] for D in sorted({c[0] for c in CASES})}
    todo = [(S, c) for S in scales for k, c in enumerate(CASES) if not only or k in only]

    def one(job):
        S, (D, K, _) = job
        return job, one_case(exe, outdir, dp, D, K, S, tmax, files[D])

    with ThreadPoolExecutor(max_workers=jobs) as ex:
        res = list(ex.map(one, todo))
    print("| S | D (m) | K | paper | Rift: inrush | cracks (T / S) | first crack | face filled | meets |")
    print("|---|---|---|---|---|---|---|---|---|")
    meets = {}
    for (S, (D, K, paper)), r in res:
        if r is None:
            print("| %.4g | %g | %g | %s | (failed run) | | | | |" % (S, D, K, paper))
            meets[S] = False
            continue
        got = "fails" if r["inrush"] == "yes" else "holds"
        ok = got == paper
        meets[S] = meets.get(S, True) and ok
        print("| %.4g | %g | %g | %s | %s | %s / %s | %s | %s | %s |" % (S, D, K, paper, r["inrush"], r["tensile"], r["shear"], r["first_crack"], r["face_filled"], "yes" if ok else "no"))
    good = [S for S in scales if meets.get(S)]
    print("\nS meeting all four brackets: %s" % (", ".join("%.4g" % S for S in good) if good else "none (the window is empty on this grid)"))


def first_crack(csv):
    """(time, cracks) of the first monitor sample with a broken particle in a run's monitor table, or None"""
    try:
        with open(csv) as f:
            head = f.readline().strip().split(",")
            it, ic = head.index("t"), (head.index("tensile"), head.index("shear"))
            for line in f:
                v = line.strip().split(",")
                if len(v) == len(head) and int(v[ic[0]]) + int(v[ic[1]]) > 0:
                    return float(v[it]), int(v[ic[0]]) + int(v[ic[1]])
    except (OSError, ValueError):
        pass
    return None


def one_case(exe, outdir, dp, D, K, S, tmax, relaxed_file, stop_at_crack=False):
    """one run from the relaxed state: its hazard summary, or None when the run did not end well.  With
    stop_at_crack the run is stopped at the first monitor sample with a broken particle, and the result is
    {"stopped": True, "first_crack": "T s", "tensile": n, "shear": 0, ...} (a bisection needs no more)"""
    pre = os.path.join(outdir, "S%.5g_D%g_K%g_t%g" % (S, D, K, tmax))
    if stop_at_crack and os.path.exists(pre + "_stopped.txt"):
        t, n = open(pre + "_stopped.txt").read().split()
        return {"stopped": True, "first_crack": "%s s" % t, "tensile": n, "shear": "0", "failure_index_free": "", "wall_s": ""}
    if not os.path.exists(pre + "_summary.md"):
        cmd = tunnel_cmd(exe, dp, D, relaxed_file, pre, "-ts_max_time", str(tmax), "-rift_tunnel_strength_reduction", str(K),
                         "-rift_tunnel_strength_scale", repr(S), "-tunnel_monitor_interval", "20")
        if os.path.exists(pre + "_monitor.csv"):  # an earlier, interrupted attempt: its cracks are not this run's
            os.remove(pre + "_monitor.csv")
        with open(pre + ".log", "w") as out:
            # to stop it at its first crack: its own process group, so that the solver and all its ranks stop (an
            # interrupted driver stops them too); otherwise the terminal's Ctrl-C reaches it as before
            proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, start_new_session=bool(stop_at_crack))
            try:
                while proc.poll() is None:
                    time.sleep(1)
                    fc = first_crack(pre + "_monitor.csv") if stop_at_crack else None
                    if fc:
                        os.killpg(proc.pid, signal.SIGTERM)
                        proc.wait()
                        open(pre + "_stopped.txt", "w").write("%.6g %d\n" % fc)
                        return one_case(exe, outdir, dp, D, K, S, tmax, relaxed_file, stop_at_crack)
            except BaseException:
                if stop_at_crack and proc.poll() is None:
                    os.killpg(proc.pid, signal.SIGTERM)
                    proc.wait()
                raise
    return parse_summary(pre + "_summary.md") if os.path.exists(pre + "_summary.md") else None


def bisect(exe, outdir, dp, D, K, lo, hi, tol, tmax, stop_at_crack):
    """the critical S (fails below, holds at or above) of thickness D at reduction K, to relative width tol"""
    f = relaxed(exe, outdir, D, dp)[0]
    rows = []

    def fails(S):
        r = one_case(exe, outdir, dp, D, K, S, tmax, f, stop_at_crack)
        if r is None:
            sys.exit("tunnel_brackets.py: the run at S = %.5g failed, see its log in %s" % (S, outdir))
        n = int(r["tensile"] or 0) + int(r["shear"] or 0)
        rows.append((S, n, r["first_crack"], r["failure_index_free"], r["wall_s"]))
        return n > 0

    if not fails(lo):
        sys.exit("tunnel_brackets.py: S = %g (--lo) already holds; lower it" % lo)
    if fails(hi):
        sys.exit("tunnel_brackets.py: S = %g (--hi) still fails; raise it" % hi)
    while hi / lo > 1 + tol:
        mid = (lo * hi) ** 0.5
        if fails(mid):
            lo = mid
        else:
            hi = mid
    print("| S | K/S | cracks by %g s%s | first crack | largest failure index in free rock | wall (s) |" % (tmax, " (or when stopped at the first)" if stop_at_crack else ""))
    print("|---|---|---|---|---|---|")
    for S, n, first, fi, wall in sorted(rows):
        print("| %.5g | %.2f | %d | %s | %s | %s |" % (S, K / S, n, first, fi, wall))
    print("\nD = %g m, K = %g, dp = %g m: fails at S <= %.5g, holds at S >= %.5g; critical K/S in [%.3f, %.3f)"
          % (D, K, dp, lo, hi, K / hi, K / lo))
    print("RESULT dp=%g D=%g K=%g S_fail=%.6g S_hold=%.6g" % (dp, D, K, lo, hi))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mode", choices=["run", "bisect"])
    p.add_argument("exe")
    p.add_argument("outdir")
    p.add_argument("--dp", type=float, default=0.5)
    p.add_argument("--scales", default="0.025,0.03,0.035,0.04")
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--tmax", type=float, default=2.0)
    p.add_argument("--cases", default="", help="only these of the four cases (0-3, in the order D2 K1.4, D2.5 K1.4, D1 K0.8, D1 K0.6)")
    p.add_argument("--extra", default="", help="more ex13_tunnel options for the relaxation and the runs (a separate OUTDIR per set; one option without a value needs the =: --extra=-rift_rock_artificial_stress_central)")
    p.add_argument("--D", type=float, default=1.0, help="bisect: the wall thickness (m)")
    p.add_argument("--K", type=float, default=0.8, help="bisect: the strength reduction")
    p.add_argument("--lo", type=float, default=0.02, help="bisect: an S that fails")
    p.add_argument("--hi", type=float, default=0.04, help="bisect: an S that holds")
    p.add_argument("--tol", type=float, default=0.02, help="bisect: relative width of the final bracket")
    p.add_argument("--np", type=int, default=1, help="ranks per run")
    p.add_argument("--stop-at-crack", action="store_true", help="bisect: stop a run at its first broken particle")
    a = p.parse_args()
    EXTRA.extend(a.extra.split())
    if a.np > 1:
        MPI.extend(["mpiexec", "-n", str(a.np)])
    os.makedirs(a.outdir, exist_ok=True)
    if a.mode == "bisect":
        return bisect(a.exe, a.outdir, a.dp, a.D, a.K, a.lo, a.hi, a.tol, a.tmax, a.stop_at_crack)
    run(a.exe, a.outdir, a.dp, [float(s) for s in a.scales.split(",")], a.jobs, a.tmax, [int(k) for k in a.cases.split(",") if k])


if __name__ == "__main__":
    main()
