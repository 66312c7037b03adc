#!/usr/bin/env bash
# Cost of the order-independent force sums (flatjointExactSums 1, the default) against the
# pair style's own summation (0), side by side on bench/run.sh's specimen (19,652 spheres),
# intact (case 1) and failing (case 2) flat joints, one rank. Runs alternate on/off so that
# the machine's drift hits both alike; prints the best time of each and the ratio of bests,
# and the median of the paired ratios.   usage: bench/exact_sums.sh [steps=500] [pairs=5]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$here/../build
steps=${1:-500}
pairs=${2:-5}
work=${FJ_BENCH_DIR:-$here/out}
mkdir -p "$work" && cd "$work"
. "$here/lib/paired.sh"
[ -f bench.data ] || "$build/fj_lattice" bench.data 17 17 17 0.001
run_with() {  # run_with EXACT CASE
  "$build/liggghts-fj" -log none -echo none -var case "$2" -var exact "$1" -var steps "$steps" -in "$here/bench.in"
}
plain() { run_with 0 "$1"; }
exact() { run_with 1 "$1"; }
for c in 1 2; do
  paired_times exact_case$c.txt "$pairs" plain exact "$c"
  paired_report "case $c ($([ $c = 1 ] && echo intact || echo failing)), plain vs exact sums" exact_case$c.txt "$steps" 19652
done
