#!/usr/bin/env bash
# Parallel scaling of the ~70,000-particle dam break (a benchmark, not a test).
#
#   run_scaling.sh --bench EXE [--workdir DIR] [--mpiexec M] [--steps 200] [--later 0.4] [--np-max 8] [--reps 3]
#
# (a) strong scaling 1 -> 2 ranks at the start of the collapse and later in the flow (a checkpoint at
#     t = LATER s, made once in DIR, is restarted on 1 and on 2 ranks): time per step, efficiency
#     T1 / (2 T2), ghost and migration shares of a step (from the PETSc log events);
# (b) cost per particle-step on one rank at N, 2N, 4N, 8N particles (nx 66, 93, 132, 187);
# (c) 4 and 8 ranks, oversubscribed (times meaningless on 2 cores): ghost particles, i.e. the halo
#     volume, against the rank count (bitwise agreement with one rank is the ranks_* tests' job);
# every case is run REPS times (1 and 2 ranks alternating) and the fastest kept: this machine is
# noisy; writes DIR/scaling.csv.
set -euo pipefail
bench="" workdir=$PWD mpiexec=${MPIEXEC:-mpiexec} steps=200 later=0.4 npmax=8 reps=3
while [ $# -gt 0 ]; do
  case $1 in
    --bench) bench=$2; shift 2 ;;
    --workdir) workdir=$2; shift 2 ;;
    --mpiexec) mpiexec=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --later) later=$2; shift 2 ;;
    --np-max) npmax=$2; shift 2 ;;
    --reps) reps=$2; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "run_scaling.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ -x "$bench" ] || { echo "run_scaling.sh: --bench $bench is not an executable (build bench_dambreak)" >&2; exit 1; }
mkdir -p "$workdir"
csv=$workdir/scaling.csv log=$workdir/scaling.log
: >"$log"
echo "case,ranks,particles,steps,seconds,ms_per_step,psps_per_core,ghosts,halo_share,migrate_share,imbalance,rebuilds" >"$csv"
declare -A best
run() { # name np args...: one run, kept in best[name/np] if fastest
  local name=$1 np=$2; shift 2
  local cmd=("$bench" -bench_steps "$steps" "$@")
  [ "$np" -gt 1 ] && cmd=("$mpiexec" --oversubscribe -n "$np" "${cmd[@]}")
  echo "== $name: ${cmd[*]}" | tee -a "$log" >&2
  local out
  out=$("${cmd[@]}" 2>&1) || { echo "$out" >&2; echo "run_scaling.sh: $name failed" >&2; exit 1; }
  echo "$out" >>"$log"
  local line
  line=$(grep '^BENCH' <<<"$out" | tail -1)
  f() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<"$line"; }
  local t row
  t=$(f time)
  row="$name,$np,$(f all),$steps,$t,$(awk -v t="$t" -v s="$steps" 'BEGIN{printf "%.3f", 1e3*t/s}'),$(f all_psps_core),$(f ghosts),$(f halo_share),$(f migrate_share),$(f imbalance),$(f rebuilds)"
  local key="$name/$np" old=${best["$name/$np"]:-}
  if [ -z "$old" ] || awk -v a="$t" -v b="$(cut -d, -f5 <<<"$old")" 'BEGIN { exit !(a < b) }'; then best[$key]=$row; fi
}
flush() { for k in "$@"; do echo "${best[$k]}" >>"$csv"; done; }
# (a) strong scaling
for ((r = 0; r < reps; r++)); do run start 1; run start 2; done
flush start/1 start/2
ck=$workdir/dambreak_t${later}.h5
if [ ! -s "$ck" ]; then
  echo "== preparing $ck (t = $later s, 2 ranks, untimed)" | tee -a "$log" >&2
  "$mpiexec" --oversubscribe -n 2 "$bench" -bench_until "$later" -rift_checkpoint_interval 100000000 -rift_checkpoint_file "$ck" >>"$log" 2>&1
fi
for ((r = 0; r < reps; r++)); do run later 1 -rift_restart "$ck"; run later 2 -rift_restart "$ck"; done
flush later/1 later/2
# (b) size scaling on one rank
for ((r = 0; r < reps; r++)); do for nx in 66 93 132 187; do run "size_nx$nx" 1 -rift_dambreak_nx "$nx"; done; done
flush size_nx66/1 size_nx93/1 size_nx132/1 size_nx187/1
# (c) halo volume on more ranks (once: oversubscribed times say nothing)
for np in 4 8; do if [ "$np" -le "$npmax" ]; then run "later" "$np" -rift_restart "$ck"; flush "later/$np"; fi; done

echo
awk -F, 'NR == 1 { printf "%-12s %5s %9s %10s %12s %9s %8s %8s %9s\n", "case", "ranks", "particles", "ms/step", "psps/core", "ghosts", "halo", "migrate", "imbalance"; next }
         { printf "%-12s %5d %9d %10.3f %12.3e %9d %8.4f %8.4f %9.3f\n", $1, $2, $3, $6, $7, $8, $9, $10, $11 }' "$csv"
awk -F, 'NR > 1 && $2 == 1 && ($1 == "start" || $1 == "later") { t1[$1] = $5 } NR > 1 && $2 == 2 && ($1 == "start" || $1 == "later") { t2[$1] = $5 }
         NR > 1 && $1 ~ /^size_/ { c = 1e9 / $7; if (!n++ || c < lo) lo = c; if (c > hi) hi = c }
         END { for (k in t1) if (t2[k] > 0) printf "strong scaling 1 -> 2 ranks, %s: efficiency %.1f %%\n", k, 100 * t1[k] / (2 * t2[k]);
               printf "cost per particle-step at N..8N on one rank: %.1f to %.1f ns (max/min %.3f)\n", lo, hi, hi / lo }' "$csv"
echo "wrote $csv (log: $log)"
