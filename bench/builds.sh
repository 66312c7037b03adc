#!/usr/bin/env bash
# Two builds of liggghts-fj side by side on the same pairs (bench/lib/specimen.sh: bench/run.sh's
# lattice, or FJ_SIDE_SPECIMEN=pack a random packing of CELLS spheres, and its same-pairs Hertz twin),
# one rank: (a) stock hertz contacts, (b) intact and (c) failing flat joints, the builds alternating
# run by run. For a change's before/after: build the old commit elsewhere (git worktree) and compare.
#   usage: bench/builds.sh OLD_BUILD NEW_BUILD [steps=500] [pairs=5] [CELLS=17]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
old=$(cd "$1" && pwd) new=$(cd "$2" && pwd)
steps=${3:-500}
pairs=${4:-5}
cells=${5:-17}
work=${FJ_BENCH_DIR:-$here/out/builds}
mkdir -p "$work" && cd "$work"
. "$here/lib/paired.sh"
build=$new
. "$here/lib/specimen.sh"
specimen "$cells"
run_build() {  # run_build BUILD CASE
  local data=lattice_$cells.data
  [ "$2" = 0 ] && data=hertz_$cells.data
  "$1/liggghts-fj" -log none -echo none -var case "$2" -var data "$data" -var steps "$steps" -in "$here/bench.in"
}
old_build() { run_build "$old" "$1"; }
new_build() { run_build "$new" "$1"; }
atoms=$(awk '/ atoms$/ { print $1; exit }' "lattice_$cells.data")
for c in 0 1 2; do
  name=$([ $c = 0 ] && echo "(a) hertz, same pairs" || ([ $c = 1 ] && echo "(b) flatjoint intact" || echo "(c) flatjoint failing"))
  paired_times builds_case$c.txt "$pairs" old_build new_build "$c"
  paired_report "$name, old vs new build" builds_case$c.txt "$steps" "$atoms"
done
