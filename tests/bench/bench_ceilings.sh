# Sourced by the benchmark drivers: the in-repository ceiling (tests/bench/ceiling.cxx, target bench_ceiling)
# and the figure helpers.
# ceiling_rate: the particle-steps/s a CEILING line gives; max A B, min A B (0 = unset for min)
ceiling_rate() { sed -n 's/^CEILING .* psps=\([0-9.eE+-]*\).*/\1/p' | tail -1; }
max() { awk -v a="$1" -v b="$2" 'BEGIN { print (b > a) ? b : a }'; }
min() { awk -v a="$1" -v b="$2" 'BEGIN { print (a == 0 || b < a) ? b : a }'; }
# machine: one line on the CPU and the date, for every figure a benchmark writes
machine() { echo "$(sed -n 's/^model name[^:]*: //p' /proc/cpuinfo | head -1), $(nproc) cores, $(date -u +%Y-%m-%d)"; }
