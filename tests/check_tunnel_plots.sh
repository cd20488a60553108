#!/usr/bin/env bash
# The tunnel plots of a short coarse run: every picture is made, the snapshots are zoomed on the region where the
# water goes and the rock breaks (narrower than half the section), and the animation has one frame per snapshot.
# Usage: check_tunnel_plots.sh EX13 PYTHON TUNNEL_PLOTS WORKDIR
set -u
exe=$1 py=$2 script=$3 work=$4
rm -rf "$work" && mkdir -p "$work/h5"
"$exe" -rift_dp 1.0 -rift_tunnel_thickness 2 -ts_max_time 0.2 -tunnel_monitor_interval 20 -tunnel_prefix "$work/t" \
  -rift_output_dir "$work/h5" -tunnel_snapshot_times 0.1 > "$work/run.log" 2>&1 || { echo "run failed"; tail -20 "$work/run.log"; exit 1; }
out=$("$py" "$script" "$work/t_monitor.csv" --summary "$work/t_summary.md" --h5dir "$work/h5" -o "$work/plots" 2>&1) || { echo "$out"; exit 1; }
echo "$out"
for f in velocity.png level.png cracks.png pt.png crackmap.png animation.gif snapshot_00.000.png snapshot_00.100.png; do
  [[ -s "$work/plots/$f" ]] || { echo "tunnel plots: FAIL (no $f)"; exit 1; }
done
read -r x0 x1 X0 X1 <<<"$(sed -n 's/.*snapshots of x \[\([-0-9.e+]*\), \([-0-9.e+]*\)\] m.*section.s x \[\([-0-9.e+]*\), \([-0-9.e+]*\)\].*/\1 \2 \3 \4/p' <<<"$out")"
frames=$("$py" -c "from PIL import Image; print(Image.open('$work/plots/animation.gif').n_frames)")
nsnap=$(ls "$work"/h5/*.h5 | wc -l)
echo "zoom x [$x0, $x1] of [$X0, $X1]; animation frames $frames, snapshots $nsnap"
"$py" -c "import sys; sys.exit(0 if ($x1 - $x0) < 0.5 * ($X1 - $X0) else 1)" || { echo "tunnel plots: FAIL (not zoomed)"; exit 1; }
[[ $frames == "$nsnap" ]] || { echo "tunnel plots: FAIL (frames)"; exit 1; }
# the run's report: one self-contained page with every picture embedded and the checks listed
rep=$("$py" "$(dirname "$script")/report.py" --summary "$work/t_summary.md" --log "$work/run.log" --images "$work/plots/*.png" "$work/plots/animation.gif" \
      --options "-rift_dp 1.0" -o "$work/plots/report.html" 2>&1) || { echo "$rep"; exit 1; }
chk=$("$py" "$(dirname "$script")/report.py" --check "$work/plots/report.html" 2>&1) || { echo "tunnel plots: FAIL ($chk)"; exit 1; }
echo "$rep"; echo "$chk"
nimg=$(ls "$work"/plots/*.png "$work"/plots/animation.gif | wc -l)
grep -q "report.py --check: $nimg embedded images, [1-9][0-9]* checks" <<<"$chk" || { echo "tunnel plots: FAIL (the report does not hold the $nimg pictures and the checks)"; exit 1; }
echo "tunnel plots: PASS"
