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
[ -f bench.data ] || "$build/fj_lattice" bench.data 17 17 17 0.001
loop_time() {
  "$build/liggghts-fj" -log none -echo none -var case "$1" -var exact "$2" -var steps "$steps" \
    -in "$here/bench.in" 2>&1 | awk '/^Loop time of/ { print $4 }'
}
for c in 1 2; do
  : > exact_case$c.txt
  for p in $(seq "$pairs"); do
    off=$(loop_time "$c" 0); on=$(loop_time "$c" 1)
    echo "$off $on" >> exact_case$c.txt
  done
  med=$(awk '{ print $2 / $1 }' exact_case$c.txt | sort -g | awk '{ r[NR] = $1 } END { print NR % 2 ? r[(NR + 1) / 2] : 0.5 * (r[NR / 2] + r[NR / 2 + 1]) }')
  awk -v c="$c" -v steps="$steps" -v med="$med" '{ if (NR == 1 || $1 < bo) bo = $1; if (NR == 1 || $2 < bn) bn = $2 }
    END { printf "case %d (%s): plain sums %.3f us/part-step, exact sums %.3f (best of %d), ratio of bests %.3f, median paired ratio %.3f\n",
             c, c == 1 ? "intact" : "failing", bo / steps / 19652 * 1e6, bn / steps / 19652 * 1e6, NR, bn / bo, med }' exact_case$c.txt
done
