#!/usr/bin/env bash
# Static homogenisation solvers against cell size (bench/README.md, "Static homogenisation"):
# fj_pack periodic cells (phi 0.63, seed 1), bonds installed (gap 1e-4 m), then flatjoint/stiffness
# with each solver; one core (serial run), nice 19. Prints one row per cell and solver: spheres,
# unknowns, CPU seconds of the bond tangents, of the whole assembly (tangents, K, coarse space,
# right-hand sides), of the factor or preconditioner set-up and of the solves of the six unit
# strains, CG iterations (most over the six), coarse unknowns (cg-twolevel), CHOLMOD's peak memory
# (factor or coarse factor), the process's CPU seconds (user + sys) and peak RSS; C_err: the
# largest |C_ij - C_ij(ref)| / C11 against the first solver of the row's cell (the reference).
# usage: bench/static_solvers.sh [BUILD_DIR] [COUNTS...]   (default counts 2500 20000 200000)
#   CELLS=DIR    take DIR/pN.data (fj_pack ... --seed 1, 2 atom types) instead of packing anew
#   SOLVERS="S..." solvers per cell, the first the reference [N <= 2500: cholmod cg cg-twolevel;
#                N <= 50000: cg-twolevel(tol 1e-12) cg cg-twolevel; larger: cg-twolevel]
#   TOL=X        tolerance of the iterative solvers [1e-8];  AGG=N  spheres per aggregate [auto]
#   a solver may carry its tolerance: cg-twolevel:1e-12
set -euo pipefail
build=$(cd "${1:-$(dirname "$0")/../build}" && pwd); shift || true
counts=("$@")
[ $# -eq 0 ] && counts=(2500 20000 200000)
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
jget() { awk -v k="\"$2\"" '$1 == k":" { v = $2; sub(/,$/, "", v); gsub(/"/, "", v); print v; exit }' "$1"; }
cvals() { awk '/"C_components_Pa"/ { f = 1; next } f && /}/ { exit } f { v = $2; sub(/,$/, "", v); print v }' "$1"; }
printf "%9s %9s %-22s %8s %8s %8s %8s %5s %7s %8s %8s %8s %8s\n" spheres unknowns solver tangents assembly factor solve iter coarse chol_MB cpu_s rss_MB C_err
for n in "${counts[@]}"; do
  if [ -n "${CELLS:-}" ] && [ -f "$CELLS/p$n.data" ]; then
    cp "$CELLS/p$n.data" "$tmp/p.data"
  else
    nice -n 19 "$build/fj_pack" "$tmp/p.data" --count "$n" --phi 0.63 --periodic xyz --seed 1 --force > /dev/null
    sed -i 's/^1 atom types/2 atom types/' "$tmp/p.data"
  fi
  if [ -n "${SOLVERS:-}" ]; then read -r -a solvers <<< "$SOLVERS"
  elif [ "$n" -le 2500 ]; then solvers=(cholmod cg cg-twolevel)
  elif [ "$n" -le 50000 ]; then solvers=(cg-twolevel:1e-12 cg cg-twolevel)
  else solvers=(cg-twolevel); fi
  ref=""
  for st in "${solvers[@]}"; do
    s=${st%%:*} tol=${TOL:-1e-8}
    [ "$st" != "$s" ] && tol=${st#*:}
    (cd "$tmp" && /usr/bin/time -f "%U %S %M" -o rss nice -n 19 "$build/liggghts-fj" -log none -echo none -var data p.data \
      -var solver "$s" -var tol "$tol" -var agg "${AGG:-auto}" -in "$here/static.in" > screen 2>&1) || { tail "$tmp/screen"; exit 1; }
    j=$tmp/static_$s.json
    cvals "$j" > "$tmp/c_now"
    if [ -z "$ref" ]; then cp "$tmp/c_now" "$tmp/c_ref"; ref=1; fi
    err=$(paste "$tmp/c_ref" "$tmp/c_now" | awk 'NR == 1 { c11 = $1 } { d = $2 - $1; if (d < 0) d = -d; if (d > m) m = d } END { printf "%.1e", m / c11 }')
    peak=$(jget "$j" peak_bytes) cpeak=$(jget "$j" coarse_peak_bytes)
    printf "%9d %9d %-22s %8.2f %8.2f %8.2f %8.2f %5d %7d %8.1f %8.1f %8.1f %8s\n" "$n" "$(jget "$j" unknowns)" "$s (tol $tol)" \
      "$(jget "$j" tangent_s)" "$(jget "$j" assembly_s)" "$(jget "$j" factor_s)" "$(jget "$j" solve_s)" "$(jget "$j" iterations)" \
      "$(jget "$j" coarse_unknowns)" "$(awk -v a="$peak" -v b="$cpeak" 'BEGIN { print (a + b) / 1048576 }')" \
      "$(awk '{ print $1 + $2 }' "$tmp/rss")" "$(awk '{ print $3 / 1024 }' "$tmp/rss")" "$err"
  done
done
