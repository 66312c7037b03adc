#!/usr/bin/env bash
# Bond states that travel with their atoms (tests/decks/migration.in: a free bonded block of 320
# spheres flying 35 mm along x through a box split into 2 or 4 ranks along x, every atom changing
# rank; a shear wave has failed part of its elements, whose shear forces keep evolving): the
# state of every atom (position, velocity, force, spin in 17 digits) and of every bond at step
# 18000 must be byte-identical for 1, 2 and 4 ranks and for a run continued from a restart file
# written on 2 ranks halfway and read on 1 and on 4.
# usage: migration.sh BUILD_DIR DECKS_DIR WORK_DIR
set -uo pipefail
build=$1 decks=$2 work=$3
. "$(cd "$(dirname "$0")" && pwd)/lib/columns.sh"   # fj_cols: columns by name
. "$(cd "$(dirname "$0")" && pwd)/lib/snapshots.sh" # fj_at_step, fj_bonds_at_step
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
"$build/fj_lattice" lat.data 5 4 4 0.001 > /dev/null
dtcrit=6.39119e-08  # printed by the deck's setup for lat.data (checked below)
run() {  # run NAME RANKS ARGS...: in its own directory
  mkdir -p "$1" && (cd "$1" && mpirun -np "$2" "$build/liggghts-fj" -log none -echo none -var data ../lat.data \
    -var dtcrit $dtcrit "${@:3}" -in "$decks/migration.in" > screen 2>&1)
}
snapshot() { fj_at_step "$1/atoms_$2.txt" 18000; }
bonds() { fj_bonds_at_step "$1/bonds_$2.txt" 18000; }

run np1 1 & run np2 2; wait
run np4 4 & run write2 2 -var split 2; wait
cp write2/migration.restart .
run read1 1 -var split 3 -var restart_file ../migration.restart & run read4 4 -var split 3 -var restart_file ../migration.restart; wait

status=0
grep -q "critical time step $dtcrit s" np1/screen || { echo "FAIL the specimen's critical step is no longer $dtcrit"; status=1; }
snapshot np1 0 > ref.atoms; bonds np1 0 > ref.bonds
cols=$(fj_cols np1/bonds_0.txt "c_fjl[9]" "c_fjl[10]" "c_fjl[11]") || { echo "FAIL no bond columns"; exit 1; }
read -r cbonded cft cfs <<< "$cols"
damaged=$(awk -v b="$cbonded" -v ft="$cft" -v fs="$cfs" '$b > 0 && $ft + $fs > 0' ref.bonds | wc -l)
# every atom starts below x = 14.2 mm and ends beyond 35 mm: past every rank boundary of 2 and 4 ranks
xmin=$(awk 'NR == 1 || $2 < m { m = $2 } END { printf "%.6f", m }' ref.atoms)
n=$(wc -l < ref.atoms)
awk -v x="$xmin" -v n="$n" 'BEGIN { exit !(n == 320 && x > 0.0305) }' && [ "$damaged" -gt 10 ] ||
  { echo "FAIL reference: $n atoms, leftmost at x = $xmin m, $damaged partly damaged bonds"; status=1; }
echo "reference (1 rank): $n atoms, leftmost at x = $xmin m (every one past x = 30.5 mm), $(wc -l < ref.bonds) bonds, $damaged partly damaged"
for c in "np2 0" "np4 0" "read1 3" "read4 3"; do
  set -- $c
  if cmp -s ref.atoms <(snapshot "$1" "$2") && cmp -s ref.bonds <(bonds "$1" "$2"); then
    echo "ok $1: atoms and bonds at step 18000 byte-identical to the 1-rank run"
  else
    echo "FAIL $1 differs from the 1-rank run"; tail -3 "$1/screen"; status=1
  fi
done
[ $status = 0 ] && echo "PASS bond states migrate with their atoms bit for bit" || echo "FAIL migration"
exit $status
