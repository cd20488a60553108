#!/usr/bin/python3
"""UCS ensembles of the hydrofrac scene (docs/flaws.md): ex10 runs with a seeded lattice jitter at each flaw
pressure and platen speed, at most -j at a time; writes DIR/ensemble.csv (one row per run) and DIR/ensemble.md
(mean and sample standard deviation per pressure and speed, and the UCS drop from the lowest to the highest P).

  hydrofrac_ensemble.py --exe build/tutorials/ex10_hydrofrac --out DIR [--dp 1.6e-3] [--pressures 0,4e6,8e6]
                        [--speeds 0.5,0.25] [--seeds 5] [--jitter 0.01] [-j 2] [--args '...'] [--force]

The ensemble resumes: each run that ends well leaves its record DIR/runs/P<P>_v<v>_s<seed>.json (its command and
figures), and a run whose record holds the same command is read back instead of run again (--force reruns it).  A
run that failed is run again.  So an ensemble stopped with Ctrl-C (or by a crash) loses only the runs under way, and
the tables are written to a temporary name and renamed: never half-written.
"""
import argparse, csv, io, json, os, subprocess, sys, time
from concurrent.futures import ThreadPoolExecutor
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report import atomic_write  # noqa: E402


def run(exe, dp, P, v, seed, jitter, extra, out, force):
    cmd = [exe, "-rift_dp", str(dp), "-rift_hydrofrac_pressure", str(P), "-rift_hydrofrac_speed", str(v),
           "-rift_hydrofrac_jitter", str(jitter), "-rift_hydrofrac_seed", str(seed), "-hf_csv", "none",
           "-hf_cracks_csv", "none"] + extra
    rec = os.path.join(out, "runs", "P%g_v%g_s%d.json" % (P, v, seed))
    if not force and os.path.exists(rec):
        try:
            old = json.load(open(rec))
        except (OSError, ValueError):
            old = {}
        if old.get("cmd") == cmd and old.get("row", {}).get("rc") == 0:
            print("hydrofrac_ensemble.py: P %g v %g seed %d: read back from %s" % (P, v, seed, rec), flush=True)
            return old["row"]
    t0 = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    row = {"P_Pa": P, "speed_m_s": v, "seed": seed, "rc": p.returncode, "wall_s": round(time.time() - t0, 2),
           "checks": "FAIL" not in p.stdout and p.returncode == 0}
    for line in p.stdout.splitlines():
        if line.startswith("RESULT P="):
            for kv in line.split()[1:]:
                k, x = kv.split("=")
                row[k] = float(x)
    if p.returncode:
        sys.stderr.write("run failed: %s\n%s\n" % (" ".join(cmd), p.stderr[-2000:]))
    else:  # the record of a run that ended (a failed run has none, so it is run again)
        atomic_write(rec, json.dumps({"cmd": cmd, "row": row}, indent=1) + "\n")
    return row


def main():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("--exe", required=True)
    a.add_argument("--out", required=True)
    a.add_argument("--dp", type=float, default=1.6e-3)
    a.add_argument("--pressures", default="0,4e6,8e6")
    a.add_argument("--speeds", default="0.5,0.25")
    a.add_argument("--seeds", type=int, default=5)
    a.add_argument("--jitter", type=float, default=0.01)
    a.add_argument("-j", type=int, default=2, help="runs at a time (the machine is shared: at most 2)")
    a.add_argument("--args", default="", help="more ex10 options, e.g. '-rift_hydrofrac_flaw hold' (one option alone: --args=-rift_rock_artificial_stress_central)")
    a.add_argument("--force", action="store_true", help="run again the runs whose record holds the same command")
    o = a.parse_args()
    os.makedirs(os.path.join(o.out, "runs"), exist_ok=True)
    Ps = [float(x) for x in o.pressures.split(",")]
    vs = [float(x) for x in o.speeds.split(",")]
    jobs = [(P, v, s) for v in vs for P in Ps for s in range(1, o.seeds + 1)]
    try:
        with ThreadPoolExecutor(max_workers=o.j) as ex:
            rows = list(ex.map(lambda j: run(o.exe, o.dp, j[0], j[1], j[2], o.jitter, o.args.split(), o.out, o.force), jobs))
    except KeyboardInterrupt:  # the running ex10 got the signal too; the runs that ended keep their records
        sys.stderr.write("hydrofrac_ensemble.py: interrupted; the runs that ended are kept in %s and read back when the "
                         "ensemble is run again\n" % os.path.join(o.out, "runs"))
        return 130
    keys = ["P_Pa", "speed_m_s", "seed", "ucs", "E", "tensile", "shear", "pstart", "tpre", "steps", "wall_s", "checks", "rc"]
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(keys)
    for r in rows:
        w.writerow([r.get(k, "") for k in keys])
    atomic_write(os.path.join(o.out, "ensemble.csv"), buf.getvalue())
    lines = ["ensemble: dp %g mm, lattice jitter %g dp, seeds 1-%d%s" % (1e3 * o.dp, o.jitter, o.seeds, (", " + o.args) if o.args else ""), "",
             "| platen speed (m/s) | P (MPa) | n | UCS mean (MPa) | UCS std (MPa) | UCS min-max (MPa) | E_app mean (GPa) | P at loading start (MPa) | wall per run (s) | checks |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    summary = []
    for v in vs:
        means = []
        for P in Ps:
            rs = [r for r in rows if r["P_Pa"] == P and r["speed_m_s"] == v and "ucs" in r]
            u = np.array([r["ucs"] for r in rs]) / 1e6
            E = np.array([r["E"] for r in rs]) / 1e9
            ps = np.array([r["pstart"] for r in rs]) / 1e6
            wt = np.array([r["wall_s"] for r in rs])
            ok = sum(1 for r in rs if r["checks"])
            sd = u.std(ddof=1) if len(u) > 1 else 0
            means.append(u.mean() if len(u) else float("nan"))
            if not len(u):  # every run of this pressure and speed failed
                lines.append("| %g | %g | 0 | no run ended | | | | | | 0/%d pass |" % (v, P / 1e6, sum(1 for r in rows if r["P_Pa"] == P and r["speed_m_s"] == v)))
                continue
            lines.append("| %g | %g | %d | %.2f | %.2f | %.2f-%.2f | %.2f | %.3f | %.1f | %d/%d pass |" % (v, P / 1e6, len(u), u.mean(), sd, u.min(), u.max(), E.mean(), ps.mean(), wt.mean(), ok, len(rs)))
        have = [k for k in range(len(Ps)) if np.isfinite(means[k])]  # the pressures where some run ended
        none = ", ".join("%g" % (Ps[k] / 1e6) for k in range(len(Ps)) if k not in have)
        if len(have) < 2:
            summary.append("speed %g m/s: runs ended at %s pressure%s only: no drop" % (v, len(have) or "no", "" if len(have) == 1 else "s"))
            continue
        mono = all(means[have[k + 1]] < means[have[k]] for k in range(len(have) - 1))
        summary.append("speed %g m/s: UCS drop from P = %g to %g MPa %.2f MPa (paper, 0 to 8 MPa: 6.5 MPa); %s%s" % (
            v, Ps[have[0]] / 1e6, Ps[have[-1]] / 1e6, means[have[0]] - means[have[-1]], "falls monotonically with P" if mono else "not monotonic in P",
            "; no run ended at P = %s MPa" % none if none else ""))
    lines += [""] + ["- " + s for s in summary]
    atomic_write(os.path.join(o.out, "ensemble.md"), "\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
