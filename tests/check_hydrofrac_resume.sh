#!/usr/bin/env bash
# The flaw-pressure study driver resumes and shows progress: a run whose last attempt had the same command and ended
# well is read back from its output.log, not run again; --force runs it again; the run's progress line reaches the
# terminal.  The "solver" is a stand-in script that prints a progress line on standard error and ex10's RESULT line,
# so only the driver's bookkeeping is tested; the study's report.html is written beside its tables.  Usage: check_hydrofrac_resume.sh PYTHON SCRIPT WORKDIR
set -u
py=$1 script=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cat > "$work/fake_ex10" <<'EOS'
#!/bin/sh
echo "progress fake: t 0.01 s" >&2
echo "RESULT P=4e+06 E=6.1e+09 ucs=1.76e+07 tensile=3 shear=4 rock=100 water=10 steps=5 t=0.01 wall=0.1 dp=0.0016 hdp=0.875 c=2.5e+07 Rt=1.9e+07 Emat=6.3e+09"
EOS
chmod +x "$work/fake_ex10"
run() { "$py" "$script" pressures --exe "$work/fake_ex10" --outdir "$work/out" --pressures 4 --no-plot "$@" 2>&1; }
first=$(run); second=$(run); third=$(run --force)
n1=$(grep -c "read back" <<<"$first"); n2=$(grep -c "read back" <<<"$second"); n3=$(grep -c "read back" <<<"$third")
p1=$(grep -c "^  progress fake" <<<"$first")
echo "read back: first run $n1, same command $n2, --force $n3 (of 1 run); progress lines shown in the first: $p1"
rep=no; grep -q "Rift flawed sample: the flaw-pressure study" "$work/out/report.html" 2>/dev/null && grep -q "17.60" "$work/out/report.html" && rep=yes
echo "report.html beside the tables, with the table: $rep"
[[ $n1 == 0 && $n2 == 1 && $n3 == 0 && $p1 == 1 && $rep == yes ]] && grep -q "| 4 | 17.60 |" "$work/out/hydrofrac.md" && { echo "hydrofrac resume: PASS"; exit 0; }
echo "hydrofrac resume: FAIL"; echo "$first"; echo "$second"; exit 1
