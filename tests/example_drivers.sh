#!/usr/bin/env bash
# Bad input to the example drivers (examples/tension, weibull, calibration run.sh) is refused
# before any work: exit 2, a message naming the variable, its value and the allowed range, and no
# output directory made.
# usage: example_drivers.sh BUILD_DIR WORK_DIR
set -uo pipefail
build=$(cd "$1" && pwd) work=$2
ex=$(cd "$(dirname "$0")/../examples" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
for c in "tension|FJ_SIGMA0=-1|tension: FJ_SIGMA0 -1: allowed (0, 1e12) Pa|" \
         "tension|FJ_CASES=inf|tension: ranks 'x': allowed an integer >= 1|x" \
         "weibull|FJ_SIGMA0=abc|weibull: FJ_SIGMA0 abc: allowed (0, 1e12) Pa|" \
         "weibull|FJ_CASES=inf|weibull: ranks '0': allowed an integer >= 1|0" \
         "calibration|FJ_MGO_START=0|calibration: FJ_MGO_START 0: allowed (0, 1e12) Pa|mgo" \
         "calibration|FJ_MH15_START=1e13|calibration: FJ_MH15_START 1e13: allowed (0, 1e12) Pa|mh15" \
         "calibration|FJ_NP=0|calibration: FJ_NP 0: allowed an integer >= 1 (MPI ranks)|mgo" \
         "calibration|FJ_COUNT=5k|calibration: FJ_COUNT 5k: allowed an integer >= 1 (spheres)|mgo"; do
  IFS='|' read -r dir set msg arg <<< "$c"
  env "$set" FJ_OUT="$work/out_$dir" FJ_BUILD="$build" bash "$ex/$dir/run.sh" $arg > got.txt 2>&1; st=$?
  if [ "$st" -eq 2 ] && grep -qF "$msg" got.txt && [ ! -e "$work/out_$dir" ]; then echo "PASS: $dir $set: '$msg'"
  else echo "FAIL: $dir $set: exit $st, '$(head -c 200 got.txt)'"; fail=1; fi
done
[ "$fail" -eq 0 ] && echo "ALL PASS"
