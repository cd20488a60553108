#!/usr/bin/env bash
# Rift dam break throughput against the bare WCSPH speed ceiling (sphlimit).
#
#   run_bench.sh [--bench EXE] [--workdir DIR] [--sphlimit-src FILE] [--nx 187] [--warmup 20]
#                [--steps 200] [--reps 3] [--np 1] [--mpiexec mpiexec] [--cxx g++] [-- extra bench options]
#
# (a) compiles sphlimit.cpp (default ${RIFT_SHARED_DIR:-<source>/../shared}/tools/sphlimit.cpp) with
#     g++ -O3 -march=native into DIR (the build tree; refused inside the source tree);
# (b) runs `sphlimit NX 2NX 1.5 STEPS` (same block and h/dp as the dam break column) and
#     bench_dambreak alternately REPS times, keeping the best of each;
# (c) prints code, particles, particle-steps/s/core, ratio Rift/ceiling and writes DIR/bench.csv.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
src=$(cd "$here/../.." && pwd)
bench=""
workdir=$PWD
sphsrc="${RIFT_SHARED_DIR:-$src/../shared}/tools/sphlimit.cpp"
nx=187 warmup=20 steps=200 reps=3 np=1
mpiexec=${MPIEXEC:-mpiexec}
cxx=${CXX_SPHLIMIT:-g++}
extra=()

die() { echo "run_bench.sh: error: $*" >&2; exit 1; }
usage() { sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit "${1:-0}"; }

while [ $# -gt 0 ]; do
  case $1 in
    --bench) bench=$2; shift 2 ;;
    --workdir) workdir=$2; shift 2 ;;
    --sphlimit-src) sphsrc=$2; shift 2 ;;
    --nx) nx=$2; shift 2 ;;
    --warmup) warmup=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --reps) reps=$2; shift 2 ;;
    --np) np=$2; shift 2 ;;
    --mpiexec) mpiexec=$2; shift 2 ;;
    --cxx) cxx=$2; shift 2 ;;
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
    die "--workdir $workdir lies in the source tree; give a build folder (sphlimit and bench.csv must not land in the sources)" ;;
esac
mkdir -p "$workdir" || die "cannot create --workdir $workdir"
[ -n "$bench" ] || bench=$workdir/bench_dambreak
[ -x "$bench" ] || die "Rift benchmark '$bench' not found or not executable: build the target bench_dambreak or give --bench"
[ -f "$sphsrc" ] || die "sphlimit source '$sphsrc' not found: set RIFT_SHARED_DIR or give --sphlimit-src"
command -v "$cxx" >/dev/null || die "compiler '$cxx' not found (--cxx)"

# (a) the ceiling, compiled into the build tree when missing or older than its source
sphlimit=$workdir/sphlimit
if [ ! -x "$sphlimit" ] || [ "$sphsrc" -nt "$sphlimit" ]; then
  echo "compiling $sphsrc -> $sphlimit"
  "$cxx" -O3 -march=native -o "$sphlimit" "$sphsrc" || die "compiling $sphsrc failed"
fi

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
  echo "== repetition $r/$reps: sphlimit $nx $ny 1.5 $steps" | tee -a "$log"
  out=$("$sphlimit" "$nx" "$ny" 1.5 "$steps" 2>&1) || { echo "$out" >&2; die "sphlimit failed"; }
  echo "$out" | tee -a "$log"
  rate=$(sed -n 's/.*particle-steps\/s \([0-9.eE+-]*\).*/\1/p' <<<"$out" | tail -1)
  n=$(sed -n 's/^particles \([0-9]*\).*/\1/p' <<<"$out" | tail -1)
  [ -n "$rate" ] && [ -n "$n" ] || die "cannot parse the sphlimit output (see $log)"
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

# (c) table and CSV
csv=$workdir/bench.csv
{
  echo "code,particles,particle_steps_per_s_per_core,ratio_rift_over_ceiling"
  awk -v n="$sph_n" -v r="$best_sph" 'BEGIN { printf "sphlimit,%d,%.4e,%.4f\n", n, r, 1 }'
  awk -v n="$rift_w" -v r="$best_rw" -v c="$best_sph" 'BEGIN { printf "rift_water,%d,%.4e,%.4f\n", n, r, r / c }'
  awk -v n="$rift_a" -v r="$best_ra" -v c="$best_sph" 'BEGIN { printf "rift_all,%d,%.4e,%.4f\n", n, r, r / c }'
} >"$csv"
echo
echo "Dam break block ${nx}x${ny}, h/dp 1.5, $steps timed steps (Rift: $warmup warm-up, $np rank(s)); best of $reps"
awk -F, 'NR == 1 { printf "%-12s %10s %22s %18s\n", "code", "particles", "particle-steps/s/core", "ratio Rift/ceiling"; next }
         { printf "%-12s %10d %22.3e %18.3f\n", $1, $2, $3, $4 }' "$csv"
echo "neighbour-list rebuilds in Rift's timed steps: $rebuilds"
echo "wrote $csv (log: $log)"
