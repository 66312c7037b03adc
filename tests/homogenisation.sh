#!/usr/bin/env bash
# The homogenisation probe deck (examples/homogenisation/in.probe):
#  (1) periodic FCC lattice of touching spheres: E and nu of the normal block equal the lattice
#      closed form (affine, exact for a Bravais lattice): C11 = (k_n + k_s) / (sqrt 2 R),
#      C12 = (k_n - k_s) / (2 sqrt 2 R), k_n = E* pi R^2 / (2 R), k_s = k_n / K*; within 1e-3;
#  (2) periodic simple-cubic lattice: C11 = k_n / (2 R) = pi E* / 4, C12 = 0; within 1e-3;
#  (3) a 2,500-sphere random cell on 1 and 2 MPI ranks: E_mean within 1e-4 and nu_mean within 1e-4
#      (relaxation tolerance 1e-4 and damping round-off; the probe stresses differ by 4.9e-9 measured);
#  (4) a glass / alumina cell (25 % inclusions, E*2 / E*1 = 340 / 78, interface bonds the series
#      combination of the two halves) follows the HS lower bound: fjpost's E_HS_position (0 on
#      HS-, 1 on HS+) in [-0.1, 1] (-0.056 measured on this 2,500-sphere cell, E 0.8 % below HS-;
#      -0.031 and 0.45 % at 20,000 spheres: the discrete bond network's resolution error).
# usage: homogenisation.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
deck=$here/../examples/homogenisation/in.probe
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_hwloc_base_binding_policy=none
probe() {  # dir np data [vars...]: runs the deck in dir, leaves dir/fjpost.txt
  local dir=$1 np=$2 data=$3; shift 3
  mkdir -p "$dir" && (cd "$dir" && mpirun -np "$np" "$build/liggghts-fj" -log log -echo none -var data "../$data" "$@" \
    -in "$deck" > screen 2>&1 && "$build/fjpost" probe_series.txt --out fjpost --no-png > fjpost.txt) || { tail "$dir/screen"; exit 1; }
}
value() { awk -v k="$2" '$1 == k { print $2 }' "$1/fjpost.txt"; }
check() {  # name got expected rel_tol
  awk -v n="$1" -v g="$2" -v e="$3" -v t="$4" 'BEGIN { d = (g - e) / (e == 0 ? 1 : e); if (d < 0) d = -d
    printf "%s: %.7g, expected %.7g (difference %.2g, tolerance %g)\n", n, g, e, d, t
    if (!(d <= t)) { print "FAIL: " n; exit 1 } }'
}
trap 'kill $(jobs -p) 2> /dev/null || true' EXIT

# (1) FCC, 4 x 4 x 4 cells, R = 1 mm, K* = 2
"$build/fj_lattice" fcc.data 4 4 4 0.001 0 1 && sed -i 's/^2 atom types/1 atom types/' fcc.data
probe fcc 1 fcc.data -var gap 1e-6 -var K1 2
read -r e_fcc nu_fcc < <(awk 'BEGIN { pi = 3.14159265358979; E = 78e9; K = 2; R = 1e-3
  kn = E * pi * R * R / (2 * R); ks = kn / K; c11 = (kn + ks) / (sqrt(2) * R); c12 = (kn - ks) / (2 * sqrt(2) * R)
  printf "%.10g %.10g\n", (c11 - c12) * (c11 + 2 * c12) / (c11 + c12), c12 / (c11 + c12) }')
check "FCC lattice E" "$(value fcc E_mean_Pa)" "$e_fcc" 1e-3
check "FCC lattice nu" "$(value fcc nu_mean)" "$nu_fcc" 1e-3

# (2) simple cubic, 6 x 6 x 6, spacing 2R = 2 mm
awk 'BEGIN { n = 6; a = 0.002; printf "simple cubic lattice\n\n%d atoms\n1 atom types\n\n", n * n * n
  for (d = 0; d < 3; d++) printf "0 %.17g %slo %shi\n", n * a, substr("xyz", d + 1, 1), substr("xyz", d + 1, 1)
  printf "\nAtoms\n\n"; id = 0
  for (k = 0; k < n; k++) for (j = 0; j < n; j++) for (i = 0; i < n; i++)
    printf "%d 1 %.17g 2500 %.17g %.17g %.17g\n", ++id, a, (i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a }' > sc.data
probe sc 1 sc.data -var gap 1e-6
check "SC lattice E" "$(value sc E_mean_Pa)" "$(awk 'BEGIN { printf "%.10g", 3.14159265358979 * 78e9 / 4 }')" 1e-3
awk -v nu="$(value sc nu_mean)" 'BEGIN { printf "SC lattice nu: %.3g, expected 0\n", nu; if (nu * nu > 1e-6) { print "FAIL: SC lattice nu"; exit 1 } }'

# (3) random cell, 1 vs 2 ranks
"$build/fj_pack" cell.data --count 2500 --phi 0.63 --periodic xyz --seed 3 > /dev/null
probe np1 1 cell.data & pid=$!; probe np2 2 cell.data; wait "$pid"
check "1 vs 2 ranks E_mean" "$(value np2 E_mean_Pa)" "$(value np1 E_mean_Pa)" 1e-4
check "1 vs 2 ranks nu_mean" "$(value np2 nu_mean)" "$(value np1 nu_mean)" 1e-4

# (4) glass matrix with 25 % alumina inclusions (uncalibrated local values): E inside the HS bounds
"$build/fj_pack" inc.data --count 2500 --phi 0.63 --periodic xyz --seed 3 --inclusions 0.25 > pack.txt
f=$(awk '/inclusion volume fraction/ { for (i = 1; i <= NF; i++) if ($i == "fraction") print $(i + 1) }' pack.txt)
probe inc 1 inc.data -var E2 340e9 -var E12 "$(awk 'BEGIN { printf "%.10g", 2 * 78e9 * 340e9 / (78e9 + 340e9) }')" -var phase1_E "$(value np1 E_mean_Pa)" -var phase1_nu "$(value np1 nu_mean)" \
  -var phase2_E "$(awk -v e="$(value np1 E_mean_Pa)" 'BEGIN { printf "%.10g", e * 340 / 78 }')" -var phase2_nu "$(value np1 nu_mean)" -var fraction "$f"
awk '$1 == "E_HS_position" { printf "glass / alumina (fraction %s): E at HS position %s (0 = HS-, 1 = HS+)\n", f, $2
  ok = 1; if (!($2 >= -0.1 && $2 <= 1)) { print "FAIL: E does not follow the HS bounds"; exit 1 } }
  END { if (!ok) { print "FAIL: no bounds reported"; exit 1 } }' f="$f" inc/fjpost.txt
echo PASS
