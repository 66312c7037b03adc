#!/usr/bin/env bash
# Pulls a small bonded specimen apart (in.pull) and prints its bond counts.
# usage: examples/pull/run.sh [mpi ranks]    (after scripts/setup.sh)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$here/../../build
np=${1:-1}
out=${FJ_OUT:-$here/out}
mkdir -p "$out" && cd "$out"
"$build/fj_lattice" pull.data 5 5 12 0.001 0.05 0.95 15485863
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
start=$(date +%s.%N)
mpirun -np "$np" "$build/liggghts-fj" -log log.pull -echo none -in "$here/in.pull" > screen.pull 2>&1 || {
  tail -n 20 screen.pull; echo "pull: LIGGGHTS stopped; see $out/log.pull"; exit 1; }
end=$(date +%s.%N)
grep -a -E "^flatjoint:|^PULL:" screen.pull
awk '/^ *Step/{on=1} on && /^ *[0-9]/{if ($3 > m) m = $3} END{printf "PULL: peak grip stress %.4g MPa\n", m / 1e6}' screen.pull
awk -v s="$start" -v e="$end" -v np="$np" -v out="$out" 'BEGIN{printf "PULL: wall time %.1f s on %s MPI rank(s); log in %s\n", e - s, np, out}'
