#!/usr/bin/env bash
# fjcalibrate --probes static (issue 17): E and nu of a 1,000-sphere periodic cell made by known
# local parameters (E* 100 GPa, K* 5; the exact answer of flatjoint/stiffness, in.probe -var static 1)
# are recovered from the default start (E* 78 GPa, K* 2): E within 0.5 %, nu within 0.002, every
# simulation a static solve (static.json, no probe series).
# With MODE "lock": one --work at a time (docs/fjcalibrate.md, "One run per folder"): two such
# calibrations started at once on one --work, one refuses at once (exit 4, naming --work, the folder
# and the other's PID), the other ends as alone (exit 0; each simulation run and logged once, one
# sims/NNNN per logged simulation); --work a regular file is refused (exit 2, naming --work and the
# value; the file unchanged, nothing made beside it).
# usage: static_calibrate.sh BUILD_DIR WORK_DIR [lock]
set -euo pipefail
build=$1 work=$2 mode=${3:-round_trip}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_hwloc_base_binding_policy=none
"$build/fj_pack" cell.data --count 1000 --phi 0.63 --periodic xyz --seed 11 > /dev/null
mkdir truth && (cd truth && "$build/liggghts-fj" -log none -echo none -var data ../cell.data -var E1 100e9 -var K1 5 -var static 1 \
  -in "$here/../examples/homogenisation/in.probe" > screen 2>&1) || { tail truth/screen; echo "FAIL: truth"; exit 1; }
jget() { awk -v k="\"$2\"" '$1 == k":" { v = $2; sub(/,$/, "", v); print v; exit }' "$1"; }
E=$(jget truth/static.json E_mean_Pa) nu=$(jget truth/static.json nu_mean)
echo "truth: E* 100 GPa, K* 5 give E $E Pa, nu $nu (static)"
args=(--cell cell.data --E "$E" --nu "$nu" --tol-E 0.005 --tol-nu 0.002 --probes static)
if [ "$mode" = lock ]; then
  echo "not a folder" > afile
  set +e
  "$build/fjcalibrate" --work afile "${args[@]}" > file.txt 2>&1; st=$?
  set -e
  [ "$st" -eq 2 ] && grep -qF "fjcalibrate: --work afile: a regular file, not a directory" file.txt &&
    [ "$(cat afile)" = "not a folder" ] && [ "$(ls -d afile* | wc -l)" -eq 1 ] ||
    { cat file.txt; echo "FAIL: --work a regular file: exit $st"; exit 1; }
  echo "--work a regular file: exit 2, '$(head -n 1 file.txt)'"
  "$build/fjcalibrate" --work cal "${args[@]}" > a.txt 2>&1 & a=$!
  "$build/fjcalibrate" --work cal "${args[@]}" > b.txt 2>&1 & b=$!
  set +e
  wait "$a"; sa=$?
  wait "$b"; sb=$?
  set -e
  echo "two runs at once: exit $sa (PID $a) and $sb (PID $b)"
  if [ "$sa" -eq 0 ] && [ "$sb" -eq 4 ]; then won=a.txt lost=b.txt holder=$a
  elif [ "$sa" -eq 4 ] && [ "$sb" -eq 0 ]; then won=b.txt lost=a.txt holder=$b
  else cat a.txt b.txt; echo "FAIL: not one refused (4) and one finished (0)"; exit 1; fi
  want="fjcalibrate: --work $(pwd)/cal: in use by fjcalibrate PID $holder, which holds $(pwd)/cal/fjcalibrate.lock"
  grep -qF "$want" "$lost" && [ "$(wc -l < "$lost")" -eq 1 ] || { cat "$lost"; echo "FAIL: the refusal does not say '$want' alone"; exit 1; }
  echo "refused: $(cat "$lost")"
  logged=$(grep -c " | " cal/calibration.log) dirs=$(find cal/sims -mindepth 1 -maxdepth 1 -type d | wc -l)
  ran=$(sed -n 's/^simulations: [0-9]* asked, \([0-9]*\) run now.*/\1/p' "$won")
  twice=$(grep " | " cal/calibration.log | cut -d'|' -f1 | sort | uniq -d | wc -l)
  echo "the other: $ran simulations run, $logged logged, $dirs sims folders, $twice keys twice"
  grep -q "^all targets reached" cal/calibration.md && [ "$twice" -eq 0 ] && [ "$logged" -eq "$ran" ] && [ "$dirs" -eq "$ran" ] &&
    [ "$(find cal/sims -name job.txt | wc -l)" -eq "$ran" ] || { cat "$won"; echo "FAIL: the folder of the run that went on is not as one run leaves it"; exit 1; }
  echo PASS
  exit 0
fi
start=$(date +%s)
"$build/fjcalibrate" --work cal --cell cell.data --E "$E" --nu "$nu" --tol-E 0.005 --tol-nu 0.002 --probes static > out.txt 2>&1 ||
  { cat out.txt; echo "FAIL: calibration did not reach the targets"; exit 1; }
grep "^simulations:" out.txt
n_static=$(find cal/sims -name static.json | wc -l) n_probe=$(find cal/sims -name probe_series.txt | wc -l)
echo "static solves: $n_static, dynamic probe series: $n_probe, $(( $(date +%s) - start )) s"
[ "$n_static" -ge 1 ] && [ "$n_probe" -eq 0 ] || { echo "FAIL: not every simulation was a static solve"; exit 1; }
echo PASS
