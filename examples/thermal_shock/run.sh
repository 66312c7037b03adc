#!/usr/bin/env bash
# Thermal shock test (issue 16): MgO-like bars (the tension specimen of examples/common, 16 x 16 x
# 40 mm) bonded stress-free at T_w + dT, quenched into water at T_w (h on every face) for tq
# seconds of physical time, then pulled in tension: element failures from the quench and the
# retained strength against dT, for a brittle material (uniform local strength, m = inf) beside a
# Weibull one; the first dT (0 by default) is the undamaged reference of the retained fraction and
# of Hasselman's R. Prints the table and writes retained.png (strength against dT).
# usage: examples/thermal_shock/run.sh [ranks per bar]      (after scripts/setup.sh)
#   FJ_COUNT   spheres in the bar                                   [1000]
#   FJ_DTS     temperature differences [K]                          ["0 5 10 20 40 80"]
#   FJ_CASES   Weibull moduli of the local tensile strength          ["inf 3"]
#   FJ_H       heat transfer coefficient [W/(m^2 K)]                [1e4]
#   FJ_TQ      physical time of the quench [s] (then the soak to T_w) [0.3]
#   FJ_RELAX   mechanical steps per thermal increment                [800]
#   FJ_DTQ     thermal increment over the stable one                 [0.5]
#   FJ_SEED    packing seed                                          [7]
#   FJ_SIGMA0  local tensile strength t (m = inf) or Weibull scale [Pa]  [6e6]
#   FJ_GI      > 0: softening elements of this G_I [J/m^2] (G_II = 5 G_I; docs/cohesion_flatjoint.md)  [0: brittle]
#   FJ_TENSION_STOP  the tension after the quench stops when the stress falls below this x its peak
#              (softening bars have long tails; the retained strength is the peak)      [0.3]
#   FJ_JOBS    bars run at the same time                 [cores / ranks per bar, at least 1]
#   FJ_OUT     output directory (replaced whole at the end)          [examples/thermal_shock/out]
#   FJ_PROGRESS  seconds between progress lines on stderr (0: none)   [20]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/checks.sh" thermal_shock   # every input checked before any work: exit 2
[ $# -le 1 ] || refuse "$# arguments: allowed at most one (ranks per bar)"
np=${1:-1}
need_ranks "$np"
build=$(need_build "${FJ_BUILD:-$here/../../build}" liggghts-fj fj_pack fjpost fj_plot) || exit 2
count=${FJ_COUNT:-1000} dts=${FJ_DTS:-0 5 10 20 40 80} cases=${FJ_CASES:-inf 3} seed=${FJ_SEED:-7}
sigma0=${FJ_SIGMA0:-6e6} gI=${FJ_GI:-0} h=${FJ_H:-1e4} tq=${FJ_TQ:-0.3} relax=${FJ_RELAX:-800} dtq=${FJ_DTQ:-0.5}
need_int FJ_COUNT "$count" 100 5000000 spheres
need_numbers FJ_DTS "$dts" 0 2000 K "[)"
[ -z "$(printf '%s\n' $dts | sort | uniq -d)" ] || refuse "FJ_DTS: '$(printf '%s\n' $dts | sort | uniq -d | head -n 1)' given twice (each would run into the same directory)"
need_moduli FJ_CASES "$cases"
need_int FJ_SEED "$seed" 0
need_number FJ_H "$h" 0 1e8 "W/(m^2 K)" "(]"
need_number FJ_SIGMA0 "$sigma0" 0 1e13 Pa
need_number FJ_GI "$gI" 0 1e7 J/m^2 "[)"
tstop=${FJ_TENSION_STOP:-0.3}
need_number FJ_TENSION_STOP "$tstop" 0 1
need_number FJ_TQ "$tq" 0 1e4 s "(]"
need_int FJ_RELAX "$relax" 1 100000000 "mechanical steps per thermal increment"
need_number FJ_DTQ "$dtq" 0 1 "(of the stable increment)" "(]"
need_number FJ_NU "${FJ_NU:-0.12}" -1 0.5 "(Poisson's ratio)"
jobs=${FJ_JOBS:-$(( $(nproc) / np > 0 ? $(nproc) / np : 1 ))}
need_jobs FJ_JOBS "$jobs"
need_progress
out=${FJ_OUT:-$here/out}
need_out FJ_OUT "$out"
[ "${FJ_CHECK_ONLY:-0}" = 0 ] || exit 0   # FJ_CHECK_ONLY=1: the checks alone (ladders check every entry first)
name=thermal_shock
source "$here/../common/driver.sh"   # work directory, Open MPI settings, specimen, gap
source "$here/../common/progress.sh" # progress lines on stderr while a bar runs (FJ_PROGRESS seconds)
one_bar() {  # "m dT": runs in m_<m>_dT_<dT>
  local m=${1% *} dT=${1#* } dir start end run label progress_origin
  dir="m_${m}_dT_${dT}" label="thermal_shock m = $m, dT = $dT K"
  mkdir -p "$dir" && cd "$dir"
  start=$(date +%s.%N)
  mpirun -np "$np" "$build/liggghts-fj" -log log.shock -echo none -var common "$here/../common" -var here "$here" \
    -var data ../specimen.data -var gap "$gap" -var m "$m" -var dT "$dT" -var h "$h" -var tq "$tq" \
    -var relax "$relax" -var dtq "$dtq" -var sigma0 "$sigma0" -var gI "$gI" -var gII "$(awk -v g="$gI" 'BEGIN { print 5 * g }')" -var stop "$tstop" \
    -in "$here/in.shock" > screen.shock 2>&1 & run=$!
  # one watcher per phase, each on its series: the quench (physical time), the soak, the tension;
  # their lines every FJ_PROGRESS seconds from the bar's start
  progress_origin=$(date +%s)
  progress_start "$label, quench" shock_series.txt time_s "$tq" failures_tension 1 elements "then the soak and the tension"
  progress_wait_for soak_series.txt "$run"; progress_stop
  progress_start "$label, soak" soak_series.txt fraction 1 failures_tension 1 elements "then the tension"
  progress_wait_for tension_series.txt "$run"; progress_stop
  progress_start "$label, tension" tension_series.txt grip_strain 1e-3 stress_Pa 1e-6 MPa "it stops after the peak, at $tstop of it" "$tstop"
  wait "$run" || { progress_stop
    tail -n 15 screen.shock >&2; echo "thermal_shock: LIGGGHTS stopped (m = $m, dT = $dT); see $work/$dir/log.shock" >&2; return 1; }
  progress_stop
  end=$(date +%s.%N)
  grep -a "^SHOCK:\|^TENSION:" screen.shock > summary.txt
  awk -v s="$start" -v e="$end" 'BEGIN { printf "%.1f\n", e - s }' > wall.txt
  "$build/fjpost" tension_series.txt --out fjpost --no-png > fjpost.txt
  # the quench: temperatures and failures against time; spheres.vtp with temperature and damage
  "$build/fjpost" shock_series.txt shock_atoms.dump shock_bonds.dump --out shock_fjpost --title "m = $m, dT = $dT K, h $h W/(m^2 K)" > shock_fjpost.txt
}
# the apparent conductivity of this packing (a periodic cell of the same spheres and gap): the Biot number
read -r rmin rmax _ < <(awk -v n="$count" 'BEGIN { s = (5000 / n) ^ (1 / 3); printf "%.6g %.6g %.6g\n", 0.5e-3 * s, 0.83e-3 * s, 1e-4 * s }')
"$build/fj_pack" kcell.data --count "$count" --rmin "$rmin" --rmax "$rmax" --phi 0.63 --periodic xyz --seed "$seed" \
  --gap "$gap" --force > /dev/null
"$build/liggghts-fj" -log none -echo none -var data kcell.data -var gap "$gap" -in "$here/in.kstar" > kstar.txt 2>&1 ||
  { tail -5 kstar.txt >&2; echo "thermal_shock: the k* cell stopped" >&2; exit 1; }
kstar=$(sed -n 's/^KSTAR: k\* \([0-9.e+-]*\) .*/\1/p' kstar.txt)
bars=()
for m in $cases; do for dT in $dts; do bars+=("$m $dT"); done; done
run_cases one_bar "${bars[@]}"
printf "| case | dT [K] | element failures in the quench | bonds broken / partly damaged | retained strength [MPa] | retained / undamaged | E_ap after [GPa] | run [s] |\n"
printf "| --- | --- | --- | --- | --- | --- | --- | --- |\n"
plots=() labels=()
for m in $cases; do
  echo "# retained dT_K strength_Pa ratio" > "retained_m_$m.txt"
  ref=""
  for dT in $dts; do
    d="m_${m}_dT_${dT}"
    read -r fails broken partly < <(awk '/after the quench/ { for (i = 1; i <= NF; ++i) { if ($i == "tension") t = $(i + 1); if ($i == "shear") s = $(i + 1)
      if ($i == "broken") b = $(i + 1); if ($i == "damaged") p = $(i + 1) } gsub(/[;,]/, "", b); gsub(/[;,]/, "", p); gsub(/[;,]/, "", t)
      printf "%d %d %d\n", t + s, b, p }' "$d/summary.txt")
    read -r sigma eap < <(awk '{ v[$1] = $2 } END { printf "%.6g %.6g\n", v["strength_Pa"], v["E_ap_Pa"] }' "$d/fjpost.txt")
    [ -z "$ref" ] && ref=$sigma
    awk -v m="$m" -v dT="$dT" -v f="$fails" -v b="$broken" -v p="$partly" -v s="$sigma" -v r="$ref" -v e="$eap" -v t="$(cat "$d/wall.txt")" \
      'BEGIN { printf "| m = %s | %s | %d | %d / %d | %.3f | %.3f | %.2f | %s |\n", m, dT, f, b, p, s / 1e6, s / r, e / 1e9, t }'
    echo "$dT $sigma $(awk -v s="$sigma" -v r="$ref" 'BEGIN { printf "%.6g", s / r }')" >> "retained_m_$m.txt"
  done
  plots+=("retained_m_$m.txt") labels+=(--label "m = $m")
  if [ "$(echo $dts | wc -w)" -ge 2 ]; then  # dT_c needs a series
    "$build/fjpost" "retained_m_$m.txt" --out "retained_m_$m.fjpost" --no-png > "retained_m_$m.fjpost.txt"
  fi
done
also=()
for p in "${plots[@]:1}"; do also+=(--also "$p"); done
[ "$(echo $dts | wc -w)" -ge 2 ] || plots=()   # one dT: no curve to draw
[ ${#plots[@]} -eq 0 ] || "$build/fj_plot" "${plots[0]}" retained.png --x 1 --y 3 --xlabel "quench temperature difference dT [K]" \
  --ylabel "retained strength / undamaged" --title "thermal shock, $count spheres, h $h W/(m^2 K)" "${also[@]}" "${labels[@]}" > /dev/null
# Hasselman's first parameter R = sigma_t (1 - nu) / (E alpha) from the undamaged bar (the first dT of
# the first case), its Biot correction for a plate (Manson; Becher): dT_c = R (1.5 + 3.25 / beta - 0.5
# exp(-16 / beta)), beta = h a / k*, a the half thickness; nu of K* = 2 (examples/homogenisation/README.md)
nu=${FJ_NU:-0.12} alpha=13.5e-6
first="m_${cases%% *}_dT_${dts%% *}"
if [ "${dts%% *}" = 0 ]; then awk -v h="$h" -v k="$kstar" -v nu="$nu" -v a="$alpha" '{ v[$1] = $2 } END {
    half = 0.008; beta = h * half / k; R = v["strength_Pa"] * (1 - nu) / (v["E_ap_Pa"] * a)
    printf "thermal_shock: k* %.4g W/(m K) (periodic cell of the same packing), Biot h a / k* = %.3g (a = %.3g m)\n", k, beta, half
    printf "thermal_shock: Hasselman R = sigma_t (1 - nu) / (E alpha) = %.3g K (sigma_t %.4g MPa, E_ap %.4g GPa, nu %s, alpha %s /K);", R, v["strength_Pa"] / 1e6, v["E_ap_Pa"] / 1e9, nu, a
    printf " dT_c = R (1.5 + 3.25 / beta - 0.5 exp(-16 / beta)) = %.3g K\n", R * (1.5 + 3.25 / beta - 0.5 * exp(-16 / beta)) }' "$first/fjpost.txt" | tee hasselman.txt; fi
for m in $cases; do  # dT_c and the largest drop of each case (fjpost retained)
  [ -f "retained_m_$m.fjpost.txt" ] || continue
  awk -v m="$m" '{ v[$1] = $2 } END { printf "thermal_shock: m = %s: dT_c in (%s, %s] K (the last dT keeping 90 %% of the strength, the next); largest drop %.3f of the strength at %s K\n",
    m, v["dT_c_above_K"] == "" ? "-" : v["dT_c_above_K"], v["dT_c_below_K"] == "" ? "-" : v["dT_c_below_K"], v["largest_drop"], v["largest_drop_at_K"] }' "retained_m_$m.fjpost.txt"
done
finish_run
echo "thermal_shock: retained strength from the tension after the quench (fjpost); results in $out"
