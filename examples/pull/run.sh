#!/usr/bin/env bash
# Pulls a small bonded specimen apart (in.pull) and prints its bond counts.
# usage: examples/pull/run.sh [mpi ranks]    (after scripts/setup.sh)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$here/../../build
np=${1:-1}
vpull=${FJ_VPULL:-0.01}   # grip speed [m/s]; the run is as long as it takes to reach strain 1.8e-4
out=${FJ_OUT:-$here/out}
mkdir -p "$out" && cd "$out"
"$build/fj_lattice" pull.data 5 5 12 0.001 0.05 0.95 15485863
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
start=$(date +%s.%N)
steps=$(awk -v v="$vpull" 'BEGIN { printf "%d", 20000 * 0.01 / v }')
mpirun -np "$np" "$build/liggghts-fj" -log log.pull -echo none -var vpull "$vpull" -var steps "$steps" \
  -in "$here/in.pull" > screen.pull 2>&1 || {
  tail -n 20 screen.pull; echo "pull: LIGGGHTS stopped; see $out/log.pull"; exit 1; }
end=$(date +%s.%N)
grep -a -E "^flatjoint:|^PULL:" screen.pull
# apparent modulus: least-squares slope through the origin of the curve below 40 % of the peak,
# before the peak; strength: peak stress; secant modulus at the peak (formulas.md)
awk '!/^#/ { n++; e[n] = $1; s[n] = $2; if ($2 > pk) { pk = $2; ipk = n } }
     !/^#/ && n <= ipk { q += $6; nq++ }
     END { for (i = 1; i <= ipk; i++) if (s[i] <= 0.4 * pk) { sxy += e[i] * s[i]; sxx += e[i] * e[i]; m++ }
           printf "PULL: grip speed '"$vpull"' m/s; mean grip-force imbalance before the peak %.3g (0 = quasi-static)\n", q / nq;
           eap = sxy / sxx; es = pk / e[ipk];
           printf "PULL: apparent Young modulus E_ap %.4g GPa (fit of %d points below 40 %% of the peak)\n", eap / 1e9, m;
           printf "PULL: apparent tensile strength %.4g MPa at strain %.4g; secant modulus E_s %.4g GPa; E_s / E_ap %.3f\n",
                  pk / 1e6, e[ipk], es / 1e9, es / eap }' pull_series.txt
"$build/fj_plot" pull_series.txt stress_strain.png --x 1 --y 2 --yscale 1e-6 --xlabel "strain" \
  --ylabel "stress [MPa]" --title "uniaxial tension, 3,484 flat joints" > /dev/null
echo "PULL: stress-strain curve in $out/stress_strain.png"

awk -v s="$start" -v e="$end" -v np="$np" -v out="$out" 'BEGIN{printf "PULL: wall time %.1f s on %s MPI rank(s); log in %s\n", e - s, np, out}'
