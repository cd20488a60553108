#!/usr/bin/env bash
# The clamped plate under water (tutorial ex9) deflects as the same plate under a body load of the same resultant:
# the water acts on the plate as its weight, and the excess of the wet plate over the dry one at t/dp 10
# (docs/bending.md, "The water-loaded plate") is the rock's response to a larger load, not the coupling.
#  1. t/dp 5, quasi-static ramp: the plate under 1 m of water against the dry plate of density 12,000 kg/m^3
#     (q = 11,772 N/m in both): the midspan deflections agree within 1 %.
#  2. t/dp 10, dry, artificial stress 0.3: the deflection is linear in the load (density 12,000 against 2,000:
#     a ratio of 6 within 1 %).
# Usage: check_plate_load.sh EXE
set -u
exe=$1
ramp="-rift_waterplate_ramp 0.9 -rift_waterplate_tmax 1.3 -wp_average 0.3"
w() { "$exe" $ramp "$@" 2>&1 | sed -n 's/^midspan deflection (mean over the last [^)]*) \([^ ]*\) m.*/\1/p'; }
wet=$(w -rift_waterplate_nt 5)
dry=$(w -rift_waterplate_nt 5 -rift_waterplate_depth 0 -rift_rock_rho0 12000)
l1=$(w -rift_waterplate_nt 10 -rift_waterplate_depth 0 -rift_rock_artificial_stress 0.3)
l6=$(w -rift_waterplate_nt 10 -rift_waterplate_depth 0 -rift_rock_artificial_stress 0.3 -rift_rock_rho0 12000)
for v in "$wet" "$dry" "$l1" "$l6"; do [[ -n $v ]] || { echo "a run printed no deflection"; echo "plate load: FAIL"; exit 1; }; done
awk -v wet="$wet" -v dry="$dry" -v l1="$l1" -v l6="$l6" 'BEGIN {
  e1 = wet / dry - 1; e2 = l6 / l1 / 6 - 1; ok = (e1 < 0 ? -e1 : e1) <= 0.01 && (e2 < 0 ? -e2 : e2) <= 0.01
  printf "t/dp 5: under water %.5e m, dry with the same load as body force %.5e m: %+.2f %% (tolerance 1 %%): %s\n", wet, dry, 100 * e1, (e1 < 0 ? -e1 : e1) <= 0.01 ? "PASS" : "FAIL"
  printf "t/dp 10, artificial stress 0.3: deflection at 6 times the load / 6 = %.5e m against %.5e m: %+.2f %% (tolerance 1 %%): %s\n", l6 / 6, l1, 100 * e2, (e2 < 0 ? -e2 : e2) <= 0.01 ? "PASS" : "FAIL"
  print ok ? "plate load: PASS" : "plate load: FAIL"; exit !ok }'
