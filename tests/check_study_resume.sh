#!/usr/bin/env bash
# The Table 3 study driver resumes: a case whose last run had the same command and ended well is skipped, a case
# whose command changed runs again, and --force reruns everything.  The "solver" is /bin/true (exit 0, no output),
# so only the driver's bookkeeping is tested.  Then a case interrupted after its checkpoint continues from it: a
# stand-in solver writes the file named by -rift_checkpoint_file and fails the first time; the second run must be
# given -rift_restart with that file (and succeeds), a third is skipped.  Usage: check_study_resume.sh PYTHON SCRIPT WORKDIR
set -u
py=$1 script=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
run() { "$py" "$script" run /bin/true "$work" --only I --dp 0.5 "$@" 2>&1; }
first=$(run); second=$(run); third=$(run --tmax 1); fourth=$(run --tmax 1 --force)
n1=$(grep -c "skipped" <<<"$first"); n2=$(grep -c "skipped" <<<"$second"); n3=$(grep -c "skipped" <<<"$third"); n4=$(grep -c "skipped" <<<"$fourth")
echo "skipped: first run $n1, same command $n2, other --tmax $n3, --force $n4 (of 4 cases)"
ok=1
[[ $n1 == 0 && $n2 == 4 && $n3 == 0 && $n4 == 0 ]] || { ok=0; echo "$second"; }
cat > "$work/fake_ex13" <<'EOS'
#!/bin/bash
# stand-in for ex13_tunnel: writes its checkpoint; fails unless it was told to restart from it
ck=; restart=
while [[ $# -gt 0 ]]; do
  case $1 in -rift_checkpoint_file) ck=$2; shift ;; -rift_restart) restart=$2; shift ;; esac; shift
done
echo checkpoint > "$ck"
[[ -n $restart && $restart == "$ck" ]] && { echo "restarted from $restart"; exit 0; }
exit 3
EOS
chmod +x "$work/fake_ex13"
crun() { "$py" "$script" run "$work/fake_ex13" "$work/ck" --only I --dp 0.5 "$@" 2>&1; }
c1=$(crun); c2=$(crun); c3=$(crun)
m1=$(grep -c "failed" <<<"$c1"); m2=$(grep -c "continued from its checkpoint" <<<"$c2"); m3=$(grep -c "skipped" <<<"$c3")
echo "interrupted: first run failed $m1, second continued from its checkpoint $m2, third skipped $m3 (of 4 cases)"
[[ $m1 == 4 && $m2 == 4 && $m3 == 4 ]] || { ok=0; echo "$c2"; }
[[ $ok == 1 ]] && { echo "study resume: PASS"; exit 0; }
echo "study resume: FAIL"; exit 1
