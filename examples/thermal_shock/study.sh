#!/usr/bin/env bash
# Error against run time of the quench (issue 16): one bar (m = inf, dT = FJ_DT) quenched with
# the thermal increment, the relaxation per increment and the sphere count varied one at a time
# around the defaults of run.sh; element failures of the quench, retained strength and run time.
# usage: examples/thermal_shock/study.sh        (after scripts/setup.sh)
#   FJ_DT  quench temperature difference [K]   [20]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/checks.sh" study   # checked before any work: exit 2
[ $# -eq 0 ] || refuse "$# arguments: allowed none"
dT=${FJ_DT:-20}
need_number FJ_DT "$dT" 0 2000 K "[)"
out=${FJ_OUT:-$here/out_study}
need_out FJ_OUT "$out"
settings=("1000 0.5 800" "1000 0.25 800" "1000 0.5 400" "1000 0.5 1600" "2500 0.5 800")
for setting in "${settings[@]}"; do   # every run's settings as run.sh checks them (FJ_CHECK_ONLY: nothing written)
  read -r count dtq relax <<< "$setting"
  FJ_CHECK_ONLY=1 FJ_COUNT=$count FJ_DTQ=$dtq FJ_RELAX=$relax FJ_DTS="$dT" FJ_CASES=inf FJ_JOBS=1 FJ_OUT="$out/n${count}_q${dtq}_r${relax}" \
    bash "$here/run.sh" 2>&1 | sed "s/^thermal_shock: /study: /" >&2 || exit 2
done
mkdir -p "$out"
printf "| spheres | increment / stable | steps per increment | element failures | broken bonds | retained strength [MPa] | run [s] |\n"
printf "| --- | --- | --- | --- | --- | --- | --- |\n"
for setting in "${settings[@]}"; do
  read -r count dtq relax <<< "$setting"
  dir="$out/n${count}_q${dtq}_r${relax}"
  FJ_COUNT=$count FJ_DTQ=$dtq FJ_RELAX=$relax FJ_DTS="$dT" FJ_CASES=inf FJ_JOBS=1 FJ_OUT="$dir" \
    bash "$here/run.sh" > "$dir.txt" 2>&1 || { tail -5 "$dir.txt"; exit 1; }
  awk -v n="$count" -v q="$dtq" -v r="$relax" -F'|' '/^\| m = inf/ { gsub(/ /, "", $4); split($5, b, "/"); gsub(/ /, "", b[1])
      printf "| %s | %s | %s | %s | %s | %s | %s |\n", n, q, r, $4, b[1], $6, $9 }' "$dir.txt"
done
