#!/usr/bin/env bash
# Two builds of liggghts-fj side by side on bench/run.sh's specimen (19,652 spheres, one rank):
# (a) stock hertz contacts, (b) intact and (c) failing flat joints, the builds alternating run by
# run. For a change's before/after: build the old commit elsewhere (git worktree) and compare.
#   usage: bench/builds.sh OLD_BUILD NEW_BUILD [steps=500] [pairs=5]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
old=$(cd "$1" && pwd) new=$(cd "$2" && pwd)
steps=${3:-500}
pairs=${4:-5}
work=${FJ_BENCH_DIR:-$here/out}
mkdir -p "$work" && cd "$work"
. "$here/lib/paired.sh"
[ -f bench.data ] || "$new/fj_lattice" bench.data 17 17 17 0.001
[ -f bench_hertz.data ] || "$new/fj_lattice" bench_hertz.data 17 17 17 0.001 0.05 0.95 1 0 1.03
run_build() {  # run_build BUILD CASE
  local data=bench.data
  [ "$2" = 0 ] && data=bench_hertz.data
  "$1/liggghts-fj" -log none -echo none -var case "$2" -var data "$data" -var steps "$steps" -in "$here/bench.in"
}
old_build() { run_build "$old" "$1"; }
new_build() { run_build "$new" "$1"; }
for c in 0 1 2; do
  name=$([ $c = 0 ] && echo "(a) hertz" || ([ $c = 1 ] && echo "(b) flatjoint intact" || echo "(c) flatjoint failing"))
  paired_times builds_case$c.txt "$pairs" old_build new_build "$c"
  paired_report "$name, old vs new build" builds_case$c.txt "$steps" 19652
done
