#!/usr/bin/env bash
# Invariance of the bond states of a bonded assembly loaded into partial failure:
#   1 vs 2 MPI ranks, and a run split by write_restart/read_restart vs a continuous one.
# Integer columns (ids, bonded elements, failures by mode, state, failure steps) and the
# Weibull-drawn tensile strength of every bond (17 digits) must be identical; bond forces may differ by round-off amplified through the dynamics (the
# summation order of forces differs with flatjointExactSums 0), bounded by TOL x the largest bond force.
# usage: invariance.sh BUILD_DIR DECKS_DIR WORK_DIR
set -euo pipefail
build=$1 decks=$2 work=$3
. "$(cd "$(dirname "$0")" && pwd)/lib/columns.sh"   # fj_cols, fj_ncols: columns by name
TOL=0  # exact sums and continuation: identical (1.6e-5 and 1.1e-4 with flatjointExactSums 0)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$build/fj_lattice" assembly.data 6 6 12 0.001
run() { mpirun -np "$1" "$build/liggghts-fj" -log none -echo none -var decks "$decks" \
          -var data assembly.data "${@:2}" -in "$decks/invariance.in" > "run_$1_$RANDOM.out" 2>&1; }

# the columns by name (the dump header of tests/decks/invariance.in): the states that must be
# identical (IDs, elements bonded / failed by mode, state, failure steps, tensile strength), the
# two bond forces, and the state
names_exact="c_fjl[1] c_fjl[2] c_fjl[9] c_fjl[10] c_fjl[11] c_fjl[12] c_fjl[13] c_fjl[14] c_fjl[15]"
columns() {  # columns DUMP: sets exact (cut list), f1 f2 (forces), cstate, nc, k1 k2 (IDs)
  local e f; e=$(fj_cols "$1" $names_exact) && f=$(fj_cols "$1" "c_fjl[18]" "c_fjl[19]") && read -r f1 f2 <<< "$f" &&
    cstate=$(fj_cols "$1" "c_fjl[12]") && nc=$(fj_ncols "$1") || { echo "FAIL $1: bond columns missing"; exit 1; }
  exact=${e// /,}; k1=${e%% *}; e=${e#* }; k2=${e%% *}
}
last_snapshot() {  # entries of the snapshot at step $2 of dump $1, sorted by id1 id2
  columns "$1"
  awk -v s="$2" '/^ITEM: TIMESTEP/{inblk=0; getline; step=$1; next} /^ITEM: ENTRIES/{inblk=1; next}
                 /^ITEM:/{inblk=0} inblk && step==s' "$1" | sort -n -k$k1,$k1 -k$k2,$k2
}
compare() {  # compare NAME FILE_A FILE_B (regular files)
  local n_a n_b
  n_a=$(wc -l < "$2"); n_b=$(wc -l < "$3")
  if [ "$n_a" -eq 0 ] || [ "$n_a" -ne "$n_b" ]; then echo "FAIL $1: $n_a vs $n_b bonds"; return 1; fi
  if ! cmp -s <(cut -d' ' -f"$exact" "$2") <(cut -d' ' -f"$exact" "$3"); then
    echo "FAIL $1: bond states differ"; diff <(cut -d' ' -f"$exact" "$2") <(cut -d' ' -f"$exact" "$3") | head -5; return 1
  fi
  paste -d' ' "$2" "$3" | awk -v name="$1" -v tol="$TOL" -v n="$n_a" -v f1="$f1" -v f2="$f2" -v cstate="$cstate" -v nc="$nc" '
    { for (i = 1; i <= 2; i++) { c = i == 1 ? f1 : f2; d = $c - $(c + nc); if (d < 0) d = -d; m = $c < 0 ? -$c : $c;
        if (m > mx) mx = m; if (d > md) md = d } ; if ($cstate > 0) dmg++ }
    END { rel = md / mx; printf "%s: %d bonds (%d damaged), states and strengths identical, max force difference %.3g of the largest bond force (tolerance %g)\n", name, n, dmg, rel, tol;
          exit (rel <= tol && dmg > 0) ? 0 : 1 }'
}

run 1 -var every 4000 -var nrun 4000 -var out np1.txt
run 2 -var every 4000 -var nrun 4000 -var out np2.txt
last_snapshot np1.txt 4000 > np1.last
last_snapshot np2.txt 4000 > np2.last
compare "1 vs 2 ranks" np1.last np2.last

# the same across periodic boundaries (x and y): bonds between images, on 1 and 2 ranks
run 1 -var every 4000 -var nrun 4000 -var out p1.txt -var xyperiodic 1
run 2 -var every 4000 -var nrun 4000 -var out p2.txt -var xyperiodic 1
last_snapshot p1.txt 4000 > p1.last
last_snapshot p2.txt 4000 > p2.last
compare "periodic x y, 1 vs 2 ranks" p1.last p2.last
[ "$(wc -l < p1.last)" -gt "$(wc -l < np1.last)" ] || { echo "FAIL periodic: no bonds across the boundaries"; exit 1; }

run 1 -var every 2000 -var nrun 2000 -var out first.txt -var write 1
run 1 -var every 2000 -var nrun 0 -var out restored.txt -var from_restart 1 -var restart_file split.restart
run 1 -var every 2000 -var nrun 2000 -var out second.txt -var from_restart 1 -var restart_file split.restart
# the restored state is the written one exactly, forces included
last_snapshot first.txt 2000 > first.last
last_snapshot restored.txt 2000 > restored.last
if [ ! -s first.last ] || ! cmp -s first.last restored.last; then
  echo "FAIL restart: the state read back differs from the state written"; exit 1
fi
echo "restart: the state read back equals the state written, byte for byte"
last_snapshot second.txt 4000 > second.last
compare "restart vs continuous" np1.last second.last
