#!/usr/bin/env bash
# Cyclic uniaxial tension (in.cyclic): six load-unload cycles at increasing grip strain on the
# tension example's specimen with Weibull m = 2 local strengths (seed Fig. 13-14). Prints per
# cycle the peak stress, unloading modulus, damage 1 - E / E_ap and residual strain; writes the
# stress-strain curve and the damage per cycle as PNG.
# usage: examples/cyclic/run.sh [mpi ranks]      (after scripts/setup.sh)
#   FJ_COUNT  spheres [5000]   FJ_ERATE  strain rate [1/s] [0.1]   FJ_M  Weibull modulus [2]
#   FJ_EREF   grip strain of the last cycle [5.5e-5]   FJ_SEED packing seed [7]
#   FJ_OUT    output directory (replaced whole at the end of the run) [examples/cyclic/out]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${FJ_BUILD:-$here/../../build}" && pwd)
np=${1:-1}
count=${FJ_COUNT:-5000} erate=${FJ_ERATE:-0.1} m=${FJ_M:-2} eref=${FJ_EREF:-5.5e-5} seed=${FJ_SEED:-7}
out=${FJ_OUT:-$here/out}
name=cyclic
source "$here/../common/driver.sh"   # work directory, Open MPI settings, specimen, gap
source "$here/../common/progress.sh" # progress lines on stderr while it runs (FJ_PROGRESS seconds)
progress_start "cyclic m = $m" cyclic_series.txt cycle 6 stress_Pa 1e-6 MPa "cycles started of six; later ones are longer"
start=$(date +%s.%N)
mpirun -np "$np" "$build/liggghts-fj" -log log.cyclic -echo none -var common "$here/../common" -var data specimen.data \
  -var erate "$erate" -var m "$m" -var gap "$gap" -var eref "$eref" -in "$here/in.cyclic" > screen.cyclic 2>&1 || {
  tail -n 15 screen.cyclic >&2; echo "cyclic: LIGGGHTS stopped; see $work/log.cyclic" >&2; exit 1; }
end=$(date +%s.%N)
progress_stop
grep -a "^SPECIMEN:\|^CYCLIC:" screen.cyclic
# fjpost: E_ap, unloading modulus, damage and residual strain per cycle, plots (docs/fjpost.md)
"$build/fjpost" cyclic_series.txt cyclic_bonds.dump --out fjpost > fjpost.txt
awk '$1 == "E_ap_Pa" { e = $2 } $1 == "E_ap_fit_R2" { printf "cyclic: E_ap %.2f GPa (first loading, fit R^2 %.4f)\n", e / 1e9, $2 }' fjpost.txt
printf "| cycle | peak stress [MPa] | reversal gauge strain | unloading modulus [GPa] | damage 1 - E/E_ap | residual gauge strain |\n"
printf "| --- | --- | --- | --- | --- | --- |\n"
awk -F, 'NR > 1 { printf "| %d | %.3f | %.3g | %.2f | %.3f | %.3g |\n", $1, $2 / 1e6, $3, $4 / 1e9, $5, $6 }' fjpost/cycles.csv
cp fjpost/stress_strain.png fjpost/damage.png .
awk -v s="$start" -v e="$end" -v np="$np" 'BEGIN{printf "cyclic: LIGGGHTS run %.1f s on %s MPI rank(s)\n", e - s, np}'
finish_run
echo "cyclic: results in $out (stress_strain.png, damage.png, fjpost/cycles.csv, cyclic_series.txt, cyclic_bonds.dump, fjpost/cracks.vtp)"
