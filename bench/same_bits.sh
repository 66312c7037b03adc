#!/usr/bin/env bash
# Two builds give the very same bits: the fracture deck of tests/reproduce.sh (640 spheres, Weibull
# m = 3 strengths, Cundall damping, progressive failure over 1,200 steps; every atom's position,
# velocity, force and spin and every bond's state in 17 digits) and bench/bench.in's failing case
# (a jittered-FCC specimen pulled apart, CELLS^3 x 4 spheres), run on 1 rank with each build and
# compared byte for byte. For a change that must not move a bit (a refactor of the law, a speed-up).
#   usage: bench/same_bits.sh BEFORE_BUILD AFTER_BUILD [CELLS=8]
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
before=$(cd "$1" && pwd) after=$(cd "$2" && pwd)
cells=${3:-8}
work=${FJ_BENCH_DIR:-$here/out/same_bits}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
. "$here/../tests/lib/columns.sh"
. "$here/../tests/lib/snapshots.sh"
"$after/fj_lattice" lat.data 4 4 10 0.001 > /dev/null
"$after/fj_lattice" bench.data "$cells" "$cells" "$cells" 0.001 > /dev/null
status=0
for b in before after; do
  build=${!b}
  mkdir -p "$b" && (cd "$b" && "$build/liggghts-fj" -log none -echo none -var decks "$here/../tests/decks" \
    -var data ../lat.data -var dtcrit 6.54652e-08 -in "$here/../tests/decks/reproduce.in" > screen 2>&1 &&
    "$build/liggghts-fj" -log none -echo none -var case 2 -var data ../bench.data -var steps 2000 \
      -in "$here/bench.in" > bench.screen 2>&1 &&
    "$build/liggghts-fj" -log none -echo none -var case 2 -var data ../bench.data -var steps 2000 \
      -var exact 0 -in "$here/bench.in" > bench_pairstyle.screen 2>&1) || { echo "FAIL $b build did not run"; status=1; }
done
atoms() { fj_at_step "$1/atoms_0.txt" 1200; }
bonds() { fj_bonds_at_step "$1/bonds_0.txt" 1200; }
thermo() { grep -a -E '^ +[0-9]+ +[0-9]+ ' "$1" | awk '{ print }'; }
if cmp -s <(atoms before) <(atoms after) && cmp -s <(bonds before) <(bonds after); then
  echo "same: fracture deck, $(atoms after | wc -l) atoms and $(bonds after | wc -l) bonds at step 1200 byte-identical"
else
  echo "DIFFERENT: fracture deck"; status=1
fi
for s in bench bench_pairstyle; do  # (thermo: step, atoms, kinetic energy, bonds, failures)
  if cmp -s <(thermo before/$s.screen) <(thermo after/$s.screen) &&
     cmp -s <(grep -a FJ_FAILURES before/$s.screen) <(grep -a FJ_FAILURES after/$s.screen); then
    echo "same: bench.in failing case, ${cells}^3 cells (flatjointExactSums $([ $s = bench ] && echo 1 || echo 0)): thermo lines and $(grep -a FJ_FAILURES after/$s.screen)"
  else
    echo "DIFFERENT: $s"; status=1
  fi
done
exit $status
