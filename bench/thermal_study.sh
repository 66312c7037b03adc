#!/usr/bin/env bash
# Thermal expansion of the glass / alumina composite against resolution and cooling schedule
# (issue 15; docs/thermal_validation.md; the small version is tests/thermal_composite.sh, whose
# functions and parameters this uses). Prints three tables:
#  A. per packing size N: alpha* of the 0.248 FCC-inclusion cell, Levin's alpha with its K*, the
#     error, the position in the HS-derived interval; one central inclusion at f = 0.05: spheres in
#     it, across it, p against Selsing and against the finite-fraction form; run times;
#  B. one central inclusion at N = FJ_SEL_N against its volume fraction f (fixed packing);
#  C. alpha* of the N = 2500 inclusion cell against the cooling schedule (temperature steps per
#     relaxation, ramp length) and the relaxation tolerance, with run times.
# usage: bench/thermal_study.sh [BUILD_DIR]   (niced; at most FJ_JOBS single-rank runs at once)
#   FJ_COUNTS  packing sizes for A        ["2500 5000 10000 20000"]
#   FJ_SEL_N   packing size for B         [10000]
#   FJ_SEL_F   inclusion fractions for B  ["0.1 0.05 0.025 0.0125"]
#   FJ_JOBS    simultaneous runs          [2]
#   FJ_PARTS   tables to make             ["A B C"]
#   FJ_WORK    work directory (kept)      [/tmp/thermal_study]
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../build}" && pwd) decks=$here/../tests/decks
counts=${FJ_COUNTS:-2500 5000 10000 20000} seln=${FJ_SEL_N:-10000} self=${FJ_SEL_F:-0.1 0.05 0.025 0.0125}
jobs=${FJ_JOBS:-2} parts=${FJ_PARTS:-A B C} work=${FJ_WORK:-/tmp/thermal_study}
FJ_THERMAL_LIB=1 source "$here/../tests/thermal_composite.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_hwloc_base_binding_policy=none
mkdir -p "$work" && cd "$work" || exit 1
a1=9e-6 a2=5e-6 rmean=0.665e-3
glass=(-var E1 128.71e9 -var K1 4.72) alumina=(-var E1 646.97e9 -var K1 8 -var alpha1 "$a2")
read -r E12 K12 < <(thermal_series_interface 128.71e9 4.72 646.97e9 8)
both=(-var E1 128.71e9 -var K1 4.72 -var E2 646.97e9 -var K2 8 -var E12 "$E12" -var K12 "$K12" -var alpha1 "$a1" -var alpha2 "$a2")
queue() { while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 0.5; done; "$@" & }
pack() {  # N: cell_N.data (2 types declared) and inc_N.data (0.248 FCC inclusions)
  [ -f "cell_$1.data" ] || { nice "$build/fj_pack" "cell_$1.data" --count "$1" --phi 0.63 --periodic xyz --seed 3 --gap 1e-4 > /dev/null &&
    sed -i 's/^1 atom types/2 atom types/' "cell_$1.data"; }
  [ -f "inc_$1.data" ] || nice "$build/fj_pack" "inc_$1.data" --count "$1" --phi 0.63 --periodic xyz --seed 3 --gap 1e-4 --inclusions 0.248 > /dev/null
}
run() { [ -f "$1/result" ] || thermal_cell_run "$build" "$decks" "$@" > /dev/null; }   # kept results are reused
wall() { cat "$1/wall" 2> /dev/null || echo -; }
across() { awk -v f="$2" -v r="$rmean" '$3 == "xlo" { L = $2 - $1 } END { printf "%.1f", 2 * (3 * f * L^3 / (4 * 3.14159265358979))^(1 / 3) / (2 * r) }' "$1"; }
get() { awk -v k="$2" '{ for (i = 1; i < NF; i += 2) if ($i == k) print $(i + 1) }' <<< "$1"; }

if [[ " $parts " == *" A "* ]]; then
  for n in $counts; do pack "$n"; done
  for n in $counts; do
    queue run "glass_$n" "../cell_$n.data" "${glass[@]}"; queue run "alumina_$n" "../cell_$n.data" "${alumina[@]}"
    queue run "levin_$n" "../inc_$n.data" "${both[@]}"
    queue run "sel_${n}_0.05" "../cell_$n.data" -var incr "$(thermal_inclusion_radius "cell_$n.data" 0.05)" "${both[@]}"
  done
  wait
  echo "A. resolution: glass / alumina, 0.248 FCC inclusions (Levin) and one central inclusion at f = 0.05 (Selsing); dT = -20 K, tol 1e-5"
  echo "| spheres | K* [GPa] | K_HS- [GPa] | alpha* [1e-6/K] | Levin [1e-6/K] | error | HS position | inclusion spheres | across | p [MPa] | Selsing [MPa] | error | finite-f form [MPa] | error | run [s] glass, alumina, Levin, Selsing |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  for n in $counts; do
    r=$(thermal_cell_eval "$a1" "$a2" "glass_$n" "alumina_$n" "levin_$n" "sel_${n}_0.05" 2> /dev/null) || continue
    printf "| %s | %.3f | %.3f | %.5f | %.5f | %+.2e | %+.3f | %s | %s | %.4f | %.4f | %+.2e | %.4f | %+.2e | %s, %s, %s, %s |\n" "$n" \
      "$(awk -v x="$(get "$r" Kstar)" 'BEGIN { print x / 1e9 }')" "$(awk -v x="$(get "$r" K_HS_lo)" 'BEGIN { print x / 1e9 }')" \
      "$(awk -v x="$(get "$r" alpha)" 'BEGIN { print x * 1e6 }')" "$(awk -v x="$(get "$r" alpha_levin)" 'BEGIN { print x * 1e6 }')" \
      "$(get "$r" levin_err)" "$(get "$r" hs_pos)" "$(get "$r" sel_spheres)" "$(across "cell_$n.data" 0.05)" \
      "$(awk -v x="$(get "$r" p)" 'BEGIN { print x / 1e6 }')" "$(awk -v x="$(get "$r" p_selsing)" 'BEGIN { print x / 1e6 }')" "$(get "$r" selsing_err)" \
      "$(awk -v x="$(get "$r" p_csa)" 'BEGIN { print x / 1e6 }')" "$(get "$r" csa_err)" \
      "$(wall "glass_$n")" "$(wall "alumina_$n")" "$(wall "levin_$n")" "$(wall "sel_${n}_0.05")"
  done
  echo
fi

if [[ " $parts " == *" B "* ]]; then
  n=$seln; pack "$n"
  queue run "glass_$n" "../cell_$n.data" "${glass[@]}"; queue run "alumina_$n" "../cell_$n.data" "${alumina[@]}"
  for f in $self; do queue run "sel_${n}_$f" "../cell_$n.data" -var incr "$(thermal_inclusion_radius "cell_$n.data" "$f")" "${both[@]}"; done
  wait
  echo "B. one central inclusion in the $n-sphere cell against its volume fraction"
  echo "| f (asked) | f (spheres) | inclusion spheres | across | p [MPa] | Selsing [MPa] | error | finite-f form [MPa] | error | run [s] |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  for f in $self; do
    r=$(thermal_cell_eval "$a1" "$a2" "glass_$n" "alumina_$n" - "sel_${n}_$f" 2> /dev/null) || continue
    printf "| %s | %.4f | %s | %s | %.4f | %.4f | %+.2e | %.4f | %+.2e | %s |\n" "$f" "$(get "$r" sel_fraction)" "$(get "$r" sel_spheres)" \
      "$(across "cell_$n.data" "$f")" "$(awk -v x="$(get "$r" p)" 'BEGIN { print x / 1e6 }')" \
      "$(awk -v x="$(get "$r" p_selsing)" 'BEGIN { print x / 1e6 }')" "$(get "$r" selsing_err)" \
      "$(awk -v x="$(get "$r" p_csa)" 'BEGIN { print x / 1e6 }')" "$(get "$r" csa_err)" "$(wall "sel_${n}_$f")"
  done
  echo
fi

if [[ " $parts " == *" C "* ]]; then
  n=2500; pack "$n"
  queue run "glass_$n" "../cell_$n.data" "${glass[@]}"; queue run "alumina_$n" "../cell_$n.data" "${alumina[@]}"
  cases=("1 0 1e-5" "1 0 1e-4" "1 0 1e-6" "1 2000 1e-5" "1 20000 1e-5" "4 0 1e-5" "4 2000 1e-5")
  for c in "${cases[@]}"; do read -r ts rp tl <<< "$c"
    queue run "rate_${ts}_${rp}_$tl" "../inc_$n.data" "${both[@]}" -var tsteps "$ts" -var ramp "$rp" -var tol "$tl"; done
  wait
  echo "C. cooling schedule: the $n-sphere 0.248 cell, dT = -20 K in N steps, each ramped over M time steps and relaxed to tol"
  echo "| N steps | ramp M [steps] | cooling rate [K/s] | tol | alpha* [1e-6/K] | Levin error | time steps in all (probes included) | run [s] |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
  for c in "${cases[@]}"; do read -r ts rp tl <<< "$c"; d=rate_${ts}_${rp}_$tl
    r=$(thermal_cell_eval "$a1" "$a2" "glass_$n" "alumina_$n" "$d" 2> /dev/null) || continue
    dt=$(sed -n 's/^CELL: .*time step \([0-9.e+-]*\) s$/\1/p' "$d/screen")
    rate=$(awk -v r="$rp" -v t="$ts" -v dt="$dt" 'BEGIN { if (r == 0) print "step"; else printf "%.3g", 20 / t / (r * dt) }')
    printf "| %s | %s | %s | %s | %.6f | %+.2e | %s | %s |\n" "$ts" "$rp" "$rate" "$tl" "$(awk -v x="$(get "$r" alpha)" 'BEGIN { print x * 1e6 }')" \
      "$(get "$r" levin_err)" "$(awk '{ for (i = 2; i < NF; i += 2) if ($i == "steps") print $(i + 1) }' "$d/result")" "$(wall "$d")"
  done
fi
