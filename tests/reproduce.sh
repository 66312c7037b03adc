#!/usr/bin/env bash
# Fracture reproduced bit for bit (tests/decks/reproduce.in: 640 spheres, Weibull m = 3
# strengths, Cundall damping, progressive failure between steps 800 and 1200): the state of
# every atom (position, velocity, force, spin in 17 digits) and of every bond at step 1200 must be
# byte-identical for 1, 2 and 4 MPI ranks, for a run split in one process (800 + 400), and for
# a run continued from a restart file (written on 2 ranks, read on 1 and on 4).
# usage: reproduce.sh BUILD_DIR DECKS_DIR WORK_DIR [softening]
#   softening: the same with softening elements (G_I 5, G_II 25 J/m^2), part-way along their law at
#   step 1200 (elements softening, none separated yet), their damage in the bond dump
set -uo pipefail
build=$1 decks=$2 work=$3
soft=()
[ "${4:-}" = softening ] && soft=(-var gI 5 -var gII 25)
. "$(cd "$(dirname "$0")" && pwd)/lib/columns.sh"   # fj_cols: columns by name
. "$(cd "$(dirname "$0")" && pwd)/lib/snapshots.sh" # fj_at_step, fj_bonds_at_step
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
"$build/fj_lattice" lat.data 4 4 10 0.001 > /dev/null
dtcrit=6.54652e-08  # printed by the deck's setup for lat.data (checked below)
run() {  # run NAME RANKS ARGS...: in its own directory
  mkdir -p "$1" && (cd "$1" && mpirun -np "$2" "$build/liggghts-fj" -log none -echo none -var decks "$decks" \
    -var data ../lat.data -var dtcrit $dtcrit "${soft[@]}" "${@:3}" -in "$decks/reproduce.in" > screen 2>&1)
}
snapshot() { fj_at_step "$1/atoms_$2.txt" 1200; }
bonds() { fj_bonds_at_step "$1/bonds_$2.txt" 1200; }

run np1 1 & run np2 2; wait
run np4 4 & run split1 1 -var split 1; wait
run write2 2 -var split 2
cp write2/reproduce.restart .
run read1 1 -var split 3 -var restart_file ../reproduce.restart & run read4 4 -var split 3 -var restart_file ../reproduce.restart; wait

status=0
grep -q "critical time step $dtcrit s" np1/screen || { echo "FAIL the specimen's critical step is no longer $dtcrit"; status=1; }
snapshot np1 0 > ref.atoms; bonds np1 0 > ref.bonds
# failures in tension and in shear, step of the last failure: c_fjl[10], [11], [14] (by name)
cols=$(fj_cols np1/bonds_0.txt "c_fjl[10]" "c_fjl[11]" "c_fjl[14]") || { echo "FAIL no bond columns"; exit 1; }
read -r cft cfs clast <<< "$cols"
broken=$(awk -v ft="$cft" -v fs="$cfs" '{ s += $ft + $fs } END { print s + 0 }' ref.bonds)
between=$(awk -v last="$clast" '$last > 800' ref.bonds | wc -l)  # last failure after step 800
n=$(wc -l < ref.atoms)
if [ ${#soft[@]} -gt 0 ]; then  # softening elements (c_fjl[22]) part-way (damage c_fjl[23] below 1)
  csoft=$(fj_cols np1/bonds_0.txt "c_fjl[22]") || { echo "FAIL no softening column"; exit 1; }
  softening=$(awk -v c="$csoft" '{ s += $c } END { print s + 0 }' ref.bonds)
  [ "$n" -eq 640 ] && [ "$softening" -gt 0 ] && [ "$between" -gt 0 ] || { echo "FAIL reference: $n atoms, $softening softening elements, $between bonds damaged after step 800"; status=1; }
  echo "reference (1 rank): $n atoms, $(wc -l < ref.bonds) bonds, $softening elements softening, $broken separated, $between bonds damaged after step 800"
else
  [ "$n" -eq 640 ] && [ "$broken" -gt 0 ] && [ "$between" -gt 0 ] || { echo "FAIL reference: $n atoms, $broken broken elements, $between bonds failing after step 800"; status=1; }
  echo "reference (1 rank): $n atoms, $(wc -l < ref.bonds) bonds, $broken broken elements, $between bonds with a failure after step 800"
fi
for c in "np2 0" "np4 0" "split1 1" "read1 3" "read4 3"; do
  set -- $c
  if cmp -s ref.atoms <(snapshot "$1" "$2") && cmp -s ref.bonds <(bonds "$1" "$2"); then
    echo "ok $1: atoms and bonds at step 1200 byte-identical to the 1-rank run"
  else
    echo "FAIL $1 differs from the 1-rank run"; tail -3 "$1/screen"; status=1
  fi
done
grep -q "continues the last one exactly" split1/screen || { echo "FAIL split run: the continuation was not used"; status=1; }
[ $status = 0 ] && echo "PASS fracture reproduced bit for bit" || echo "FAIL reproduction"
exit $status
