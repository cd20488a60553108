#!/usr/bin/env bash
# The Table 3 study driver resumes: a case whose last run had the same command and ended well is skipped, a case
# whose command changed runs again, and --force reruns everything.  The "solver" is /bin/true (exit 0, no output),
# so only the driver's bookkeeping is tested.  Usage: check_study_resume.sh PYTHON SCRIPT WORKDIR
set -u
py=$1 script=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
run() { "$py" "$script" run /bin/true "$work" --only I --dp 0.5 "$@" 2>&1; }
first=$(run); second=$(run); third=$(run --tmax 1); fourth=$(run --tmax 1 --force)
n1=$(grep -c "skipped" <<<"$first"); n2=$(grep -c "skipped" <<<"$second"); n3=$(grep -c "skipped" <<<"$third"); n4=$(grep -c "skipped" <<<"$fourth")
echo "skipped: first run $n1, same command $n2, other --tmax $n3, --force $n4 (of 4 cases)"
[[ $n1 == 0 && $n2 == 4 && $n3 == 0 && $n4 == 0 ]] && { echo "study resume: PASS"; exit 0; }
echo "study resume: FAIL"; echo "$second"; exit 1
