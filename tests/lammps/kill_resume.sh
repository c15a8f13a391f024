#!/usr/bin/env bash
# FixJam.ResumeAfterKill9: a jam run killed with SIGKILL and resumed from its newest restart file
# ends with the same CSV rows and JSON results, to the last digit, as the run that was never
# stopped. Kill points: inside a consolidation relaxation, inside an expansion relaxation, and
# right after a restart file was renamed into place (between steps). One rank, where the resumed
# atom order is the written one; the comparison is byte for byte.
#   kill_resume.sh LMP TEST_DIR POTENTIALS WORK_DIR
set -uo pipefail
lmp=$1 tests=$2 shapes=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
args() { echo -in "$tests/$1" -var shapes "$shapes" -var name "$2" -log none -screen none -nocite; }

"$lmp" $(args in.kill_resume full) || { echo "FAIL: the uninterrupted run failed"; exit 1; }
[ -s full.json ] || { echo "FAIL: the uninterrupted run wrote no results"; exit 1; }
echo "uninterrupted: $(($(wc -l < full.csv) - 1)) states"

# data rows of a run's CSV (0 while the file is missing or being rewritten)
rows() { local n; n=$(grep -c . "$1.csv" 2>/dev/null); echo $(( ${n:-1} > 1 ? n - 1 : 0 )); }
# wait_for NAME CONDITION: poll (5 ms) until CONDITION holds for the run's outputs, at most 60 s
wait_for() {
  local name=$1 cond=$2
  for _ in $(seq 12000); do
    case $cond in
      consolidating) [ "$(rows "$name")" -ge 3 ] && tail -1 "$name.csv" | grep -q '^consolidate,' && return 0 ;;
      expanding) local n; n=$(grep -c '^expand,' "$name.csv" 2>/dev/null); [ "${n:-0}" -ge 3 ] && return 0 ;;
      restart_written) [ "$(rows "$name")" -ge 5 ] && [ -f "$name.restart" ] && [ "$name.restart" -nt "$name.csv" ] && return 0 ;;
    esac
    sleep 0.005
  done
  return 1
}

failed=0
for point in consolidating expanding restart_written; do
  name=killed_$point
  # started directly (not in a function's subshell), so that $! is LAMMPS itself and the kill hits it
  "$lmp" $(args in.kill_resume "$name") & pid=$!
  if ! wait_for "$name" "$point"; then echo "FAIL: $point never seen"; kill -9 $pid; failed=1; continue; fi
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
  status=$?
  at=$(rows "$name")
  if [ $status -ne 137 ] || [ -f "$name.json" ]; then
    echo "FAIL: $point: the run was not killed (exit status $status)"; failed=1; continue
  fi
  "$lmp" $(args in.kill_resume_continue "$name") || { echo "FAIL: $point: the resumed run failed"; failed=1; continue; }
  if cmp -s full.csv "$name.csv" && cmp -s full.json "$name.json"; then
    echo "killed $point (after $at states), resumed: CSV and JSON identical ok"
  else
    echo "FAIL: killed $point (after $at states): resumed results differ"; diff full.json "$name.json" || true; failed=1
  fi
done
exit $failed
