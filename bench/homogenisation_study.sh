#!/usr/bin/env bash
# Error against run time of the periodic homogenisation probes (issue 7): E and nu of the
# pure-matrix cell (E* 78 GPa, K* 2, gap 0.15 of the mean radius) against the sphere count
# (2,500 to 40,000, the radii fixed, so the cell grows) and against the relaxation length (steps
# per relaxation chunk; a probe stops when its stress changes by less than tol over a chunk),
# with run times. Two single-rank runs side by side.
# usage: bench/homogenisation_study.sh [out_dir]       prints a Markdown table
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$here/../build
out=$(realpath -m "${1:-$here/out/homogenisation}")
rm -rf "$out" && mkdir -p "$out" && cd "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_hwloc_base_binding_policy=none
gap=9.975e-05
counts=${FJ_COUNTS:-2500 5000 10000 20000 40000}
one() {  # count tol chunk
  local d=n$1_t$2_c$3
  mkdir -p "$d" && cd "$d"
  "$build/fj_pack" cell.data --count "$1" --phi 0.63 --periodic xyz --seed 1 > pack.txt
  local t0 t1
  t0=$(date +%s.%N)
  "$build/liggghts-fj" -log none -echo none -var data cell.data -var gap "$gap" -var tol "$2" -var chunk "$3" -in "$here/../examples/homogenisation/in.probe" > screen 2>&1
  t1=$(date +%s.%N)
  "$build/fjpost" probe_series.txt --out fp --no-png > fjpost.txt
  awk -v n="$1" -v tol="$2" -v chunk="$3" -v t="$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')" \
    -v steps="$(awk '!/^#/ { s += $14 } END { print s }' probe_series.txt)" '{ v[$1] = $2 } END {
    printf "| %d | %d | %g | %.4f | %.4f | %.4f | %s | %s |\n", n, chunk, tol, v["E_mean_Pa"] / 1e9, v["nu_mean"], v["E_directional_spread"], steps, t }' fjpost.txt > row.txt
  rm -f cell.data
}
jobs_list=()
for n in $counts; do jobs_list+=("$n 1e-4 500"); done
for n in 5000 20000; do jobs_list+=("$n 1e-6 500" "$n 1e-4 100" "$n 1e-4 25"); done
for j in "${jobs_list[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge 2 ]; do sleep 0.5; done
  (one $j) &
done
wait
echo "| spheres | chunk [steps] | tol | E [GPa] | nu | E directional spread | relaxation steps (3 probes) | run [s] |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
for j in "${jobs_list[@]}"; do set -- $j; cat "n$1_t$2_c$3/row.txt"; done
