#!/usr/bin/env bash
# Uniaxial tension of an MgO-like bonded random packing: uniform local tensile strength (m = inf)
# and Weibull m = 5 and m = 3 with the scale sigma_0 kept at the MgO-like calibrated t^loc, 11.852
# MPa (apparent 6.47 MPa for the target 6.5, examples/calibration; seed section 4.1, Fig. 12, where
# t^loc = sigma_0 = 6 MPa plays that part). Prints the table
# E_ap, strength, peak strain, E_s / E_ap per case and writes the curves as PNG. The cases run
# side by side on the free cores (each on `ranks` MPI ranks).
# usage: examples/tension/run.sh [ranks per case]      (after scripts/setup.sh)
#   FJ_COUNT   spheres in the 16 x 16 x 40 mm specimen (radii scale with it)  [5000]
#   FJ_ERATE   grip strain rate [1/s]                                         [0.1]
#   FJ_CASES   Weibull moduli to run                                          ["inf 5 3"]
#   FJ_SIGMA0  Weibull scale sigma_0 of every case (m = inf: the strength) [Pa] [11.852e6]
#   FJ_SEED    packing seed                                                   [7]
#   FJ_JOBS    cases run at the same time                 [cores / ranks per case, at least 1]
#   FJ_BUILD   build directory                                                [build]
#   FJ_PROGRESS  seconds between progress lines on stderr (0: none)           [20]
#   FJ_OUT     output directory (replaced whole at the end of the run)        [examples/tension/out]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/checks.sh" tension   # every input checked before any work: exit 2
[ $# -le 1 ] || refuse "$# arguments: allowed at most one (ranks per case)"
np=${1:-1}
need_ranks "$np"
build=$(need_build "${FJ_BUILD:-$here/../../build}" liggghts-fj fj_pack fjpost fj_plot) || exit 2
count=${FJ_COUNT:-5000} erate=${FJ_ERATE:-0.1} cases=${FJ_CASES:-inf 5 3} seed=${FJ_SEED:-7} sigma0=${FJ_SIGMA0:-11.852e6}
need_int FJ_COUNT "$count" 100 5000000 spheres
need_number FJ_ERATE "$erate" 0 1000 1/s "(]"
need_moduli FJ_CASES "$cases"
need_int FJ_SEED "$seed" 0
need_number FJ_SIGMA0 "$sigma0" 0 1e12 Pa
jobs=${FJ_JOBS:-$(( $(nproc) / np > 0 ? $(nproc) / np : 1 ))}
need_jobs FJ_JOBS "$jobs"
need_progress
out=${FJ_OUT:-$here/out}
need_out FJ_OUT "$out"
[ "${FJ_CHECK_ONLY:-0}" = 0 ] || exit 0   # FJ_CHECK_ONLY=1: the checks alone (ladders check every entry first)
name=tension
source "$here/../common/driver.sh"   # work directory, Open MPI settings, specimen, gap
source "$here/../common/progress.sh" # progress lines on stderr while a case runs (FJ_PROGRESS seconds)
one_case() {  # m: runs in m_$m, leaves summary.txt, wall.txt
  mkdir -p "m_$1" && cd "m_$1"
  local start end
  start=$(date +%s.%N)
  # the grip strain grows linearly to at most in.tension's maxstrain 1e-3; the run stops after the peak
  progress_start "tension m = $1" tension_series.txt grip_strain 1e-3 stress_Pa 1e-6 MPa "it stops after the peak, at 0.3 of it" 0.3
  mpirun -np "$np" "$build/liggghts-fj" -log log.tension -echo none -var common "$here/../common" \
    -var data ../specimen.data -var erate "$erate" -var m "$1" -var sigma0 "$sigma0" -var gap "$gap" -in "$here/in.tension" > screen.tension 2>&1 || {
    tail -n 15 screen.tension >&2; echo "tension: LIGGGHTS stopped (m = $1); see $work/m_$1/log.tension" >&2; return 1; }
  end=$(date +%s.%N)
  progress_stop
  grep -a "^TENSION:\|^SPECIMEN:" screen.tension > summary.txt
  awk -v s="$start" -v e="$end" 'BEGIN { printf "%.1f\n", e - s }' > wall.txt
}
run_cases one_case $cases   # side by side, $jobs at a time (examples/common/workdir.sh)
sed 's/^/  /' "m_${cases%% *}/summary.txt" | grep SPECIMEN
printf "| case | E_ap [GPa] | fit R^2 | strength [MPa] | peak gauge strain | E_s [GPa] | E_s / E_ap | grip imbalance | run [s] |\n"
printf "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n"
plots=() labels=()
for m in $cases; do
  # fjpost: E_ap, strength, E_s, crack measures, CSV, PNG (stress-strain, crack map, strengths against
  # the deck's Weibull law) and cracks.vtp (docs/fjpost.md)
  law=()
  [ "$m" = inf ] || law=(--weibull-m "$m" --weibull-sigma0 "$sigma0")
  "$build/fjpost" "m_$m/tension_series.txt" "m_$m/tension_bonds.dump" --out "m_$m/fjpost" "${law[@]}" > "m_$m/fjpost.txt"
  awk -v m="$m" -v t="$(cat "m_$m/wall.txt")" '{ v[$1] = $2 } END {
      printf "| m = %s | %.2f | %.4f | %.3f | %.3g | %.2f | %.3f | %.3f | %s |\n", m, v["E_ap_Pa"] / 1e9, v["E_ap_fit_R2"],
             v["strength_Pa"] / 1e6, v["peak_strain"], v["E_s_Pa"] / 1e9, v["E_s_over_E_ap"], v["grip_imbalance_before_peak"], t }' "m_$m/fjpost.txt"
  plots+=("m_$m/tension_series.txt") labels+=(--label "m = $m")
done
also=()
for p in "${plots[@]:1}"; do also+=(--also "$p"); done
"$build/fj_plot" "${plots[0]}" stress_strain.png --x 4 --y 5 --yscale 1e-6 --xlabel "gauge strain" --ylabel "stress [MPa]" \
  --title "uniaxial tension, $count spheres, strain rate $erate /s" "${also[@]}" "${labels[@]}" > /dev/null
finish_run
echo "tension: E_ap from the gauge strain (fit 10-50 % of the peak), E_s = peak / gauge strain at the peak (fjpost)"
echo "tension: results in $out (stress_strain.png, m_*/tension_series.txt, m_*/tension_bonds.dump, m_*/fjpost/: CSV, crack_map.png, strengths.png, cracks.vtp)"
