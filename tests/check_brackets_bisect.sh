#!/usr/bin/env bash
# The strength bisection of share/rift/tunnel_brackets.py (docs/strength.md) on a stand-in solver whose section fails
# (a broken particle at the first monitor sample) for S below 0.025 and holds above: the bisection must end with a
# bracket of relative width at most --tol around 0.025, stop the failing runs at their first crack (the stand-in
# then sleeps for a minute and notes it was not stopped), and reuse every run on a second call.  Usage: check_brackets_bisect.sh PYTHON SCRIPT WORKDIR
set -u
py=$1 script=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cat > "$work/fake_ex13" <<'EOS'
#!/bin/bash
S=1; pre=; relax=
while [[ $# -gt 0 ]]; do
  case $1 in -rift_tunnel_strength_scale) S=$2; shift ;; -tunnel_prefix) pre=$2; shift ;; -rift_relax_file) relax=$2; shift ;; esac; shift
done
[[ -f $relax ]] || { echo relaxed > "$relax"; exit 0; }
echo "$S" >> "$(dirname "$pre")/calls.txt"
if awk -v s="$S" 'BEGIN { exit !(s < 0.025) }'; then
  printf 't,tensile,shear\n0,0,0\n0.004,3,1\n' > "${pre}_monitor.csv"
  sleep 60
  echo "$S" >> "$(dirname "$pre")/not_stopped.txt"  # reached only if the driver did not stop this run
  exit 0
fi
printf 'cracks: 0 tensile, 0 shear\nclosest to failure (failure index, 1 = failure): 0.97 at 0.1 s in all free rock, 0.9 at 0.1 s in the wall above the crown\n0 steps in 1.0 s wall time on 1 rank.\n' > "${pre}_summary.md"
EOS
chmod +x "$work/fake_ex13"
out=$("$py" "$script" bisect "$work/fake_ex13" "$work/runs" --D 1 --K 0.8 --lo 0.02 --hi 0.04 --tol 0.02 --tmax 0.5 --stop-at-crack 2>&1)
n1=$(wc -l < "$work/runs/calls.txt")
again=$("$py" "$script" bisect "$work/fake_ex13" "$work/runs" --D 1 --K 0.8 --lo 0.02 --hi 0.04 --tol 0.02 --tmax 0.5 --stop-at-crack 2>&1)
n2=$(wc -l < "$work/runs/calls.txt")
echo "$out" | tail -3
res=$(grep "^RESULT" <<<"$out")
nlate=$(cat "$work/runs/not_stopped.txt" 2>/dev/null | wc -l)
echo "runs: $n1, of them not stopped at their crack: $nlate; the second call ran $((n2 - n1)) more"
awk -v r="$res" -v n1="$n1" -v n2="$n2" -v nlate="$nlate" 'BEGIN {
  n = split(r, a, /[ =]/); for (i = 1; i < n; i++) v[a[i]] = a[i + 1]
  lo = v["S_fail"] + 0; hi = v["S_hold"] + 0
  if (lo <= 0 || hi <= 0) { print "no RESULT line"; print "brackets bisect: FAIL"; exit 1 }
  ok = lo < 0.025 && hi >= 0.025 && hi / lo <= 1.02 && n2 == n1 && nlate == 0
  printf "bracket (%g, %g]: contains 0.025 %s, width %.4f (at most 1.02)\n", lo, hi, (lo < 0.025 && hi >= 0.025) ? "yes" : "no", hi / lo
  print ok ? "brackets bisect: PASS" : "brackets bisect: FAIL"; exit !ok }'
