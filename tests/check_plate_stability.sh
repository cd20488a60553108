#!/usr/bin/env bash
# Why the rock needs its artificial viscosity, on the dry clamped plate of tutorial ex9 at t/dp 5 (docs/bending.md,
# "Stability of the rock's time stepping"), with the viscosity off and the rock CFL number 0.1:
#  1. -rift_rock_continuity corrected (the density rate -rho tr L from the corrected velocity gradient): the run is
#     stable to its end, and its deflection is the static solution of the linearised operator that
#     share/rift/bending_operator.py assembles independently (agreement within 0.5 %);
#  2. the default kernel-sum continuity: the run stops with an error (a particle leaves the domain), from the growing
#     mode the operator analysis finds for it with ex9's material.  This pins a defect: it fails on purpose once the
#     default is stable.  ("Stable" in 1 means: not blown up by the end; the step still amplifies, docs/bending.md.)
# Usage: check_plate_stability.sh EXE SCRIPTDIR
set -u
exe=$1 dir=$2
args="-rift_waterplate_depth 0 -rift_waterplate_nt 5 -rift_rock_alpha 0 -rift_rock_beta 0 -rift_cfl_rock 0.1"
ref=$(/usr/bin/python3 -c "import sys; sys.path.insert(0, '$dir'); import bending_operator as b; w, wEB, wT = b.static(5, 1.3, 'lin'); print('%.6e' % w)")
cor=$("$exe" $args -rift_rock_continuity corrected 2>&1 | sed -n 's/^midspan deflection (mean over the last [^)]*) \([^ ]*\) m.*/\1/p')
kout=$("$exe" $args 2>&1); kst=$?
ker=$(grep -c "left the domain" <<< "$kout")
[[ $kst -ne 0 || $ker -eq 0 ]] || { echo "the kernel-sum run printed a blow-up but exited 0"; echo "plate stability: FAIL"; exit 1; }
[[ $kst -eq 0 || $ker -gt 0 ]] || { echo "the kernel-sum run failed otherwise than by a particle leaving the domain:"; tail -n 5 <<< "$kout"; echo "plate stability: FAIL"; exit 1; }
[[ -n $ref && -n $cor ]] || { echo "no deflection from the operator or the run"; echo "plate stability: FAIL"; exit 1; }
awk -v ref="$ref" -v cor="$cor" -v ker="$ker" 'BEGIN {
  e = cor / ref - 1; ok1 = (e < 0 ? -e : e) <= 0.005; ok2 = ker > 0
  printf "no viscosity, corrected continuity: stable, midspan deflection %.5e m against the linearised operator'"'"'s %.5e m: %+.3f %% (tolerance 0.5 %%): %s\n", cor, ref, 100 * e, ok1 ? "PASS" : "FAIL"
  printf "no viscosity, kernel-sum continuity (the default): the run blows up: %s\n", ok2 ? "PASS (the growing mode of docs/bending.md, Stability)" : "FAIL (it is stable now: update docs/bending.md and this test)"
  print ok1 && ok2 ? "plate stability: PASS" : "plate stability: FAIL"; exit !(ok1 && ok2) }'
