#!/usr/bin/env bash
# Periodic homogenisation of the seed's glass / alumina model material (section 3, Fig. 7-9,
# Table 2) and of porous glass: one 20,000-sphere periodic packing; each phase calibrated in it
# with fjcalibrate (glass E 78 GPa, nu 0.206; alumina E 340 GPa, nu 0.240); FCC inclusions at the
# seed's fractions with the interface bonds as the series combination of the two phases' halves
# and, for comparison, as matrix bonds (the seed's choice); pores as removed spheres. Prints the
# table against the Voigt, Reuss and Hashin-Shtrikman bounds and plots E and nu against the
# inclusion fraction (the seed's Fig. 9) and E against porosity. Beside each probe, the exact
# static solve of the same installed cell (flatjoint/stiffness, docs/static_homogenisation.md)
# gives the full stiffness: Hill E, nu, G, the shear moduli G_ij, Zener ratio and A^U (table 2
# of table.md).
# usage: examples/homogenisation/run.sh [ranks per simulation]     (after scripts/setup.sh)
#   FJ_COUNT      spheres in the cell                              [20000]
#   FJ_SEED       packing seed                                     [1]
#   FJ_FRACTIONS  inclusion volume fractions                       ["0.123 0.248 0.335 0.566"]
#   FJ_PORES      porosities (solid volume removed)                ["0.05 0.1 0.2"]
#   FJ_OUT        output directory (replaced whole at the end)     [examples/homogenisation/out]
#   FJ_BUILD      build directory                                  [build]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/checks.sh" homogenisation   # every input checked before any work: exit 2
[ $# -le 1 ] || refuse "$# arguments: allowed at most one (ranks per simulation)"
np=${1:-1}
need_ranks "$np"
build=$(need_build "${FJ_BUILD:-$here/../../build}" liggghts-fj fj_pack fjcalibrate fjpost fj_plot fj_bounds) || exit 2
count=${FJ_COUNT:-20000} seed=${FJ_SEED:-1}
fractions=${FJ_FRACTIONS:-0.123 0.248 0.335 0.566} pores=${FJ_PORES:-0.05 0.1 0.2}
need_int FJ_COUNT "$count" 100 5000000 spheres
need_int FJ_SEED "$seed" 0
need_numbers FJ_FRACTIONS "$fractions" 0 0.74048 "(FCC inclusions)"
need_numbers FJ_PORES "$pores" 0 0.5 "(solid volume removed)"
out=${FJ_OUT:-$here/out} name=homogenisation
need_out FJ_OUT "$out"
[ "${FJ_CHECK_ONLY:-0}" = 0 ] || exit 0   # FJ_CHECK_ONLY=1: the checks alone (ladders check every entry first)
jobs=$(( $(nproc) / np > 0 ? $(nproc) / np : 1 ))
source "$here/../common/workdir.sh"   # work directory, Open MPI settings, finish_run
start=$(date +%s)
# installation gap 0.15 of the mean radius, as the tension specimens
gap=$(awk 'BEGIN { printf "%.6g", 0.15 * 0.5 * (0.5e-3 + 0.83e-3) }')
pack() { "$build/fj_pack" "$@" --count "$count" --phi 0.63 --periodic xyz --seed "$seed" --gap "$gap" | grep -v wrote; }
pack cell.data > pack.txt
for f in $fractions; do pack "inc_$f.data" --inclusions "$f" > "pack_inc_$f.txt"; done
for p in $pores; do pack "pore_$p.data" --pores "$p" > "pack_pore_$p.txt"; done
sed 's/^/  /' pack.txt

# each phase calibrated in the pure cell, the two calibrations side by side; the simulation logs
# of a previous run in $out are reused (fjcalibrate answers from them)
settings="count $count seed $seed gap $gap probes static"   # the cell and probes the logs belong to
if [ "$(cat "$out/settings.txt" 2> /dev/null)" = "$settings" ]; then
  for c in glass alumina; do
    if [ -f "$out/cal_$c/calibration.log" ]; then mkdir -p "cal_$c" && cp "$out/cal_$c/calibration.log" "cal_$c/"; fi
  done
fi
echo "$settings" > settings.txt
calib() {  # name E nu [start options]
  local fjc shown
  "$build/fjcalibrate" --work "cal_$1" --cell cell.data --E "$2" --nu "$3" --gap "$gap" --np "$np" --jobs 1 "${@:4}" > "cal_$1.txt" 2>&1 &
  fjc=$!
  # its run / done / progress lines on stderr while it runs; tail ends with it
  tail --pid="$fjc" -n +1 -F "cal_$1.txt" 2> /dev/null | grep --line-buffered "^fjcalibrate: \(run\|done\|progress\)" |
    sed -u "s/^fjcalibrate: /homogenisation: calibration of $1: /" >&2 & shown=$!
  wait "$fjc" || { wait "$shown" || true; tail -n 20 "cal_$1.txt" >&2; echo "homogenisation: calibration of $1 failed" >&2; return 1; }
  wait "$shown" || true
}
pids=()
trap 'kill "${pids[@]}" 2> /dev/null || true' EXIT   # a failed calibration or probe stops the others
calib glass 78e9 0.206 & pids+=($!)
calib alumina 340e9 0.240 --start-E 340e9 --start-K 8 & pids+=($!)
failed=0
for p in "${pids[@]}"; do wait "$p" || failed=1; done
[ "$failed" -eq 0 ] || exit 1
found() { awk -v s="$2" '$2 == s { v = $10 } END { print v }' "cal_$1.txt"; }       # parameter of a stage ('E*', 'K*'), last round
achieved() { awk -v q="$2" -F'|' '$2 ~ q { gsub(/ /, "", $4); print $4 }' "cal_$1.txt"; } # achieved value of a target
E1=$(found glass 'E*') K1=$(found glass 'K*') E2=$(found alumina 'E*') K2=$(found alumina 'K*')
[ -n "$E1" ] && [ -n "$K1" ] && [ -n "$E2" ] && [ -n "$K2" ] || { echo "homogenisation: no calibrated E*, K* in cal_*.txt" >&2; exit 1; }
ea1=$(achieved glass "^ E ") na1=$(achieved glass "^ nu ") ea2=$(achieved alumina "^ E ") na2=$(achieved alumina "^ nu ")
echo "calibrated glass:   E* $E1 Pa, K* $K1 -> E $ea1 Pa, nu $na1 ($(grep -c . cal_glass/calibration.log) simulations)"
echo "calibrated alumina: E* $E2 Pa, K* $K2 -> E $ea2 Pa, nu $na2 ($(grep -c . cal_alumina/calibration.log) simulations)"
# interface bonds: normal and shear stiffness per area of the two halves in series (equal radii)
read -r E12 K12 < <(awk -v e1="$E1" -v k1="$K1" -v e2="$E2" -v k2="$K2" 'BEGIN {
  e = 2 * e1 * e2 / (e1 + e2); s1 = e1 / k1; s2 = e2 / k2; s = 2 * s1 * s2 / (s1 + s2); printf "%.10g %.10g\n", e, e / s }')

probe() {  # dir data fraction E2 [vars]
  local dir=$1 data=$2 f=$3 e2=$4; shift 4
  mkdir -p "$dir" && (cd "$dir" && local t0=$(date +%s.%N) &&
    mpirun -np "$np" "$build/liggghts-fj" -log log -echo none -var data "../$data" -var gap "$gap" -var E1 "$E1" -var K1 "$K1" \
      -var phase1_E "$ea1" -var phase1_nu "$na1" -var phase2_E "$e2" -var phase2_nu "$na2" -var fraction "$f" "$@" \
      -in "$here/in.probe" > screen 2>&1 &&
    awk -v s="$t0" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f\n", e - s }' > wall.txt &&
    "$build/fjpost" probe_series.txt --out fjpost --no-png > fjpost.txt) ||
    { tail -n 15 "$dir/screen" >&2; echo "homogenisation: probe $dir failed" >&2; return 1; }
}
exact() {  # dir data [vars]: the static solve of the same installed cell (in.probe -var static 1)
  local dir=$1 data=$2; shift 2   # (a -var given twice keeps its first value: E1, K1 come with the vars)
  mkdir -p "$dir" && (cd "$dir" && "$build/liggghts-fj" -log log -echo none -var data "../$data" -var gap "$gap" \
      -var static 1 "$@" -in "$here/in.probe" > screen 2>&1) ||
    { tail -n 15 "$dir/screen" >&2; echo "homogenisation: static solve $dir failed" >&2; return 1; }
}
sphere_fraction() { awk '/inclusion volume fraction/ { for (i = 1; i <= NF; i++) if ($i == "fraction") print $(i + 1) }' "$1"; }
porosity() { awk '/porosity .* of the solid/ { for (i = 1; i <= NF; i++) if ($i == "porosity") print $(i + 1) }' "$1"; }
pids=()
queue() { while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 0.5; done; "$@" & pids+=($!); }
for f in $fractions; do
  fs=$(sphere_fraction "pack_inc_$f.txt")
  queue probe "series_$f" "inc_$f.data" "$fs" "$ea2" -var E2 "$E2" -var K2 "$K2" -var E12 "$E12" -var K12 "$K12"
  queue probe "matrix_$f" "inc_$f.data" "$fs" "$ea2" -var E2 "$E2" -var K2 "$K2"
done
for p in $pores; do queue probe "pore_$p" "pore_$p.data" "$(porosity "pack_pore_$p.txt")" 0; done
queue exact static_glass cell.data -var E1 "$E1" -var K1 "$K1"
queue exact static_alumina cell.data -var E1 "$E2" -var K1 "$K2"
for f in $fractions; do
  queue exact "static_series_$f" "inc_$f.data" -var E1 "$E1" -var K1 "$K1" -var E2 "$E2" -var K2 "$K2" -var E12 "$E12" -var K12 "$K12"
  queue exact "static_matrix_$f" "inc_$f.data" -var E1 "$E1" -var K1 "$K1" -var E2 "$E2" -var K2 "$K2"
done
failed=0
for p in "${pids[@]}"; do wait "$p" || failed=1; done
[ "$failed" -eq 0 ] || { echo "homogenisation: a probe failed; partial results kept in $work" >&2; exit 1; }

v() { awk -v k="$2" '$1 == k { print $2 }' "$1/fjpost.txt"; }
{
  echo "| inclusions (asked) | by sphere volume | E_ap, series interface [GPa] | HS- [GPa] | HS+ [GPa] | HS position | nu_ap | nu HS- | nu HS+ | E_ap, matrix interface [GPa] | HS position | E spread | run [s] |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  printf "| 0 | 0 | %.2f | | | | %.4f | | | | | | |\n" "$(awk -v e="$ea1" 'BEGIN { print e / 1e9 }')" "$na1"
  for f in $fractions; do
    s=series_$f m=matrix_$f
    printf "| %s | %.4f | %.2f | %.2f | %.2f | %.3f | %.4f | %.4f | %.4f | %.2f | %.3f | %.4f | %s |\n" "$f" "$(v $s fraction)" \
      "$(awk -v e="$(v $s E_mean_Pa)" 'BEGIN { print e / 1e9 }')" "$(awk -v e="$(v $s E_HS_lower_Pa)" 'BEGIN { print e / 1e9 }')" \
      "$(awk -v e="$(v $s E_HS_upper_Pa)" 'BEGIN { print e / 1e9 }')" "$(v $s E_HS_position)" "$(v $s nu_mean)" \
      "$(v $s nu_HS_lower)" "$(v $s nu_HS_upper)" "$(awk -v e="$(v $m E_mean_Pa)" 'BEGIN { print e / 1e9 }')" \
      "$(v $m E_HS_position)" "$(v $s E_directional_spread)" "$(cat $s/wall.txt)"
  done
  printf "| 1 | 1 | %.2f | | | | %.4f | | | | | | |\n" "$(awk -v e="$ea2" 'BEGIN { print e / 1e9 }')" "$na2"
  echo
  echo "| porosity | E_ap [GPa] | HS+ [GPa] | E_ap / HS+ | nu_ap | run [s] |"
  echo "| --- | --- | --- | --- | --- | --- |"
  for p in $pores; do
    d=pore_$p
    printf "| %.4f | %.2f | %.2f | %.3f | %.4f | %s |\n" "$(v $d fraction)" "$(awk -v e="$(v $d E_mean_Pa)" 'BEGIN { print e / 1e9 }')" \
      "$(awk -v e="$(v $d E_HS_upper_Pa)" 'BEGIN { print e / 1e9 }')" \
      "$(awk -v e="$(v $d E_mean_Pa)" -v h="$(v $d E_HS_upper_Pa)" 'BEGIN { print e / h }')" "$(v $d nu_mean)" "$(cat $d/wall.txt)"
  done
  echo
  echo "Full stiffness by the static solve of the same cells (flatjoint/stiffness; Hill averages; G_ij = 1/S_44, 1/S_55, 1/S_66; Zener 2 C44 / (C11 - C12), direction means; A^U universal anisotropy index; CPU seconds of the command):"
  echo
  echo "| cell | inclusions | E1, E2, E3 [GPa] | nu (mean of 6) | G23, G13, G12 [GPa] | Hill E [GPa] | Hill nu | Hill G [GPa] | Zener | A^U | solve [s] |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  flat() {  # the JSON as path=value lines (nested keys joined by /, array items by index)
    awk '{ line = $0; sub(/^ */, "", line); sub(/,$/, "", line)
      if (line ~ /^[}\]]/) { d--; next }
      key = ""; if (match(line, /^"[^"]*": */)) { key = substr(line, 2, index(substr(line, 2), "\"") - 1); line = substr(line, RLENGTH + 1) }
      else if (d > 0 && arr[d]) { key = idx[d]++ }
      if (line ~ /^[{\[]$/) { d++; name[d] = key; arr[d] = (line == "["); idx[d] = 0; next }
      path = ""; for (k = 2; k <= d; k++) path = path name[k] "/"; print path key "=" line }' "$1"
  }
  row() {  # label fraction json
    flat "$3" | awk -F= -v label="$1" -v frac="$2" '{ v[$1] = $2 } END {
      nu = (v["nu/12"] + v["nu/13"] + v["nu/21"] + v["nu/23"] + v["nu/31"] + v["nu/32"]) / 6
      printf "| %s | %s | %.2f, %.2f, %.2f | %.4f | %.2f, %.2f, %.2f | %.2f | %.4f | %.2f | %.4f | %.1e | %.1f |\n", label, frac,
        v["E_Pa/0"] / 1e9, v["E_Pa/1"] / 1e9, v["E_Pa/2"] / 1e9, nu, v["G_Pa/23"] / 1e9, v["G_Pa/13"] / 1e9, v["G_Pa/12"] / 1e9,
        v["hill/E_Pa"] / 1e9, v["hill/nu"], v["hill/G_Pa"] / 1e9, v["zener"], v["universal_anisotropy"],
        v["solver/assembly_s"] + v["solver/factor_s"] + v["solver/solve_s"] }'
  }
  row glass 0 static_glass/static.json
  for f in $fractions; do row "series interface" "$(v series_$f fraction)" "static_series_$f/static.json"; done
  for f in $fractions; do row "matrix interface" "$(v matrix_$f fraction)" "static_matrix_$f/static.json"; done
  row alumina 1 static_alumina/static.json
} > table.md

# plots: DEM points against the bounds (fj_bounds), seed Fig. 9
"$build/fj_bounds" "$ea1" "$na1" "$ea2" "$na2" --to 0.6 --steps 60 > bounds.txt
"$build/fj_bounds" "$ea1" "$na1" 0 0.2 --to 0.25 --steps 25 > bounds_pores.txt
{ echo "# dem fraction E nu"; echo "0 $ea1 $na1"; for f in $fractions; do echo "$(v series_$f fraction) $(v series_$f E_mean_Pa) $(v series_$f nu_mean)"; done; } > dem_series.txt
{ echo "# dem fraction E nu"; echo "0 $ea1 $na1"; for f in $fractions; do echo "$(v matrix_$f fraction) $(v matrix_$f E_mean_Pa) $(v matrix_$f nu_mean)"; done; } > dem_matrix.txt
awk '!/^#/ { print $1, $3, $5 }' bounds.txt > hs_upper.txt
{ echo "# dem porosity E"; echo "0 $ea1"; for p in $pores; do echo "$(v pore_$p fraction) $(v pore_$p E_mean_Pa)"; done; } > dem_pores.txt
"$build/fj_plot" bounds.txt E_fraction.png --x 1 --y 2 --yscale 1e-9 --also hs_upper.txt --also dem_series.txt --also dem_matrix.txt \
  --label "HS-" --label "HS+" --label "DEM, series interface" --label "DEM, matrix interface" \
  --xlabel "inclusion volume fraction" --ylabel "E_ap [GPa]" --title "glass / alumina, $count spheres, periodic cell" > /dev/null
awk '!/^#/ { print $1, $4 }' bounds.txt > nu_lower.txt
awk '!/^#/ { print $1, $5 }' bounds.txt > nu_upper.txt
awk '!/^#/ { print $1, $3 }' dem_series.txt > nu_series.txt
"$build/fj_plot" nu_lower.txt nu_fraction.png --x 1 --y 2 --also nu_upper.txt --also nu_series.txt \
  --label "HS-" --label "HS+" --label "DEM, series interface" --xlabel "inclusion volume fraction" --ylabel "nu_ap" \
  --title "glass / alumina, $count spheres" > /dev/null
awk '!/^#/ { print $1, $3 }' bounds_pores.txt > pores_hs_upper.txt
"$build/fj_plot" pores_hs_upper.txt E_porosity.png --x 1 --y 2 --yscale 1e-9 --also dem_pores.txt --label "HS+" --label "DEM" \
  --xlabel "porosity" --ylabel "E_ap [GPa]" --title "porous glass, $count spheres" > /dev/null
rm -f ./*.data   # the packings are remade in seconds from the seed
echo "homogenisation: total $(( $(date +%s) - start )) s" >> table.md
trap - EXIT
finish_run
cat "$out/table.md"
echo "homogenisation: results in $out (table.md, E_fraction.png, nu_fraction.png, E_porosity.png, cal_*/calibration.md)"
