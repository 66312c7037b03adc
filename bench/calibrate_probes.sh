#!/usr/bin/env bash
# fjcalibrate with --probes dynamic and --probes static on the same targets (docs/fjcalibrate.md,
# --probes): the 1,000-sphere periodic cell of tests/calibrate.sh (fj_pack seed 11), targets E and
# nu measured by the dynamic probes of E* 100 GPa, K* 5; prints each calibration's E*, K*, the
# number of simulations and the wall time (one job at a time, nice 19).
# usage: bench/calibrate_probes.sh [BUILD_DIR]
set -euo pipefail
build=$(cd "${1:-$(dirname "$0")/../build}" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_hwloc_base_binding_policy=none
"$build/fj_pack" cell.data --count 1000 --phi 0.63 --periodic xyz --seed 11 > /dev/null
mkdir truth && (cd truth && mpirun -np 1 "$build/liggghts-fj" -log none -echo none -var data ../cell.data -var E1 100e9 -var K1 5 \
  -in "$here/../examples/homogenisation/in.probe" > screen 2>&1 && "$build/fjpost" probe_series.txt --out fp --no-png > fjpost.txt)
E=$(awk '$1 == "E_mean_Pa" { print $2 }' truth/fjpost.txt) nu=$(awk '$1 == "nu_mean" { print $2 }' truth/fjpost.txt)
echo "targets (dynamic probes of E* 100 GPa, K* 5): E $E Pa, nu $nu"
for p in dynamic static; do
  s=$(date +%s.%N)
  nice -n 19 "$build/fjcalibrate" --work "cal_$p" --cell cell.data --E "$E" --nu "$nu" --tol-E 0.005 --tol-nu 0.002 --probes "$p" \
    --jobs 1 > "$p.txt" 2>&1 || { cat "$p.txt"; exit 1; }
  awk -v p="$p" -v t="$(awk -v s="$s" -v e="$(date +%s.%N)" 'BEGIN { print e - s }')" '$2 == "K*" { K = $10 } $2 == "E*" { E = $10 }
    /^simulations:/ { n = $4 } END { printf "%-8s E* %s Pa, K* %s, %s simulations run, %.1f s\n", p, E, K, n, t }' "$p.txt"
done
