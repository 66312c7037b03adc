#!/usr/bin/env bash
# Stability margin of the critical time step: energy of a free elastic bonded assembly
# (bi-phase, 340 GPa inclusion in 78 GPa matrix, K* = 2) over 4000 steps at multiples of
# dt_crit. Prints the largest relative energy deviation, or where the run blew up.
# usage: bench/timestep.sh [K*=2]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$here/../build
kratio=${1:-2}
work=${FJ_BENCH_DIR:-$here/out}/timestep
mkdir -p "$work" && cd "$work"
"$build/fj_lattice" ts.data 4 4 8 0.001 0.05 0.95 7 0.0025
printf "%10s %14s  %s\n" "dt/dt_crit" "max |dE|/E0" "outcome"
for f in 0.5 0.9 1.0 1.2 1.5 2.0 2.5 3.0; do
  "$build/liggghts-fj" -log none -echo none -var decks "$here/../tests/decks" -var data ts.data \
    -var emod2 340e9 -var kratio "$kratio" -var fraction "$f" -in "$here/timestep.in" > "run_$f.out" 2>&1 || true
  awk -v f="$f" '
    /^ *Step/ { on = 1; e0 = ""; m = 0; next } /^Loop time/ { on = 0 }
    on && /^ *[0-9]+ +[-0-9.e+]+ *$/ { if (e0 == "") e0 = $2; d = ($2 - e0) / e0; if (d < 0) d = -d;
                                      if (d > m) m = d; last = $1 }
    /non-finite|ERROR/ { err = 1 }
    END { out = (err || last < 4000) ? "blew up (stopped at step " last ")" : (m > 0.5 ? "unstable" : "bounded");
          printf "%10s %14.3g  %s\n", f, m, out }' "run_$f.out"
done
