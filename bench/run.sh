#!/usr/bin/env bash
# Benchmark: the same dense jittered-FCC specimen (17^3 cells, 19,652 spheres, ~6.5 bonds per
# sphere) with (a) stock hertz/history contacts, (b) intact 16-element flat joints, (c) flat
# joints in progressive failure (tension at 1 m/s); 1 and 2 MPI ranks. Prints time per
# particle-step (best of REPEATS runs: this VM's timings vary by ~15 % run to run), memory
# and memory per bond.   usage: bench/run.sh [steps=1000] [repeats=3]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$here/../build
steps=${1:-1000}
repeats=${2:-3}
work=${FJ_BENCH_DIR:-$here/out}
mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
"$build/fj_lattice" bench.data 17 17 17 0.001
# (a) gets the same lattice with radii x 1.03, so that ~6 contacts per sphere overlap
"$build/fj_lattice" bench_hertz.data 17 17 17 0.001 0.05 0.95 1 0 1.03
printf "%-34s %5s %9s %12s %10s %12s %9s\n" case ranks atoms "us/part-step" "mem MB/rk" bonds failures
for c in 0 1 2; do
  for np in 1 2; do
    data=bench.data; [ "$c" = 0 ] && data=bench_hertz.data
    log=case$c.np$np.log
    : > "$log"
    for r in $(seq "$repeats"); do
      mpirun -np "$np" "$build/liggghts-fj" -log none -echo none -var case "$c" -var data "$data" \
        -var steps "$steps" -in "$here/bench.in" >> "$log" 2>&1
    done
    awk -v c="$c" -v np="$np" -v steps="$steps" '
      /^Loop time of/ { if (loop == "" || $4 < loop) loop = $4; match($0, /with [0-9]+ atoms/); atoms = substr($0, RSTART + 5, RLENGTH - 11) }
      /^Memory usage per processor/ { mem = $(NF-1) }
      /^Total # of neighbors/ { neigh = $NF }
      /installed [0-9]+ bonds/ { match($0, /installed [0-9]+ bonds/); bonds = substr($0, RSTART + 10, RLENGTH - 16) }
      /^ *[0-9]+ +[0-9]+ / { last = $0 }
      END {
        split(last, f, " "); failures = (c > 0) ? f[6] + f[7] : 0
        name = c == 0 ? "(a) hertz tangential history" : c == 1 ? "(b) flatjoint 2x8, intact" : "(c) flatjoint 2x8, failing"
        printf "%-34s %5d %9d %12.3f %10.1f %12s %9d\n", name, np, atoms, loop * np / (steps * atoms) * 1e6, mem,
               c == 0 ? "-" : bonds, failures }' "$log"
  done
done
echo "us/part-step = best loop time x ranks / (steps x spheres), i.e. core time per particle-step"
echo "memory: LIGGGHTS' per-rank figure; per bond: ((b) - (a)) on 1 rank / bonds"
awk '/^Memory usage per processor/ { m = $(NF-1) } END { print m }' case0.np1.log > mem_a
awk '/^Memory usage per processor/ { m = $(NF-1) } /installed [0-9]+ bonds/ { match($0, /installed [0-9]+ bonds/); b = substr($0, RSTART + 10, RLENGTH - 16) } END { print m, b }' case1.np1.log > mem_b
read -r ma < mem_a; read -r mb nb < mem_b
awk -v a="$ma" -v b="$mb" -v n="$nb" 'BEGIN { printf "memory per bond: %.0f bytes\n", (b - a) * 1048576 / n }'
"$build/fj_kernel_bench"
