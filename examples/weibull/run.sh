#!/usr/bin/env bash
# Weibull strengths for m = inf, 5, 3 on a 16,384-sphere specimen, the scale sigma_0 the MgO-like
# calibrated t^loc 11.852 MPa (examples/calibration; FJ_SIGMA0 [Pa] for another; the seed's Fig. 11
# used its t^loc, 6 MPa): the log
# line of each (count, mean, CoV, min, max beside the law's), a histogram CSV and a VTK file of
# the bond strengths (open strengths_m*.vtp in ParaView, colour by tensile_strength); for m = 5
# and 3 fjpost's histogram against the law (fjpost_m*/strengths.png) and its KS distance.
# usage: examples/weibull/run.sh [mpi ranks]    (after scripts/setup.sh)
#   FJ_SIGMA0  Weibull scale sigma_0 [Pa]                 [11.852e6]
#   FJ_BUILD   build directory                            [build]
#   FJ_OUT     output directory                           [examples/weibull/out]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/checks.sh" weibull   # every input checked before any work: exit 2
[ $# -le 1 ] || refuse "$# arguments: allowed at most one (MPI ranks)"
np=${1:-1}
need_ranks "$np"
build=$(need_build "${FJ_BUILD:-$here/../../build}" liggghts-fj fj_lattice fj_bonds fjpost) || exit 2
out=${FJ_OUT:-$here/out} sigma0=${FJ_SIGMA0:-11.852e6}
need_number FJ_SIGMA0 "$sigma0" 0 1e12 Pa
need_out FJ_OUT "$out"
[ "${FJ_CHECK_ONLY:-0}" = 0 ] || exit 0   # FJ_CHECK_ONLY=1: the checks alone (ladders check every entry first)
mkdir -p "$out" && cd "$out"
"$build/fj_lattice" weibull.data 16 16 16 0.001
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for m in inf 5 3; do
  mpirun -np "$np" "$build/liggghts-fj" -log "log.m$m" -echo none -var m "$m" -var sigma0 "$sigma0" -in "$here/in.weibull" > "screen.m$m" 2>&1 || {
    tail -n 20 "screen.m$m"; exit 1; }
  grep -a "^flatjoint/weibull:" "screen.m$m"
  "$build/fj_bonds" "bonds_m$m.dump" --vtk "strengths_m$m.vtp" --histogram "histogram_m$m.csv" --column "c_fjl[15]" \
    --centre "c_fjl[3],c_fjl[4],c_fjl[5]" --bins 30
  [ "$m" = inf ] && continue
  # the drawn strengths against the law (seed Fig. 11 top): fjpost_m$m/strengths.png, KS distance and p
  rm -rf "fjpost_m$m"
  "$build/fjpost" "bonds_m$m.dump" --out "fjpost_m$m" --weibull-m "$m" --weibull-sigma0 "$sigma0" > "fjpost_m$m.txt"
  awk -v m="$m" '{ v[$1] = $2 } END { printf "weibull m = %s: %d strengths, KS distance %.4g from the law (5 %% critical %.4g), p %.3g; maximum-likelihood m %.4g, sigma0 %.4g MPa\n",
    m, v["strengths"], v["ks_distance"], v["ks_critical_5pct"], v["ks_p_value"], v["weibull_m_fit"], v["weibull_sigma0_fit_Pa"] / 1e6 }' "fjpost_m$m.txt"
done
