#!/usr/bin/env bash
# fjcalibrate on a cheap 1,000-sphere periodic cell:
#  (1) round trip: E and nu made by known local parameters (E* 100 GPa, K* 5) are recovered from
#      the default start (E* 78 GPa, K* 2): nu within 0.002, E within 0.5 %, K* within 10 %;
#  (2) resume: a first run stopped by --max-simulations 1 leaves one simulation in the log; the
#      rerun runs only the missing ones (no key twice in the log) and ends as (1); the log of
#      this cell is refused for another cell;
#  (3) an unreachable Poisson's ratio (0.45 with K* <= 20) is reported with the range found,
#      after few simulations, exit status 1.
# usage: calibrate.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_hwloc_base_binding_policy=none
"$build/fj_pack" cell.data --count 1000 --phi 0.63 --periodic xyz --seed 11 > /dev/null
mkdir truth && (cd truth && mpirun -np 1 "$build/liggghts-fj" -log none -echo none -var data ../cell.data -var E1 100e9 -var K1 5 \
  -in "$here/../examples/homogenisation/in.probe" > screen 2>&1 && "$build/fjpost" probe_series.txt --out fp --no-png > fjpost.txt)
E=$(awk '$1 == "E_mean_Pa" { print $2 }' truth/fjpost.txt) nu=$(awk '$1 == "nu_mean" { print $2 }' truth/fjpost.txt)
echo "truth: E* 100 GPa, K* 5 give E $E Pa, nu $nu"
args=(--work cal --cell cell.data --E "$E" --nu "$nu" --tol-E 0.005 --tol-nu 0.002)
set +e
"$build/fjcalibrate" "${args[@]}" --max-simulations 1 > first.txt 2>&1; st=$?
set -e
grep -q "stopped after 1 new simulations (--max-simulations); rerun the same command to resume" first.txt && [ "$st" -eq 3 ] ||
  { cat first.txt; echo "FAIL: the interrupted run did not stop as asked (status $st)"; exit 1; }
logged=$(grep -c " | " cal/calibration.log)
[ "$logged" -eq 1 ] || { echo "FAIL: the interrupted run logged $logged simulations, not 1"; exit 1; }
echo "interrupted after $logged simulations (status $st)"
"$build/fjcalibrate" "${args[@]}" > second.txt 2>&1 || { cat second.txt; echo "FAIL: calibration did not reach the targets"; exit 1; }
grep "^simulations:" second.txt
# the achieved-vs-target curve: a whole PNG, announced (its traces: tests/post/test_plots.cpp)
grep -q "fjcalibrate: wrote .*/cal/calibration.png (achieved / target per simulation)" second.txt &&
  python3 "$here/lib/png_pixel.py" cal/calibration.png 0 0 > /dev/null || { echo "FAIL: no whole cal/calibration.png"; exit 1; }
a=$(grep -o '[0-9]* answered by the log' second.txt | cut -d' ' -f1)
[ "$a" -ge "$logged" ] || { echo "FAIL: the rerun did not use the logged simulations"; exit 1; }
grep " | " cal/calibration.log | cut -d'|' -f1 | sort | uniq -d | grep . && { echo "FAIL: a simulation ran twice"; exit 1; }
# a log of another setup is refused, not answered from
"$build/fj_pack" other.data --count 1000 --phi 0.63 --periodic xyz --seed 12 > /dev/null
set +e
"$build/fjcalibrate" --work cal --cell other.data --E "$E" > other.txt 2>&1; st=$?
set -e
grep -q "was written for another setup" other.txt && [ "$st" -eq 1 ] || { cat other.txt; echo "FAIL: a log of another cell was used"; exit 1; }
echo "a log of another cell is refused (status $st)"
K=$(awk '$2 == "K*" { v = $10 } END { print v }' second.txt) Ef=$(awk '$2 == "E*" { v = $10 } END { print v }' second.txt)
awk -v K="$K" -v E="$Ef" 'BEGIN { printf "recovered K* %s (truth 5), E* %s (truth 1e11)\n", K, E
  if ((K - 5) ^ 2 > 0.25 || (E / 1e11 - 1) ^ 2 > 0.0025) { print "FAIL: parameters not recovered"; exit 1 } }'
set +e
"$build/fjcalibrate" --work unreach --cell cell.data --nu 0.45 --K-max 20 > third.txt 2>&1; st=$?
set -e
grep "unreachable" third.txt | head -1
n=$(grep -c " | " unreach/calibration.log)
echo "unreachable target: status $st after $n simulations"
[ "$st" -eq 1 ] && grep -q "unreachable: nu spans \[" third.txt && [ "$n" -le 8 ] || { cat third.txt; echo "FAIL: unreachable target not reported"; exit 1; }
echo PASS
