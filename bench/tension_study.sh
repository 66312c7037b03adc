#!/usr/bin/env bash
# Error against run time of the tension example (examples/tension, uniform t = 6 MPa):
# E_ap and strength against the grip strain rate (5,000 spheres) and against the sphere count
# (at FJ_STUDY_RATE, default 0.1 /s), plus the scatter between packing seeds at that rate. One MPI rank.
# usage: bench/tension_study.sh [rates] [counts] [seeds]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rates=${1:-0.4 0.2 0.1 0.05 0.025}
counts=${2:-2500 10000 20000}
seeds=${3:-11 13}
rate_for_counts=${FJ_STUDY_RATE:-0.1}
tmp=$(mktemp -d)
run() {  # count rate seed -> "| count | rate | seed | E_ap | strength | E_s/E_ap | imbalance | s |"
  FJ_COUNT=$1 FJ_ERATE=$2 FJ_SEED=$3 FJ_CASES=inf FJ_OUT=$tmp/out bash "$here/../examples/tension/run.sh" |
    awk -v c="$1" -v r="$2" -v s="$3" -F'|' '/^\| m = inf/ { printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", c, r, s, $3, $5, $8, $9, $10 }'
}
echo "| spheres | strain rate [1/s] | seed | E_ap [GPa] | strength [MPa] | E_s / E_ap | grip imbalance | run [s] |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
for r in $rates; do run 5000 "$r" 7; done
for c in $counts; do run "$c" "$rate_for_counts" 7; done
for s in $seeds; do run 5000 "$rate_for_counts" "$s"; done
rm -rf "$tmp"
