#!/usr/bin/env bash
# The mirror clamp (-rift_rock_clamp_mirror, docs/bending.md "The mirror clamp") does in Rift what the linearised
# operator of share/rift/bending_operator.py says it does: the dry clamped plate of ex9 at t/dp 5 (h/dp 1.3) comes to
# rest at the operator's static deflection with the column mirror, within 0.5 %, and with the fixed clamp at the
# operator's fixed-clamp deflection (the same check of the default, so that the two can be told apart: they differ by 8 %).
# Usage: check_mirror_clamp.sh EXE SHAREDIR
set -u
exe=$1 share=$2
w() { "$exe" -rift_waterplate_nt 5 -rift_waterplate_depth 0 "$@" 2>&1 | sed -n 's/^midspan deflection (mean over the last [^)]*) \([^ ]*\) m.*/\1/p'; }
wm=$(w -rift_rock_clamp_mirror)
wf=$(w)
read -r om of < <(/usr/bin/python3 -c "
import sys; sys.path.insert(0, '$share'); import bending_operator as bo
print(bo.static(5, 1.3, 'lin', clamp='mirror', pressure='raw')[0], bo.static(5, 1.3, 'lin', clamp='elastic', pressure='raw')[0])")
for v in "$wm" "$wf" "$om" "$of"; do [[ -n $v ]] || { echo "a run printed no deflection"; echo "mirror clamp: FAIL"; exit 1; }; done
awk -v wm="$wm" -v wf="$wf" -v om="$om" -v of="$of" 'BEGIN {
  em = wm / om - 1; ef = wf / of - 1; am = em < 0 ? -em : em; af = ef < 0 ? -ef : ef; ok = am <= 0.005 && af <= 0.005
  printf "mirror clamp: Rift %.5e m, the operator %.5e m: %+.3f %% (tolerance 0.5 %%): %s\n", wm, om, 100 * em, am <= 0.005 ? "PASS" : "FAIL"
  printf "fixed clamp:  Rift %.5e m, the operator %.5e m: %+.3f %% (tolerance 0.5 %%): %s\n", wf, of, 100 * ef, af <= 0.005 ? "PASS" : "FAIL"
  print ok ? "mirror clamp: PASS" : "mirror clamp: FAIL"; exit !ok }'
