#!/usr/bin/python3
"""The output series names what ParaView shows (issue 16 item 4, docs/design.md): the last snapshot of a run holds
speed = |velocity| for every particle, and with rock a failure_index in [0, 10] that is 0 off intact rock; the XDMF
index lists the named scalars (speed, failure_index, damage_mode, failure_time, body_id, pressure with water).
Usage: check_output_fields.py DIR SCENE [--rock] [--water]"""
import glob, sys
import numpy as np
import h5py

d, scene = sys.argv[1], sys.argv[2]
rock, water = "--rock" in sys.argv, "--water" in sys.argv
ok = True
def check(what, good):
    global ok
    print("%s: %s" % (what, "PASS" if good else "FAIL"))
    ok = ok and good
h5 = sorted(glob.glob("%s/%s_*.h5" % (d, scene)))
check("snapshots written (%d)" % len(h5), len(h5) >= 2)
with h5py.File(h5[-1], "r") as f:
    v = np.asarray(f["velocity"])
    s = np.asarray(f["speed"])
    err = np.max(np.abs(s - np.sqrt((v * v).sum(axis=1)))) / max(1e-300, np.max(s))
    check("speed = |velocity| over %d particles (max relative difference %.1e)" % (len(s), err), err <= 1e-14 and np.max(s) > 0)
    if rock:
        fi, dmg, ph = np.asarray(f["failure_index"]), np.asarray(f["damage"]), np.asarray(f["phase"])
        intact = (ph == 2) & (dmg[:, 0] == 0)
        check("failure index in [0, 10], max %.3g over %d intact rock particles, 0 elsewhere" % (fi[intact].max(), intact.sum()),
              fi.min() >= 0 and fi.max() <= 10 and np.all(fi[~intact] == 0) and fi[intact].max() > 0)
xmf = open("%s/%s.xmf" % (d, scene)).read()
names = ["speed"] + (["failure_index", "damage_mode", "failure_time", "body_id"] if rock else []) + (["pressure"] if water else [])
missing = [n for n in names if 'Attribute Name="%s"' % n not in xmf]
check("XDMF names %s" % ", ".join(names), not missing)
print("output fields: %s" % ("PASS" if ok else "FAIL"))
sys.exit(0 if ok else 1)
