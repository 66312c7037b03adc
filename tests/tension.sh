#!/usr/bin/env bash
# The tension example deck on a 2,500-sphere specimen:
#  (1) halving the grip strain rate from the default 0.1 /s changes the strength and E_ap by < 2 %;
#  (2) 1 vs 2 MPI ranks give the same stress-strain curve (rate 0.4 /s), before and after the
#      first element failure, within 1e-12 of the peak: the motion is identical (order-independent
#      force sums, flatjointExactSums); only the grip-force sums of the output (MPI reductions)
#      may round differently (measured 6.6e-16 before the first failure, 0 after; with
#      flatjointExactSums 0 it was 1.7e-5 before, and up to 5 % after, fracture amplifying it).
# usage: tension.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/columns.sh"   # fj_cols, fj_ncols: columns by name
ex=$here/../examples/tension
rm -rf "$work" && mkdir -p "$work" && cd "$work"
read -r _ _ gap < <(bash "$here/../examples/common/make_specimen.sh" "$build" 2500 7 specimen.data 2> pack.txt)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# separate mpirun calls side by side: without this each would pin its rank 0 to the same core
export OMPI_MCA_hwloc_base_binding_policy=none
run() {  # dir np rate
  mkdir -p "$1" && (cd "$1" && mpirun -np "$2" "$build/liggghts-fj" -log log -echo none -var common "$here/../examples/common" \
    -var data ../specimen.data -var erate "$3" -var gap "$gap" -in "$ex/in.tension" > screen 2>&1) || { tail "$1/screen"; exit 1; }
}
trap 'kill $(jobs -p) 2> /dev/null || true' EXIT   # no run left behind when a step fails
run slow 1 0.05 & pid=$!; run default 1 0.1; wait "$pid"
post() { "$build/fjpost" "$1/tension_series.txt" --out "$1/fjpost" --no-png | awk '{ v[$1] = $2 } END { print v["E_ap_Pa"], v["strength_Pa"] }'; }
read -r e1 s1 < <(post default)
read -r e2 s2 < <(post slow)
awk -v e1="$e1" -v e2="$e2" -v s1="$s1" -v s2="$s2" 'BEGIN {
  de = (e1 - e2) / e2; ds = (s1 - s2) / s2
  printf "rate 0.1 vs 0.05 /s: E_ap %.5g vs %.5g Pa (%+.2f %%), strength %.5g vs %.5g Pa (%+.2f %%)\n", e1, e2, 100 * de, s1, s2, 100 * ds
  if (de * de > 4e-4 || ds * ds > 4e-4) { print "FAIL: halving the rate changed E_ap or the strength by 2 % or more"; exit 1 } }'
run np1 1 0.4 & pid=$!; run np2 2 0.4; wait "$pid"
# the stop rule works in 500-step chunks: after fracture the two runs may stop a chunk apart, so
# only the lines both runs wrote are compared
# the columns by name from the series' title line (tests/lib/columns.sh); np2's follow np1's
cols=$(fj_cols np1/tension_series.txt step stress_Pa failures_tension failures_shear) && nc=$(fj_ncols np1/tension_series.txt) &&
  [ "$(fj_ncols np2/tension_series.txt)" = "$nc" ] || { echo "FAIL: the series do not name their columns alike"; exit 1; }
read -r cstep cstress cft cfs <<< "$cols"
paste np1/tension_series.txt np2/tension_series.txt | awk -v nc="$nc" -v cstep="$cstep" -v cs="$cstress" -v cft="$cft" -v cfs="$cfs" '!/^#/ && NF == 2 * nc {
    n++; if ($cstep != $(nc + cstep)) { print "FAIL: series lines differ in step: " $cstep " vs " $(nc + cstep); exit 1 }
    s1 = $cs; s2 = $(nc + cs); d = s1 - s2; if (d < 0) d = -d; if (s1 > pk) pk = s1; if (s2 > pk2) pk2 = s2
    if ($cft + $cfs == 0 && $(nc + cft) + $(nc + cfs) == 0) { if (d > pre) pre = d } else if (d > post) post = d }
  END {
    dp = (pk - pk2) / pk; if (dp < 0) dp = -dp
    printf "1 vs 2 ranks, %d lines: largest stress difference before the first failure %.3g of the peak, after it %.3g; peaks %.6g vs %.6g Pa (%.3g)\n", n, pre / pk, post / pk, pk, pk2, dp
    if (n < 10 || pre > 1e-12 * pk || dp > 1e-12 || post > 1e-12 * pk) { print "FAIL: 1 and 2 ranks give different curves"; exit 1 }
    print "PASS" }'
