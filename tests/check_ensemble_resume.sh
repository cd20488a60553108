#!/usr/bin/env bash
# The UCS ensemble driver resumes (share/rift/hydrofrac_ensemble.py, docs/flaws.md): a run whose record holds the same
# command is read back, not run again; a failed run leaves no record and is run again; --force reruns everything;
# the tables are the same whether the runs were read back or run.  The "solver" is a stand-in that prints ex10's
# RESULT line (UCS from the seed and the pressure), counts its calls, and fails once for one seed when told to.
# Usage: check_ensemble_resume.sh PYTHON SCRIPT WORKDIR
set -u
py=$1 script=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cat > "$work/fake_ex10" <<EOS
#!/bin/sh
echo x >> "$work/calls"
P=0 seed=0
while [ \$# -gt 0 ]; do case \$1 in -rift_hydrofrac_pressure) P=\$2;; -rift_hydrofrac_seed) seed=\$2;; esac; shift; done
if [ -f "$work/fail_seed" ] && [ "\$seed" = "\$(cat "$work/fail_seed")" ]; then rm -f "$work/fail_seed"; echo "fake crash" >&2; exit 3; fi
if [ -f "$work/fail_8" ] && [ "\$P" = "8000000.0" ]; then echo "fake breakdown" >&2; exit 3; fi
ucs=\$(awk -v s=\$seed -v P=\$P 'BEGIN { printf "%.6e", 2.5e7 - 0.8 * P + 1e5 * s }')
echo "RESULT P=\$P E=6e+09 ucs=\$ucs tensile=3 shear=4 pstart=\$P tpre=1e-3 steps=5"
EOS
chmod +x "$work/fake_ex10"
calls() { [ -f "$work/calls" ] && wc -l < "$work/calls" || echo 0; }
run() { "$py" "$script" --exe "$work/fake_ex10" --out "$work/out" --pressures 0,4e6 --speeds 0.5 --seeds 2 -j 1 "$@" > "$work/last.log" 2>&1; }
echo 2 > "$work/fail_seed"                      # the first ensemble: seed 2 crashes once (the first of its two runs)
run; c1=$(calls); t1=$(cat "$work/out/ensemble.md")
run; c2=$(calls); cp "$work/out/ensemble.csv" "$work/resumed.csv"; t2=$(cat "$work/out/ensemble.md")
run --force; c3=$(calls)
rm -f "$work/out/runs/P0_v0.5_s1.json"; run; c4=$(calls)
n1=$c1 n2=$((c2 - c1)) n3=$((c3 - c2)) n4=$((c4 - c3))
echo "solver calls: first ensemble $n1 (4 runs, one crashed), again $n2 (the crashed one), --force $n3, one record removed $n4"
# every column but wall_s (a measured time) must be the same
figures() { cut -d, -f1-10,12- "$1"; }
same=no; head -n 1 "$work/out/ensemble.csv" | grep -q ",steps,wall_s,checks," && cmp -s <(figures "$work/resumed.csv") <(figures "$work/out/ensemble.csv") && same=yes
echo "the table from read-back records equals the one from runs (but the wall times): $same"
grep -q "| 0.5 | 0 | 1 |" <<< "$t1" && f1=yes || f1=no
echo "the first table has one run at 0 MPa (the other crashed): $f1"
# a pressure where every run fails (the sample breaks down in the pre-stage): its row says so, the drop is taken to the
# highest pressure where runs ended, and no NaN reaches the table
touch "$work/fail_8"; run --pressures 0,4e6,8e6; t5=$(cat "$work/out/ensemble.md")
grep -q "| 0.5 | 8 | 0 | no run ended |" <<< "$t5" && grep -q "UCS drop from P = 0 to 4 MPa 3.20 MPa.*no run ended at P = 8 MPa" <<< "$t5" && ! grep -qi "nan" <<< "$t5" && f5=yes || f5=no
echo "a pressure where every run failed: its own row, the drop to 4 MPa, no NaN: $f5"
[[ $n1 == 4 && $n2 == 1 && $n3 == 4 && $n4 == 1 && $same == yes && $f1 == yes && $f5 == yes ]] && grep -q "| 0.5 | 0 | 2 |" <<< "$t2" && { echo "ensemble resume: PASS"; exit 0; }
echo "ensemble resume: FAIL"; cat "$work/last.log"; exit 1
