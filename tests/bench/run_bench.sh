#!/usr/bin/env bash
# Rift dam break throughput against the bare WCSPH speed ceiling (tests/bench/ceiling.cxx, -phase water).
#
#   run_bench.sh [--bench EXE] [--ceiling EXE] [--tutorial EXE] [--workdir DIR] [--nx 187] [--warmup 20]
#                [--steps 200] [--reps 3] [--np 1] [--mpiexec mpiexec] [--no-full] [-- extra bench options]
#
# (a) runs the water ceiling (the dam break column NX x 2NX, h/dp 1.5, gather) and bench_dambreak (a window of
#     STEPS steps after WARMUP) alternately REPS times, keeping the best of each;
# (b) the whole 1 s dam break at the same resolution end to end (ex2_dambreak -rift_dambreak_nx NX, its checks on),
#     once: its average rate over the whole run, as the window misses the later, slower flow (--no-full skips it);
# (c) prints code, particles, particle-steps/s/core, ratio Rift/ceiling and writes DIR/bench.csv.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
src=$(cd "$here/../.." && pwd)
bench=""
workdir=$PWD
ceiling="" tutorial="" full=1
nx=187 warmup=20 steps=200 reps=3 np=1
mpiexec=${MPIEXEC:-mpiexec}
extra=()

die() { echo "run_bench.sh: error: $*" >&2; exit 1; }
usage() { sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit "${1:-0}"; }

while [ $# -gt 0 ]; do
  case $1 in
    --bench) bench=$2; shift 2 ;;
    --workdir) workdir=$2; shift 2 ;;
    --ceiling) ceiling=$2; shift 2 ;;
    --tutorial) tutorial=$2; shift 2 ;;
    --no-full) full=0; shift ;;
    --nx) nx=$2; shift 2 ;;
    --warmup) warmup=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --reps) reps=$2; shift 2 ;;
    --np) np=$2; shift 2 ;;
    --mpiexec) mpiexec=$2; shift 2 ;;
    -h|--help) usage 0 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "run_bench.sh: unknown argument '$1'" >&2; usage 2 ;;
  esac
done
for v in nx warmup steps reps np; do
  [[ ${!v} =~ ^[1-9][0-9]*$ ]] || die "--$v must be a positive integer, got '${!v}'"
done

workdir=$(realpath -m "$workdir")
srcreal=$(realpath "$src")
case $workdir/ in
  "$srcreal"/|"$srcreal"/src/*|"$srcreal"/include/*|"$srcreal"/tests/*|"$srcreal"/tutorials/*|"$srcreal"/share/*|"$srcreal"/cmake/*|"$srcreal"/makefiles/*)
    die "--workdir $workdir lies in the source tree; give a build folder (bench.csv must not land in the sources)" ;;
esac
mkdir -p "$workdir" || die "cannot create --workdir $workdir"
[ -n "$bench" ] || bench=$workdir/bench_dambreak
[ -x "$bench" ] || die "Rift benchmark '$bench' not found or not executable: build the target bench_dambreak or give --bench"
[ -n "$ceiling" ] || ceiling=$workdir/bench_ceiling
[ -x "$ceiling" ] || die "ceiling '$ceiling' not found: build the target bench_ceiling or give --ceiling"
# shellcheck source=bench_ceilings.sh
source "$here/bench_ceilings.sh"

launch=()
if [ "$np" -gt 1 ]; then
  command -v "$mpiexec" >/dev/null || die "MPI launcher '$mpiexec' not found (--mpiexec)"
  launch=("$mpiexec" --oversubscribe -n "$np")
fi

# (b) alternate the two codes; best of each
ny=$((2 * nx))
best_sph=0 best_rw=0 best_ra=0 sph_n=0 rift_w=0 rift_a=0 rebuilds=-1
log=$workdir/bench.log
: >"$log"
for ((r = 1; r <= reps; r++)); do
  echo "== repetition $r/$reps: ceiling -phase water -nx $nx -ny $ny -hdp 1.5 -steps $steps" | tee -a "$log"
  out=$("$ceiling" -phase water -nx "$nx" -ny "$ny" -hdp 1.5 -steps "$steps" 2>&1) || { echo "$out" >&2; die "the ceiling failed"; }
  echo "$out" | tee -a "$log"
  rate=$(ceiling_rate <<<"$out")
  n=$(sed -n 's/^CEILING .* particles=\([0-9]*\).*/\1/p' <<<"$out" | tail -1)
  [ -n "$rate" ] && [ -n "$n" ] || die "cannot parse the ceiling output (see $log)"
  sph_n=$n
  best_sph=$(awk -v a="$best_sph" -v b="$rate" 'BEGIN { print (b > a) ? b : a }')

  cmd=("${launch[@]}" "$bench" -rift_dambreak_nx "$nx" -bench_warmup "$warmup" -bench_steps "$steps" "${extra[@]}")
  echo "== repetition $r/$reps: ${cmd[*]}" | tee -a "$log"
  out=$("${cmd[@]}" 2>&1) || { echo "$out" >&2; die "bench_dambreak failed: ${cmd[*]}"; }
  echo "$out" | tee -a "$log"
  line=$(grep '^BENCH code=rift' <<<"$out" | tail -1) || die "no BENCH line in the bench_dambreak output (see $log)"
  field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<"$line"; }
  rift_w=$(field water) rift_a=$(field all)
  rw=$(field water_psps_core) ra=$(field all_psps_core)
  if awk -v a="$best_rw" -v b="$rw" 'BEGIN { exit !(b > a) }'; then
    best_rw=$rw best_ra=$ra rebuilds=$(field rebuilds)
  fi
done

# (b) the whole run
full_rate=0 full_n=0 full_steps=0 full_wall=0
if [ "$full" = 1 ]; then
  [ -n "$tutorial" ] || tutorial=$(dirname "$workdir")/tutorials/ex2_dambreak
  [ -x "$tutorial" ] || die "ex2_dambreak '$tutorial' not found: build it or give --tutorial (or --no-full)"
  # to t = 1 s, not the tutorial's 1.5 s: later, splash over the far wall leaves the fixed domain at this
  # resolution (nx 94 at 1.40 s), which stops the run until open boundaries exist
  cmd=("${launch[@]}" "$tutorial" -rift_dambreak_nx "$nx" -ts_max_time 1 -dambreak_prefix "$workdir/bench_full")
  echo "== the whole 1 s run: ${cmd[*]}" | tee -a "$log"
  out=$("${cmd[@]}" 2>&1) || { echo "$out" >&2; die "the whole run failed: ${cmd[*]}"; }
  echo "$out" >>"$log"
  line=$(grep '^RESULT' <<<"$out" | tail -1) || die "no RESULT line in the ex2_dambreak output (see $log)"
  full_n=$(sed -n 's/.* particles=\([0-9]*\).*/\1/p' <<<"$line") full_steps=$(sed -n 's/.* steps=\([0-9]*\).*/\1/p' <<<"$line") full_wall=$(sed -n 's/.* wall=\([0-9.]*\).*/\1/p' <<<"$line")
  full_rate=$(awk -v n="$full_n" -v s="$full_steps" -v w="$full_wall" -v p="$np" 'BEGIN { print n * s / w / p }')
fi

# (c) table and CSV
csv=$workdir/bench.csv
{
  echo "code,particles,particle_steps_per_s_per_core,ratio_rift_over_ceiling"
  awk -v n="$sph_n" -v r="$best_sph" 'BEGIN { printf "ceiling_water,%d,%.4e,%.4f\n", n, r, 1 }'
  awk -v n="$rift_w" -v r="$best_rw" -v c="$best_sph" 'BEGIN { printf "rift_water,%d,%.4e,%.4f\n", n, r, r / c }'
  awk -v n="$rift_a" -v r="$best_ra" -v c="$best_sph" 'BEGIN { printf "rift_all,%d,%.4e,%.4f\n", n, r, r / c }'
  [ "$full" = 1 ] && awk -v n="$full_n" -v r="$full_rate" -v c="$best_sph" 'BEGIN { printf "rift_whole_1s_run,%d,%.4e,%.4f\n", n, r, r / c }'
} >"$csv"
echo
echo "Dam break block ${nx}x${ny}, h/dp 1.5, $steps timed steps (Rift: $warmup warm-up, $np rank(s)); best of $reps"
awk -F, 'NR == 1 { printf "%-12s %10s %22s %18s\n", "code", "particles", "particle-steps/s/core", "ratio Rift/ceiling"; next }
         { printf "%-12s %10d %22.3e %18.3f\n", $1, $2, $3, $4 }' "$csv"
echo "neighbour-list rebuilds in Rift's timed steps: $rebuilds"
[ "$full" = 1 ] && echo "whole 1 s run: $full_steps steps in $full_wall s (all particles, $np rank(s)): its average rate is the rift_whole_1s_run row"
echo "machine: $(machine)"
echo "wrote $csv (log: $log)"
