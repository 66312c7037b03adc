#!/usr/bin/env bash
# Where a step's time goes (perf, Debian linux-perf): one run of bench/bench.in on bench/run.sh's
# specimen (19,652 spheres) sampled at 2 kHz, the samples grouped as: flat-joint kernel (namespace
# fj), bond table (fj::BondStore, fix flatjoint/bonds), adapter (fjl::FlatJointBond but the sums),
# exact sums (deliver, flush_sums), LIGGGHTS' pair loop (Granular<...>::compute_force and the
# pair style), neighbour lists, integration, communication (MPI), the OS kernel, the rest.
#   usage: bench/profile.sh [BUILD=build] [CASE=1] [STEPS=1000] [RANKS=1]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../build}" && pwd)
case=${2:-1} steps=${3:-1000} ranks=${4:-1}
work=${FJ_BENCH_DIR:-$here/out/profile}
mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
[ -f bench.data ] || "$build/fj_lattice" bench.data 17 17 17 0.001 > /dev/null
[ -f bench_hertz.data ] || "$build/fj_lattice" bench_hertz.data 17 17 17 0.001 0.05 0.95 1 0 1.03 > /dev/null
data=bench.data; [ "$case" = 0 ] && data=bench_hertz.data
cmd=("$build/liggghts-fj" -log none -echo none -var case "$case" -var data "$data" -var steps "$steps" -in "$here/bench.in")
[ "$ranks" -gt 1 ] && cmd=(mpirun -np "$ranks" "${cmd[@]}")
perf record -q -F 2000 -o perf.data -- "${cmd[@]}" > run.log 2>&1
perf report -i perf.data --no-children --sort dso,symbol --stdio 2>/dev/null | grep -E '^ +[0-9.]+%' > symbols.txt
awk '{ pct = $1; sub(/%/, "", pct); line = $0
       g = "other (LIGGGHTS set-up, libc, ...)"
       if (line ~ /\[k\]/) g = "OS kernel (page faults, interrupts)"
       else if (line ~ /fj::BondStore|FixFlatJointBonds/) g = "bond table (fj::BondStore, fix flatjoint\/bonds)"
       else if (line ~ /FlatJointBond::(deliver|flush_sums)|ExactSum/) g = "exact sums (FlatJointBond::deliver, flush_sums)"
       else if (line ~ /fjl::FlatJointBond::/) g = "adapter (fjl::FlatJointBond: apply_bond, canonical pair, ...)"
       else if (line ~ / fj::/) g = "flat-joint kernel (namespace fj: kinematics, law, sums)"
       else if (line ~ /PairStyles::Granular|PairGran|ContactModel/) g = "LIGGGHTS pair loop (Granular<...>::compute_force)"
       else if (line ~ /Neigh|NBin|NPair|NStencil|check_distance/) g = "neighbour lists"
       else if (line ~ /FixNVE|FixMove|Verlet|initial_integrate|final_integrate/) g = "integration (nve/sphere, move)"
       else if (line ~ /libmpi|libopen-pal|libopen-rte|mca_|ompi|pmix|btl|Comm/) g = "communication (MPI, Comm)"
       share[g] += pct }
     END { for (g in share) printf "%6.1f %%  %s\n", share[g], g }' symbols.txt | sort -rn | tee groups.txt
grep -E '^Loop time' run.log
echo "top symbols: $work/symbols.txt"
