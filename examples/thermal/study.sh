#!/usr/bin/env bash
# Error against run time of examples/thermal (issue 15): case A cooled only (no cycle), the damage
# (failed elements) and alpha* of the cooling against the temperature step and the sphere count,
# with run times; two cases side by side (one rank each). Table in out_study/table.md.
# usage: examples/thermal/study.sh      (FJ_BUILD as run.sh; FJ_STEPS, FJ_COUNTS, FJ_CASE to change)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/checks.sh" study   # checked before any work: exit 2
[ $# -eq 0 ] || refuse "$# arguments: allowed none"
steps=${FJ_STEPS:-200 100 50} counts=${FJ_COUNTS:-1500 3000 6000} case=${FJ_CASE:-A}
need_numbers FJ_STEPS "$steps" 0 1200 K "(]"
need_ints FJ_COUNTS "$counts" 100 5000000 spheres
need_word FJ_CASE "$case" A B
dir=$here/out_study
runs=()
for d in $steps; do runs+=("3000 $d"); done
for n in $counts; do [ "$n" = 3000 ] || runs+=("$n 100"); done
for r in "${runs[@]}"; do   # every run's settings as run.sh checks them (FJ_CHECK_ONLY: nothing written)
  FJ_CHECK_ONLY=1 FJ_COUNT=${r% *} FJ_DTSTEP=${r#* } FJ_CASES=$case FJ_CYCLE=0 FJ_OUT="$dir/n${r% *}_dT${r#* }" \
    bash "$here/run.sh" 2>&1 | sed "s/^thermal: /study: /" >&2 || exit 2
done
mkdir -p "$dir"
one() {  # count dtstep
  FJ_COUNT=$1 FJ_DTSTEP=$2 FJ_CASES=$case FJ_CYCLE=0 FJ_OUT="$dir/n$1_dT$2" bash "$here/run.sh" > "$dir/n$1_dT$2.txt" 2>&1 ||
    { tail -n 5 "$dir/n$1_dT$2.txt" >&2; return 1; }
  # kept: the tables, series, probe series, fjpost text, the log (compressed), the crack map
  (cd "$dir/n$1_dT$2" && rm -rf cell.data case_*/screen case_*/bonds_cooled.dump case_*/cracks_cooled.dump* case_*/*.fjpost case_*/pair_*.txt &&
    for l in case_*/log; do [ -f "$l" ] && gzip -9f "$l"; done; true)
}
pids=()
for r in "${runs[@]}"; do
  # shellcheck disable=SC2086
  [ -f "$dir/n${r% *}_dT${r#* }/table.md" ] && continue   # kept from an earlier call
  while [ "$(jobs -rp | wc -l)" -ge 2 ]; do sleep 1; done
  one $r & pids+=($!)
done
for p in "${pids[@]}"; do wait "$p"; done
{
  echo "| spheres | dT per step [K] | temperature steps | failed elements (matrix / interface / inclusion) | broken bonds / bonds | alpha* 1500-300 K [1e-6/K] | time steps | run [s] |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
  for r in "${runs[@]}"; do
    n=${r% *} d=${r#* } c="$dir/n${n}_dT${d}/case_$case"
    awk -v n="$n" -v d="$d" -v w="$(cat "$c/wall.txt")" -v res="$(zcat -f "$c"/log* | grep -a '^COOLED:' | head -1)" '
      !/^#/ { if (!k++) { T0 = $2; e0 = $3 } T1 = $2; e1 = $3; m = $7 + $8; i = $9 + $10; c2 = $11 + $12; f = $4; st += $15 }
      END { split(res, q, " "); for (j = 1; j < length(q); j++) v[q[j]] = q[j + 1]
        printf "| %d | %d | %d | %d (%d / %d / %d) | %d / %d | %.4f | %d | %s |\n", n, d, k - 1, f, m, i, c2, v["broken"], v["bonds"], (e1 - e0) / (T1 - T0) * 1e6, v["steps"], w }' "$c/cool_series.txt"
  done
} > "$dir/table.md"
cat "$dir/table.md"
