#!/usr/bin/python3
"""The strength scale S against the paper's stability brackets (issue 14 item 3, docs/strength.md).

The paper's own logic for particle strengths is a calibration on a simulated test; its tunnel figures also fix four
brackets: at K = 1.4, D = 2 m fails and D = 2.5 m holds; at D = 1 m, K = 0.8 fails and K = 0.6 holds (R = 6 m).
This script measures both sides from the relaxed start (docs/starts.md: failure off until equilibrium):

  run     the four bracket cases for each S of --scales, 2 s each from the relaxed state of their D (written once,
          -rift_relax_file), and a table: inrush (the hazard summary's), cracks, first crack, face filled

  tunnel_brackets.py run EXE OUTDIR --scales 0.02,0.03,0.04 [--dp 0.5] [--jobs 1] [--tmax 2] [--cases 0,1,2,3]

Since both strengths go as S/K, a case fails or holds by K/S alone: each case has a critical K/S, and the brackets
hold for an S iff it lies between the critical values they imply.
"""
import argparse
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tunnel_study import parse_summary  # noqa: E402  one parser of the hazard summary

CASES = [(2.0, 1.4, "fails"), (2.5, 1.4, "holds"), (1.0, 0.8, "fails"), (1.0, 0.6, "holds")]  # (D, K, the paper)


EXTRA = []  # --extra: more ex13_tunnel options, for the relaxation and every run (e.g. -rift_relax_water held)


def relaxed(exe, outdir, D, dp):
    """the relaxed state of thickness D (R 6 m, the paper's fill): written once, read by every later run"""
    f = os.path.join(outdir, "relaxed_D%g_dp%g.h5" % (D, dp))
    log = os.path.join(outdir, "relax_D%g_dp%g.log" % (D, dp))
    if not os.path.exists(f):
        cmd = [exe, "-rift_dp", str(dp), "-rift_tunnel_thickness", str(D), "-rift_relax_time", "3", "-rift_relax_file", f,
               "-ts_max_time", "0.001", "-tunnel_prefix", os.path.join(outdir, "relax_D%g_dp%g" % (D, dp))] + EXTRA
        with open(log, "w") as out:
            if subprocess.call(cmd, stdout=out, stderr=subprocess.STDOUT):
                sys.exit("tunnel_brackets.py: the relaxation of D = %g failed, see %s" % (D, log))
    return f, log


def run(exe, outdir, dp, scales, jobs, tmax, only):
    files = {D: relaxed(exe, outdir, D, dp)[0] for D in sorted({c[0] for c in CASES})}
    todo = [(S, c) for S in scales for k, c in enumerate(CASES) if not only or k in only]

    def one(job):
        S, (D, K, _) = job
        pre = os.path.join(outdir, "S%.4g_D%g_K%g" % (S, D, K))
        if not os.path.exists(pre + "_summary.md"):
            cmd = [exe, "-rift_dp", str(dp), "-ts_max_time", str(tmax), "-rift_tunnel_thickness", str(D),
                   "-rift_tunnel_strength_reduction", str(K), "-rift_tunnel_strength_scale", repr(S),
                   "-rift_relax_time", "3", "-rift_relax_file", files[D], "-tunnel_monitor_interval", "20", "-tunnel_prefix", pre] + EXTRA
            with open(pre + ".log", "w") as out:
                subprocess.call(cmd, stdout=out, stderr=subprocess.STDOUT)
        return job, parse_summary(pre + "_summary.md") if os.path.exists(pre + "_summary.md") else None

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


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mode", choices=["run"])
    p.add_argument("exe")
    p.add_argument("outdir")
    p.add_argument("--dp", type=float, default=0.5)
    p.add_argument("--scales", default="0.025,0.03,0.035,0.04")
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--tmax", type=float, default=2.0)
    p.add_argument("--cases", default="", help="only these of the four cases (0-3, in the order D2 K1.4, D2.5 K1.4, D1 K0.8, D1 K0.6)")
    p.add_argument("--extra", default="", help="more ex13_tunnel options for the relaxation and the runs (a separate OUTDIR per set)")
    a = p.parse_args()
    EXTRA.extend(a.extra.split())
    os.makedirs(a.outdir, exist_ok=True)
    run(a.exe, a.outdir, a.dp, [float(s) for s in a.scales.split(",")], a.jobs, a.tmax, [int(k) for k in a.cases.split(",") if k])


if __name__ == "__main__":
    main()
