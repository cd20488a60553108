#!/usr/bin/env bash
# What sleeping far-field rock (-rift_rock_sleep) costs in accuracy against the wall time it saves
# (docs/performance.md, "Sleeping far-field rock").
#
#   run_sleep_study.sh --tutorial EXE [--workdir DIR] [--dps "0.5 0.2"] [--settings "off 0.01 0.1"] [--np 2]
#                      [--tmax 2] [--args "..."]
#
# For each dp and each setting (off, or the -rift_rock_sleep_stress fraction f with sleep on) the reference tunnel
# (R 6, D 1, K 1, cracking and inrush, monitors every 20 steps) runs to TMAX on NP ranks, timed end to end.  From
# each hazard summary: the largest failure index in the wall, first crack, face-fill time, crack count, peak P_t,
# the most sleeping particles; DIR/sleep_study.csv and a markdown table DIR/sleep_study.md, with the differences
# against the run without sleep at the same dp.  MPIEXEC from the environment.
set -euo pipefail
tutorial="" workdir=$PWD dps="0.5 0.2" settings="off 0.01 0.1" np=2 tmax=2 args=""
mpiexec=${MPIEXEC:-mpiexec}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=bench_ceilings.sh
source "$here/bench_ceilings.sh" # machine()
die() { echo "run_sleep_study.sh: error: $*" >&2; exit 1; }
while [ $# -gt 0 ]; do
  case $1 in
    --tutorial) tutorial=$2; shift 2 ;;
    --workdir) workdir=$2; shift 2 ;;
    --dps) dps=$2; shift 2 ;;
    --settings) settings=$2; shift 2 ;;
    --np) np=$2; shift 2 ;;
    --tmax) tmax=$2; shift 2 ;;
    --args) args=$2; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown argument '$1'" ;;
  esac
done
[ -x "$tutorial" ] || die "ex13_tunnel '$tutorial' not found: build it and give --tutorial"
[[ $np =~ ^[1-9][0-9]*$ ]] || die "--np must be a positive integer, got '$np'"
for s in $settings; do [ "$s" = off ] || [[ $s =~ ^0?\.[0-9]+$ ]] || die "--settings: 'off' or a fraction in (0, 1), got '$s'"; done
mkdir -p "$workdir"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
csv=$workdir/sleep_study.csv
echo "dp,sleep,particles,steps,wall_s,fi_wall,first_crack_s,face_fill_s,cracks,peak_pt_kpa,max_asleep" >"$csv"
num() { sed -n "$1" | head -1; }
for dp in $dps; do
  for s in $settings; do
    opt=""
    [ "$s" = off ] || opt="-rift_rock_sleep -rift_rock_sleep_stress $s"
    pre=$workdir/sleep_dp${dp}_$s
    launch=("$tutorial")
    [ "$np" -gt 1 ] && launch=("$mpiexec" --oversubscribe -n "$np" "$tutorial")
    t0=$(date +%s.%N)
    # shellcheck disable=SC2086
    "${launch[@]}" -rift_dp "$dp" -ts_max_time "$tmax" -tunnel_monitor_interval 20 -tunnel_prefix "$pre" $opt $args >"$pre.log" 2>&1 || die "dp $dp, sleep $s failed (see $pre.log)"
    t1=$(date +%s.%N)
    o=$(cat "$pre.log")
    wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
    n=$(num 's/.*dp = [0-9.e-]* m, \([0-9]*\) particles.*/\1/p' <<<"$o")
    st=$(num 's/^RESULT steps \([0-9]*\).*/\1/p' <<<"$o")
    fiw=$(num 's/^closest to failure.*, \([0-9.e+-]*\) at [0-9.]* s in the wall.*/\1/p' <<<"$o")
    fc=$(num 's/^first crack: \([0-9.]*\) s.*/\1/p' <<<"$o"); fc=${fc:-none}
    ff=$(num 's/^tunnel face filled[^:]*: \([0-9.]*\) s.*/\1/p' <<<"$o"); ff=${ff:-none}
    cr=$(sed -n 's/^cracks: \([0-9]*\) tensile, \([0-9]*\) shear.*/\1 \2/p' <<<"$o" | awk '{ print $1 + $2 }' | head -1)
    pt=$(num 's/^impact pressure P_t[^:]*: peak \([0-9.e+-]*\) kPa.*/\1/p' <<<"$o")
    sl=$(num 's/^sleeping rock[^:]*: at most \([0-9]*\) particles.*/\1/p' <<<"$o"); sl=${sl:-0}
    echo "$dp,$s,$n,$st,$wall,$fiw,$fc,$ff,$cr,$pt,$sl" | tee -a "$csv"
  done
done
# the markdown table, with the differences against "off" at the same dp
awk -F, 'NR == 1 { next }
  { key = $1; if ($2 == "off") { w[key] = $5; f[key] = $6; c[key] = $7; ff[key] = $8; k[key] = $9; p[key] = $10 } r[NR] = $0 }
  END {
    print "| dp (m) | sleep (-rift_rock_sleep_stress) | particles | most asleep | wall time (s) | saved | FI wall | first crack (s) | face filled (s) | cracks | peak P_t (kPa) |"
    print "|---|---|---|---|---|---|---|---|---|---|---|"
    for (i = 2; i <= NR; i++) {
      split(r[i], a, ","); d = a[1]
      sv = (a[2] == "off" || w[d] == "") ? "" : sprintf("%+.0f %%", 100 * (w[d] - a[5]) / w[d])
      printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", a[1], a[2], a[3], a[11], a[5], sv, a[6], a[7], a[8], a[9], a[10]
    }
  }' "$csv" >"$workdir/sleep_study.md"
cat "$workdir/sleep_study.md"
echo "machine: $(machine)"
