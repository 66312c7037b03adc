#!/usr/bin/env bash
# Cyclic uniaxial tension (in.cyclic): six load-unload cycles at increasing grip strain on the
# tension example's specimen (seed Fig. 13-14), by default on the Alumina-Spinel-like material
# calibrated in examples/calibration, beside the monotonic tension of the same material and
# specimen (examples/tension/in.tension). Prints the monotonic E_ap, strength and E_s / E_ap, per
# cycle the peak stress, unloading modulus, damage 1 - E / E_ap and residual strain, and the
# secant modulus at the cyclic run's peak; writes the loops over the monotonic curve and the
# damage per cycle as PNG.
# usage: examples/cyclic/run.sh [mpi ranks]      (after scripts/setup.sh)
#   FJ_MATERIAL  spinel: Alumina-Spinel-like, fjcalibrate's E* 17.87 GPa, Weibull m = 1,
#                sigma_0 6.610 MPa (examples/calibration/README.md: E_ap 10.37 GPa, E_s / E_ap
#                0.624, strength 1.5 MPa on this 5,000-sphere specimen); m2: E* 78 GPa, m = 2,
#                sigma_0 6 MPa (the MgO-like bond with a Weibull scatter, the example before)  [spinel]
#   FJ_E, FJ_M, FJ_SIGMA0   the material's E* [Pa], Weibull modulus, scale [Pa]     [of FJ_MATERIAL]
#   FJ_EREF   grip strain of the last cycle                          [spinel 2.4e-4, m2 5.5e-5]
#   FJ_MONOTONIC  1: the monotonic tension too (run first, to a grip strain of 2 x FJ_EREF or
#             0.3 of its peak after it), 0: not                    [1]
#   FJ_COUNT  spheres [5000]   FJ_ERATE  strain rate [1/s] [0.1]   FJ_SEED packing seed [7]
#   FJ_PROGRESS  seconds between progress lines on stderr (0: none) [20]
#   FJ_OUT    output directory (replaced whole at the end of the run) [examples/cyclic/out]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/checks.sh" cyclic   # every input checked before any work: exit 2
[ $# -le 1 ] || refuse "$# arguments: allowed at most one (MPI ranks)"
np=${1:-1}
need_ranks "$np"
build=$(need_build "${FJ_BUILD:-$here/../../build}" liggghts-fj fj_pack fjpost fj_plot) || exit 2
material=${FJ_MATERIAL:-spinel}
need_word FJ_MATERIAL "$material" spinel m2
case $material in
  # Ewave: the intact material's E_ap (m = inf) for the printed wave transit time (examples/common/specimen.in);
  # spinel: 10.36 GPa at E* 14.23 GPa (examples/calibration's E* stage) x 17.87 / 14.23, E_ap being linear in E*
  spinel) E0=17.87e9 m0=1 s0=6.610e6 eref0=2.4e-4 ewave=13.0e9 title="Alumina-Spinel-like" ;;
  m2) E0=78e9 m0=2 s0=6e6 eref0=5.5e-5 ewave=56.9e9 title="MgO-like bond, Weibull" ;;
esac
fjE=${FJ_E:-$E0} m=${FJ_M:-$m0} sigma0=${FJ_SIGMA0:-$s0} eref=${FJ_EREF:-$eref0} monotonic=${FJ_MONOTONIC:-1}
count=${FJ_COUNT:-5000} erate=${FJ_ERATE:-0.1} seed=${FJ_SEED:-7}
need_number FJ_E "$fjE" 0 1e13 Pa
need_number FJ_M "$m" 0 1000 "" "(]"
need_number FJ_SIGMA0 "$sigma0" 0 1e12 Pa
need_number FJ_EREF "$eref" 0 0.01 "" "(]"
need_word FJ_MONOTONIC "$monotonic" 0 1
need_int FJ_COUNT "$count" 100 5000000 spheres
need_number FJ_ERATE "$erate" 0 1000 1/s "(]"
need_int FJ_SEED "$seed" 0
need_progress
out=${FJ_OUT:-$here/out}
need_out FJ_OUT "$out"
[ "${FJ_CHECK_ONLY:-0}" = 0 ] || exit 0   # FJ_CHECK_ONLY=1: the checks alone (ladders check every entry first)
name=cyclic
source "$here/../common/driver.sh"   # work directory, Open MPI settings, specimen, gap
source "$here/../common/progress.sh" # progress lines on stderr while it runs (FJ_PROGRESS seconds)
material_vars=(-var fjE "$fjE" -var m "$m" -var sigma0 "$sigma0" -var Ewave "$ewave")
echo "cyclic: $material ($title): E* $fjE Pa, Weibull m $m, sigma_0 $sigma0 Pa; last cycle to grip strain $eref"
if [ "$monotonic" = 1 ]; then
  mkdir -p tension && cd tension
  progress_start "cyclic $material, monotonic tension" tension_series.txt grip_strain "$(awk -v e="$eref" 'BEGIN { print 2 * e }')" stress_Pa 1e-6 MPa "it stops there, or after the peak at 0.3 of it" 0.3
  start=$(date +%s.%N)
  mpirun -np "$np" "$build/liggghts-fj" -log log.tension -echo none -var common "$here/../common" -var data ../specimen.data \
    -var erate "$erate" -var gap "$gap" "${material_vars[@]}" -var maxstrain "$(awk -v e="$eref" 'BEGIN { print 2 * e }')" \
    -in "$here/../tension/in.tension" > screen.tension 2>&1 || {
    tail -n 15 screen.tension >&2; echo "cyclic: LIGGGHTS stopped (monotonic tension); see $work/tension/log.tension" >&2; exit 1; }
  end=$(date +%s.%N)
  progress_stop
  # the drawn strengths against the deck's Weibull law too (strengths.png, KS distance)
  "$build/fjpost" tension_series.txt tension_bonds.dump --out fjpost --weibull-m "$m" --weibull-sigma0 "$sigma0" > fjpost.txt
  awk -v s="$start" -v e="$end" '{ v[$1] = $2 } END {
      printf "cyclic: monotonic tension: E_ap %.2f GPa (fit R^2 %.4f), strength %.3f MPa at gauge strain %.3g, E_s %.2f GPa, E_s / E_ap %.3f (run %.1f s)\n",
             v["E_ap_Pa"] / 1e9, v["E_ap_fit_R2"], v["strength_Pa"] / 1e6, v["peak_strain"], v["E_s_Pa"] / 1e9, v["E_s_over_E_ap"], e - s }' fjpost.txt
  cd ..
fi
progress_start "cyclic $material" cyclic_series.txt cycle 6 stress_Pa 1e-6 MPa "cycles started of six; later ones are longer"
start=$(date +%s.%N)
mpirun -np "$np" "$build/liggghts-fj" -log log.cyclic -echo none -var common "$here/../common" -var data specimen.data \
  -var erate "$erate" "${material_vars[@]}" -var gap "$gap" -var eref "$eref" -in "$here/in.cyclic" > screen.cyclic 2>&1 || {
  tail -n 15 screen.cyclic >&2; echo "cyclic: LIGGGHTS stopped; see $work/log.cyclic" >&2; exit 1; }
end=$(date +%s.%N)
progress_stop
grep -a "^SPECIMEN:\|^CYCLIC:" screen.cyclic
# fjpost: E_ap, unloading modulus, damage and residual strain per cycle, plots (docs/fjpost.md)
"$build/fjpost" cyclic_series.txt cyclic_bonds.dump --out fjpost > fjpost.txt
awk '$1 == "E_ap_Pa" { e = $2 } $1 == "E_ap_fit_R2" { printf "cyclic: E_ap %.2f GPa (first loading, fit R^2 %.4f)\n", e / 1e9, $2 }' fjpost.txt
# per cycle also the stress at the reversal, the monotonic curve's stress at the same gauge strain (linear
# between its rows; "-" without it) and the bonds broken after the unloading (the deck's CYCLE lines)
sed -n 's/^CYCLE: \([0-9]*\) reversal at .*, gauge strain \([^ ,]*\), stress \([^ ]*\) Pa.*/\1 \2 \3/p' screen.cyclic > reversals.txt
sed -n 's/^CYCLE: \([0-9]*\) unloaded .*, broken \([0-9]*\)$/\1 \2/p' screen.cyclic > broken.txt
mono=tension/tension_series.txt
[ -f "$mono" ] || mono=/dev/null
awk 'FILENAME == ARGV[1] { g[$1] = $2; s[$1] = $3; n = $1; next } FILENAME == ARGV[2] { b[$1] = $2; next }
     /^#/ { next } NF >= 5 { ++m; x[m] = $4; y[m] = $5 }
     END { for (k = 1; k <= n; ++k) { t = "-"
             for (i = 2; i <= m; ++i) if (x[i - 1] <= g[k] && g[k] <= x[i] && x[i] > x[i - 1]) {
               t = sprintf("%.6g", (y[i - 1] + (y[i] - y[i - 1]) * (g[k] - x[i - 1]) / (x[i] - x[i - 1])) / 1e6); break }
             printf "%d %.6g %s %s\n", k, s[k] / 1e6, t, b[k] } }' reversals.txt broken.txt "$mono" > per_cycle.txt
bonds=$(sed -n 's/^SPECIMEN: [0-9]* spheres, \([0-9]*\) bonds.*/\1/p' screen.cyclic)
printf "| cycle | peak stress [MPa] | reversal gauge strain | stress at the reversal (monotonic there) [MPa] | unloading modulus [GPa] | damage 1 - E/E_ap | residual gauge strain | bonds broken (of %s) |\n" "$bonds"
printf "| --- | --- | --- | --- | --- | --- | --- | --- |\n"
awk -F, 'FILENAME == ARGV[1] { split($0, f, " "); r[f[1]] = sprintf("%.3f (%s)", f[2], f[3] == "-" ? "-" : sprintf("%.3f", f[3])); nb[f[1]] = f[4]; next }
  FNR > 1 { printf "| %d | %.3f | %.3g | %s | %.2f | %.3f | %.3g | %s |\n", $1, $2 / 1e6, $3, r[$1], $4 / 1e9, $5, $6, nb[$1] }' per_cycle.txt fjpost/cycles.csv
awk '$3 != "-" { d = 100 * ($2 / $3 - 1); printf "%s cycle %d %+.2f %%", (NR > 1 ? "," : "cyclic: stress at the reversal over the monotonic curve at the same gauge strain:"), $1, d; any = 1 }
     END { if (any) print "" }' per_cycle.txt
# the seed's measure on its cyclic curve (Fig. 13): the secant modulus at the highest stress of the
# whole cyclic run over E_ap of the first loading
awk '/^#/ { next } NF >= 5 && $5 > pk { pk = $5; ep = $4 } END { printf "%.9g %.9g\n", pk, ep }' cyclic_series.txt > peak.txt
read -r cpk cep < peak.txt
awk -v pk="$cpk" -v ep="$cep" '$1 == "E_ap_Pa" { printf "cyclic: peak of the cyclic run %.3f MPa at gauge strain %.3g: secant E_s %.2f GPa, E_s / E_ap %.3f (seed Fig. 13: 6.47 / 10.37 GPa = 0.624)\n",
  pk / 1e6, ep, pk / ep / 1e9, pk / ep / $2 }' fjpost.txt
cp fjpost/damage.png .
# the loops over the monotonic curve of the same material (gauge strain, stress: columns 4 and 5 of both series)
also=() labels=(--label "six cycles")
[ "$monotonic" = 1 ] && also=(--also tension/tension_series.txt) labels+=(--label "monotonic tension")
"$build/fj_plot" cyclic_series.txt stress_strain.png --x 4 --y 5 --yscale 1e-6 --xlabel "gauge strain" --ylabel "stress [MPa]" \
  --title "cyclic tension, $title (E* $(awk -v e="$fjE" 'BEGIN { printf "%.4g", e / 1e9 }') GPa, m $m), $count spheres" \
  "${also[@]}" "${labels[@]}" > /dev/null
awk -v s="$start" -v e="$end" -v np="$np" 'BEGIN{printf "cyclic: LIGGGHTS run %.1f s on %s MPI rank(s)\n", e - s, np}'
finish_run
echo "cyclic: results in $out (stress_strain.png: the loops over the monotonic curve, damage.png, fjpost/cycles.csv, cyclic_series.txt, cyclic_bonds.dump, fjpost/cracks.vtp, tension/)"
