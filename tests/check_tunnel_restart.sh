#!/usr/bin/env bash
# ex13_tunnel interrupted after a checkpoint and restarted (-rift_restart) continues its monitor CSV and its
# history: the CSV and the hazard summary equal the uninterrupted run's, with the checkpoint at a sampling step and
# between two.  Usage: check_tunnel_restart.sh EX13 WORKDIR
set -u
exe=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
A=(-rift_dp 1 -rift_tunnel_thickness 2 -ts_max_time 0.15)
"$exe" "${A[@]}" -tunnel_prefix full > full.log 2>&1 || { echo "uninterrupted run failed"; tail -5 full.log; exit 1; }
ok=1
for n in 200 205; do
  rm -f part_* ck.h5
  "$exe" "${A[@]}" -ts_max_steps $n -rift_checkpoint_interval $n -rift_checkpoint_file ck.h5 -tunnel_prefix part > part1_$n.log 2>&1
  "$exe" "${A[@]}" -rift_restart ck.h5 -tunnel_prefix part > part2_$n.log 2>&1 || { echo "restart at step $n failed"; tail -5 part2_$n.log; ok=0; continue; }
  same_csv=no; cmp -s full_monitor.csv part_monitor.csv && same_csv=yes
  same_sum=no; diff -q <(grep -v "wall\|RESULT" full_summary.md) <(grep -v "wall\|RESULT" part_summary.md) > /dev/null && same_sum=yes
  echo "checkpoint at step $n: monitor CSV the same ($(($(wc -l < part_monitor.csv) - 1)) samples): $same_csv; hazard summary the same: $same_sum"
  [[ $same_csv == yes && $same_sum == yes ]] || ok=0
done
[[ $ok == 1 ]] && { echo "tunnel restart: PASS"; exit 0; }
echo "tunnel restart: FAIL"; exit 1
