#!/usr/bin/env bash
# The karst tunnel at the paper's resolution (dp 0.2 m), end to end, against ceilings measured in the same run.
#
#   run_bench_tunnel.sh [--bench EXE] [--tutorial EXE] [--ceiling EXE] [--workdir DIR] [--steps 50] [--reps 3]
#                       [--full-reps 1] [--no-full] [--full-ranks "1 2"] [--args "..."] [--tmax 2]
#
# (a) windows, alternating REPS times, best of each: the water ceiling (ceiling -phase water, h/dp 1.5), the rock
#     ceiling like for like (ceiling -phase rock at the tunnel's rock h/dp, gather, as Rift sums; and symmetric,
#     for information), bench_tunnel (STEPS steps from the start) on 1 and on 2 ranks;
# (b) the full run: ex13_tunnel (R 6, D 1, K 1, cracking, inrush, monitors every 20 steps) to TMAX on each of
#     FULL_RANKS, FULL_REPS times alternating, best of each, timed end to end (start-up included); the 2-rank run
#     carries -log_view, from which the table of core-nanoseconds per particle-step by event is made;
# (c) DIR/bench_tunnel.csv, DIR/bench_tunnel_events.csv, and as the last line
#     RESULT tunnel_full_2s_wall_s=<s> ranks=2 particles=<n> steps=<n> rock_ratio=<r> water_ceiling_psps=<p>
#     where rock_ratio is the full 2-rank run's particle-steps per second per core over the like-for-like rock
#     ceiling of the same run.  ARGS go to bench_tunnel and ex13_tunnel (e.g. "-rift_dp 0.5").  MPIEXEC from the
#     environment.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bench="" tutorial="" ceiling="" workdir=$PWD steps=50 reps=3 fullreps=1 full=1 fullranks="1 2" args="" tmax=2
mpiexec=${MPIEXEC:-mpiexec}
# shellcheck source=bench_ceilings.sh
source "$here/bench_ceilings.sh"
die() { echo "run_bench_tunnel.sh: error: $*" >&2; exit 1; }
while [ $# -gt 0 ]; do
  case $1 in
    --bench) bench=$2; shift 2 ;;
    --tutorial) tutorial=$2; shift 2 ;;
    --ceiling) ceiling=$2; shift 2 ;;
    --workdir) workdir=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --reps) reps=$2; shift 2 ;;
    --full-reps) fullreps=$2; shift 2 ;;
    --full-ranks) fullranks=$2; shift 2 ;;
    --no-full) full=0; shift ;;
    --args) args=$2; shift 2 ;;
    --tmax) tmax=$2; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown argument '$1'" ;;
  esac
done
for v in steps reps fullreps; do [[ ${!v} =~ ^[1-9][0-9]*$ ]] || die "--$v must be a positive integer, got '${!v}'"; done
mkdir -p "$workdir"
[ -x "$bench" ] || die "bench_tunnel '$bench' not found: build the target bench_tunnel"
[ -n "$ceiling" ] || ceiling=$workdir/bench_ceiling
[ -x "$ceiling" ] || die "ceiling '$ceiling' not found: build the target bench_ceiling"
[ "$full" = 0 ] || [ -x "$tutorial" ] || die "ex13_tunnel '$tutorial' not found: build it, give --tutorial, or --no-full"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
field() { grep "^$1" | sed -n "s/.* $2=\([^ ]*\).*/\1/p" | tail -1; }
log=$workdir/bench_tunnel.log
: >"$log"
# shellcheck disable=SC2086
hrock=$("$bench" -bench_steps 1 -bench_warmup 0 -bench_info $args 2>&1 | field BENCHINFO hdp_rock) || true
[ -n "$hrock" ] || die "cannot read the tunnel's rock h/dp from bench_tunnel -bench_info (see $log)"
echo "tunnel rock h/dp $hrock; machine: $(machine)" | tee -a "$log"

# (a) windows
bw=0 br=0 bs=0 r1=0 r2=0 N=0 dt=0
# shellcheck disable=SC2086
for ((r = 1; r <= reps; r++)); do
  o=$("$ceiling" -phase water -nx 187 -ny 374 -hdp 1.5 -steps 100 2>&1); echo "$o" >>"$log"; bw=$(max "$bw" "$(ceiling_rate <<<"$o")")
  o=$("$ceiling" -phase rock -n 265 -hdp "$hrock" -mode gather -steps 100 2>&1); echo "$o" >>"$log"; br=$(max "$br" "$(ceiling_rate <<<"$o")")
  o=$("$ceiling" -phase rock -n 265 -hdp "$hrock" -mode symmetric -steps 100 2>&1); echo "$o" >>"$log"; bs=$(max "$bs" "$(ceiling_rate <<<"$o")")
  o=$("$bench" -bench_steps "$steps" $args 2>&1); echo "$o" >>"$log"
  r1=$(max "$r1" "$(field BENCH psps_core <<<"$o")"); N=$(field BENCH particles <<<"$o"); dt=$(field BENCH dt <<<"$o")
  o=$("$mpiexec" --oversubscribe -n 2 "$bench" -bench_steps "$steps" $args 2>&1); echo "$o" >>"$log"
  r2=$(max "$r2" "$(field BENCH psps_core <<<"$o")")
  echo "window $r/$reps: ceilings water $bw, rock $br (gather) $bs (symmetric); tunnel 1 rank $r1, 2 ranks $r2 per core (best so far)"
done

# (b) full runs
declare -A fw fs
for n in $fullranks; do fw[$n]=0; fs[$n]=0; done
if [ "$full" = 1 ]; then
  for ((r = 1; r <= fullreps; r++)); do
    for n in $fullranks; do
      lv=""
      [ "$n" = 2 ] && lv="-log_view :$workdir/bench_tunnel_full_logview.txt"
      launch=("$tutorial")
      [ "$n" -gt 1 ] && launch=("$mpiexec" --oversubscribe -n "$n" "$tutorial")
      t0=$(date +%s.%N)
      # shellcheck disable=SC2086
      o=$("${launch[@]}" -rift_dp 0.2 -ts_max_time "$tmax" -tunnel_monitor_interval 20 -tunnel_prefix "$workdir/bench_full_np$n" $args $lv 2>&1) || { echo "$o" >>"$log"; die "the full run on $n rank(s) failed (see $log)"; }
      t1=$(date +%s.%N)
      echo "$o" >>"$log"
      w=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
      fw[$n]=$(min "${fw[$n]}" "$w"); fs[$n]=$(sed -n 's/^RESULT steps \([0-9]*\).*/\1/p' <<<"$o" | tail -1)
      echo "full run $r/$fullreps on $n rank(s): $w s end to end, ${fs[$n]} steps (best ${fw[$n]} s)"
    done
  done
fi

# (c) tables
csv=$workdir/bench_tunnel.csv
{
  echo "code,ranks,particles,particle_steps_per_s_per_core,ratio_over_rock_ceiling,ratio_over_water_ceiling,wall_s,steps"
  awk -v r="$bw" -v k="$br" 'BEGIN { printf "ceiling water (h/dp 1.5 gather),1,69938,%.4e,%.4f,1,,\n", r, r / k }'
  awk -v r="$br" -v w="$bw" -v h="$hrock" 'BEGIN { printf "ceiling rock (h/dp %s gather),1,70225,%.4e,1,%.4f,,\n", h, r, r / w }'
  awk -v r="$bs" -v k="$br" -v w="$bw" -v h="$hrock" 'BEGIN { printf "ceiling rock (h/dp %s symmetric),1,70225,%.4e,%.4f,%.4f,,\n", h, r, r / k, r / w }'
  awk -v r="$r1" -v k="$br" -v w="$bw" -v n="$N" -v s="$steps" 'BEGIN { printf "tunnel window (%d steps from the start),1,%d,%.4e,%.4f,%.4f,,\n", s, n, r, r / k, r / w }'
  awk -v r="$r2" -v k="$br" -v w="$bw" -v n="$N" -v s="$steps" 'BEGIN { printf "tunnel window (%d steps from the start),2,%d,%.4e,%.4f,%.4f,,\n", s, n, r, r / k, r / w }'
  if [ "$full" = 1 ]; then
    for n in $fullranks; do
      awk -v p="$n" -v N="$N" -v st="${fs[$n]}" -v wt="${fw[$n]}" -v k="$br" -v w="$bw" -v T="$tmax" 'BEGIN { r = N * st / wt / p; printf "tunnel full %g s run (end to end),%d,%d,%.4e,%.4f,%.4f,%.1f,%d\n", T, p, N, r, r / k, r / w, wt, st }'
    done
  fi
} >"$csv"
column -s, -t "$csv"
if [ "$full" = 1 ] && [ -f "$workdir/bench_tunnel_full_logview.txt" ]; then
  ev=$workdir/bench_tunnel_events.csv
  awk -v N="$N" -v st="${fs[2]:-0}" 'BEGIN { print "event,count,max_time_s,core_ns_per_particle_step" }
    /^Rift[A-Za-z]* +[0-9]+ / || /^TSStep / || /^SFBcast(Begin|End) / { if (st > 0) printf "%s,%d,%.4e,%.2f\n", $1, $2, $4, $4 * 2 / (N * st) * 1e9 }' \
    "$workdir/bench_tunnel_full_logview.txt" >"$ev"
  echo "full 2-rank run by event (core-ns per particle-step = max time x 2 ranks / particle-steps):"
  column -s, -t "$ev"
fi
echo "machine: $(machine); log: $log"
if [ "$full" = 1 ] && [ -n "${fs[2]:-}" ]; then
  awk -v wt="${fw[2]}" -v N="$N" -v st="${fs[2]}" -v k="$br" -v w="$bw" 'BEGIN { printf "RESULT tunnel_full_2s_wall_s=%.1f ranks=2 particles=%d steps=%d rock_ratio=%.4f water_ceiling_psps=%.4e\n", wt, N, st, N * st / wt / 2 / k, w }'
fi
