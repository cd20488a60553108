#!/usr/bin/env bash
# Rift rock throughput against the bare ceilings, in one run (machines are noisy: ratios only).
#
#   run_bench_rock.sh [--bench EXE] [--ceiling EXE] [--workdir DIR] [--n 265] [--hdp 1.0] [--steps 100] [--reps 3]
#
# Alternates, REPS times: the water ceiling (ceiling -phase water, the dam-break column, h/dp 1.5), the rock
# ceiling at the block's h/dp (gather, as Rift sums), bench_rock -bench_nx N -bench_ny N (contact off) and with
# -bench_contact; keeps the best of each and writes DIR/bench_rock.csv (ratios to the like-for-like ceiling).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
src=$(cd "$here/../.." && pwd)
bench="" ceiling="" workdir=$PWD n=265 hdp=1.0 steps=100 reps=3
# shellcheck source=bench_ceilings.sh
source "$here/bench_ceilings.sh"
die() { echo "run_bench_rock.sh: error: $*" >&2; exit 1; }
while [ $# -gt 0 ]; do
  case $1 in
    --bench) bench=$2; shift 2 ;;
    --workdir) workdir=$2; shift 2 ;;
    --n) n=$2; shift 2 ;;
    --hdp) hdp=$2; shift 2 ;;
    --ceiling) ceiling=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --reps) reps=$2; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown argument '$1'" ;;
  esac
done
for v in n steps reps; do [[ ${!v} =~ ^[1-9][0-9]*$ ]] || die "--$v must be a positive integer, got '${!v}'"; done
mkdir -p "$workdir"
[ -x "$bench" ] || die "bench_rock '$bench' not found: build the target bench_rock_block"
[ -n "$ceiling" ] || ceiling=$workdir/bench_ceiling
[ -x "$ceiling" ] || die "ceiling '$ceiling' not found: build the target bench_ceiling"
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" | tail -1; }
bw=0 br=0 b0=0 b1=0 N=0
log=$workdir/bench_rock.log
: >"$log"
for ((r = 1; r <= reps; r++)); do
  o=$("$ceiling" -phase water -nx 187 -ny 374 -hdp 1.5 -steps "$steps" 2>&1); echo "$o" >>"$log"; bw=$(max "$bw" "$(ceiling_rate <<<"$o")")
  o=$("$ceiling" -phase rock -n "$n" -hdp "$hdp" -mode gather -steps "$steps" 2>&1); echo "$o" >>"$log"; br=$(max "$br" "$(ceiling_rate <<<"$o")")
  o=$("$bench" -bench_nx "$n" -bench_ny "$n" -bench_steps "$steps" -rift_h_over_dp "$hdp" 2>&1); echo "$o" >>"$log"
  b0=$(max "$b0" "$(grep '^BENCH' <<<"$o" | field psps_core)"); N=$(grep '^BENCH' <<<"$o" | field particles)
  o=$("$bench" -bench_nx "$n" -bench_ny "$n" -bench_steps "$steps" -rift_h_over_dp "$hdp" -bench_contact 2>&1); echo "$o" >>"$log"
  b1=$(max "$b1" "$(grep '^BENCH' <<<"$o" | field psps_core)")
  echo "repetition $r/$reps: water ceiling $bw, rock ceiling (h/dp $hdp, gather) $br, rift rock $b0, with contact $b1 (best so far)"
done
csv=$workdir/bench_rock.csv
{
  echo "code,particles,particle_steps_per_s_per_core,ratio_over_water_ceiling,ratio_over_rock_ceiling"
  awk -v r="$bw" -v w="$bw" -v k="$br" 'BEGIN { printf "ceiling water (h/dp 1.5),69938,%.4e,%.4f,%.4f\n", r, r / w, r / k }'
  awk -v r="$br" -v w="$bw" -v k="$br" -v n="$n" -v h="$hdp" 'BEGIN { printf "ceiling rock (h/dp %s gather),%d,%.4e,%.4f,%.4f\n", h, n * n, r, r / w, r / k }'
  awk -v r="$b0" -v w="$bw" -v k="$br" -v n="$N" 'BEGIN { printf "rift_rock,%d,%.4e,%.4f,%.4f\n", n, r, r / w, r / k }'
  awk -v r="$b1" -v w="$bw" -v k="$br" -v n="$N" 'BEGIN { printf "rift_rock_contact,%d,%.4e,%.4f,%.4f\n", n, r, r / w, r / k }'
} >"$csv"
column -s, -t "$csv"
echo "machine: $(machine)"
echo "wrote $csv (log: $log)"
