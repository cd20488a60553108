#!/bin/bash
# Checkpoint files that must be refused with a clear error: truncated, foreign (text), an HDF5
# file that is not a checkpoint, a checkpoint of another scene, a missing file.  Also: the
# checkpoint is complete under its name and no temporary file is left behind; a restarted run
# continues its CSV monitors and its output series.
# Usage: check_restart.sh EX1_TANK WORKDIR
set -u
exe=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail=0
"$exe" -rift_tank_nh 10 -ts_max_steps 20 -rift_checkpoint_interval 10 -rift_checkpoint_file "$work/ck.h5" \
  -rift_output_dir "$work/out" > "$work/write.log" 2>&1 || { echo "writing the checkpoint failed"; cat "$work/write.log"; exit 1; }
[[ -s $work/ck.h5 ]] || { echo "FAIL: no checkpoint $work/ck.h5"; exit 1; }
if ls -a "$work" | grep -q '\.tmp$'; then echo "FAIL: a temporary checkpoint file was left behind"; fail=1; else echo "no temporary file left: PASS"; fi
size=$(stat -c %s "$work/ck.h5")
head -c $((size / 2)) "$work/ck.h5" > "$work/truncated.h5"
echo "not a checkpoint" > "$work/foreign.h5"
expect() { # name regex args...
  local name=$1 re=$2; shift 2
  "$exe" "$@" > "$work/$name.log" 2>&1
  local rc=$?
  if [[ $rc -eq 0 ]]; then echo "$name: run succeeded, expected an error: FAIL"; fail=1; return; fi
  if ! grep -q "PETSC ERROR" "$work/$name.log"; then echo "$name: exit $rc without a PETSc error (crash?): FAIL"; fail=1; return; fi
  if ! grep -q -- "$re" "$work/$name.log"; then echo "$name: message lacks '$re': FAIL"; grep -m3 "PETSC ERROR" "$work/$name.log"; fail=1; return; fi
  echo "$name: $(grep -m1 -o -- "$re.*" "$work/$name.log" | cut -c1-100): PASS"
}
expect truncated "truncated or damaged" -rift_tank_nh 10 -rift_restart "$work/truncated.h5"
expect foreign "is not an HDF5 file" -rift_tank_nh 10 -rift_restart "$work/foreign.h5"
expect not_checkpoint "not a Rift checkpoint" -rift_tank_nh 10 -rift_restart "$(ls "$work"/out/*.h5 | head -1)"
expect other_scene "was written for scene 'tank'" -rift_tank_nh 12 -rift_restart "$work/ck.h5"
expect missing "Cannot read restart file" -rift_tank_nh 10 -rift_restart "$work/none.h5"
# the good checkpoint restarts and continues from step 10 (the last checkpoint was at step 20)
"$exe" -rift_tank_nh 10 -ts_max_steps 30 -rift_restart "$work/ck.h5" > "$work/good.log" 2>&1 \
  && echo "good checkpoint restarts: PASS" || { echo "good checkpoint restarts: FAIL"; tail -5 "$work/good.log"; fail=1; }
# a run interrupted after 150 steps and restarted continues its energy CSV and its output series:
# the CSV is byte for byte the uninterrupted run's, the XDMF index lists the same steps
common=(-rift_tank_nh 10 -ts_max_time 0.2 -rift_output_interval 0.05)
"$exe" "${common[@]}" -rift_output_dir "$work/full" -rift_monitor_energy "$work/full.csv" > "$work/full.log" 2>&1
"$exe" "${common[@]}" -ts_max_steps 150 -rift_output_dir "$work/part" -rift_monitor_energy "$work/part.csv" -rift_checkpoint_interval 150 -rift_checkpoint_file "$work/ck150.h5" > "$work/part1.log" 2>&1
"$exe" "${common[@]}" -rift_output_dir "$work/part" -rift_monitor_energy "$work/part.csv" -rift_restart "$work/ck150.h5" > "$work/part2.log" 2>&1
if cmp -s "$work/full.csv" "$work/part.csv"; then echo "energy CSV continues across the restart, identical to the uninterrupted run: PASS"; else echo "energy CSV after restart differs: FAIL"; fail=1; fi
nf=$(grep -c '<Grid Name="step' "$work/full/tank.xmf"); np=$(grep -c '<Grid Name="step' "$work/part/tank.xmf")
if [[ $nf -eq $np && $nf -gt 1 ]]; then echo "output index lists $np steps after the restart, as the uninterrupted run: PASS"; else echo "output index: $np steps vs $nf: FAIL"; fail=1; fi
[[ $fail -eq 0 ]] && echo "restart checks: PASS" || { echo "restart checks: FAIL"; exit 1; }
