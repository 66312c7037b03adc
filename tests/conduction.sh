#!/usr/bin/env bash
# Heat conduction through flat joints against closed forms (tests/decks/conduction.in;
# docs/fix_flatjoint_conduction.md):
#  1. a chain of 40 spheres, sphere 1 held at 400 K from t = 0, the rest at 300 K, the far end
#     insulated, 90 s: the temperatures equal the exact solution of the explicit scheme (discrete
#     modes sin(beta i), each times (1 - dt lambda) per increment) to 1e-10 of dT, and the
#     continuum Fourier series of the slab to 5e-4 of dT (the h^2 error of the chain);
#  2. periodic simple-cubic cell under a gradient g: mean flux -k* g, k* = pi k / 4, to 1e-12;
#  3. a random periodic cell (2,500 spheres): single-phase k* below its affine (uniform gradient)
#     estimate, a variational upper bound; glass / alumina (k 1.1 / 30 W/(m K), interface bonds
#     2 k1 k2 / (k1 + k2)) with 4 inclusions (f 0.2485): k* within the Hashin-Shtrikman bounds of
#     the single-phase cells' k* (an allowance of 1 % below the lower one: the sphere-resolved
#     interface);
#  4. a slab periodic in x, y (box held), its two outer layers quenched by 200 K, the inside
#     conducting, 3 increments: each layer's in-plane stress is -C11 (1 + e) e for its own
#     temperature, e = alpha (T - T_ref), C11 = pi E*/4 (simple cubic: nu = 0), to 1e-9; at the
#     quenched surface that is E alpha dT / (1 - nu) (1 - alpha dT), Biot -> infinity;
#  6. a random-packing plate (1,500 spheres, periodic in x, y, box held) with its outer 30 % at each
#     face cooled by 200 K: the skins' in-plane stress equals M_b alpha dT (biaxial modulus from the
#     exact static stiffness of a periodic cell of the same packing) to 3 %, the warm core none;
#  5. a bi-phase block with expansion, convection (h 5000 W/(m^2 K)) and conduction: byte-identical
#     on 1 and 2 ranks and continued from a restart written on 2 ranks halfway, a quarter into the
#     ramp of an increment (ramp yes: the increment's change reaches the spheres over its N steps).
# usage: conduction.sh BUILD_DIR DECKS_DIR WORK_DIR
set -uo pipefail
build=$1 decks=$2 work=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$here/lib/deck_test.sh"
run() {  # run NAME RANKS ARGS...: in its own directory, the report line on stdout
  mkdir -p "$1" && (cd "$1" && mpirun -np "$2" "$build/liggghts-fj" -log none -echo none "${@:3}" \
    -in "$decks/conduction.in" > screen 2>&1; grep "^CONDUCTION:" screen | tail -n 1)
}
pi=3.14159265358979323846

# 1. the chain: sphere radius 1 mm, density 2500, c 800 J/(kg K), k 10 W/(m K)
run rod 1 -var case 1 > /dev/null
worst=$(awk -v N=40 -v dt=0.02 -v steps=4500 -v k=10 -v R=0.001 -v rho=2500 -v cap=800 -v T0=300 -v T1=400 '
  BEGIN { pi = 3.14159265358979323846; M = N - 1; G = k * pi * R * R / (2 * R); C = rho * 4 / 3 * pi * R ^ 3 * cap
    for (m = 0; m < M; ++m) { b[m] = (2 * m + 1) * pi / (2 * M + 1); s = 0; for (i = 1; i <= M; ++i) s += sin(b[m] * i)
      c[m] = 4 / (2 * M + 1) * s; f[m] = (1 - dt * 4 * G / C * sin(b[m] / 2) ^ 2) ^ steps }
    D = G * (2 * R) ^ 2 / C; L = (M + 0.5) * 2 * R; t = steps * dt }
  NR > 9 { i = $1 - 1; T = 0; for (m = 0; m < M; ++m) T += c[m] * sin(b[m] * i) * f[m]; T = T1 + (T0 - T1) * T
    e = ($3 - T) / (T1 - T0); if (e < 0) e = -e; if (e > w1) w1 = e
    S = 0; for (m = 0; m < 400; ++m) { q = (2 * m + 1) * pi / (2 * L); S += 4 / ((2 * m + 1) * pi) * sin(q * $2) * exp(-q * q * D * t) }
    e = ($3 - (T1 + (T0 - T1) * S)) / (T1 - T0); if (e < 0) e = -e; if (e > w2) w2 = e }
  END { if (NR < 49) print "missing"; else printf "%.3e %.3e", w1, w2 }' rod/rod.txt)
check "1. chain, 90 s: against the explicit scheme's exact solution $(cut -d' ' -f1 <<< "$worst") of dT (< 1e-10), against the continuum Fourier series $(cut -d' ' -f2 <<< "$worst") (< 5e-4)" \
  "$(cut -d' ' -f1 <<< "$worst") < 1e-10 && $(cut -d' ' -f2 <<< "$worst") < 5e-4"

# 2. periodic simple-cubic cell, k 10, g 1000 K/m along x
r=$(run sc 1 -var case 2)
q=$(field "$r" flux)
check "2. periodic sc cell: flux $q W/m^2 = -(pi k / 4) g = $(awk -v p=$pi 'BEGIN { printf "%.15g", -p * 10 / 4 * 1000 }')" \
  "($q / (-$pi * 10 / 4 * 1000) - 1)^2 < 1e-24"

# 3. random periodic cells
"$build/fj_pack" cell.data --count 2500 --phi 0.63 --periodic xyz --seed 3 --gap 1e-4 > /dev/null &&
  sed -i 's/^1 atom types/2 atom types/' cell.data &&
  "$build/fj_pack" inc.data --count 2500 --phi 0.63 --periodic xyz --seed 3 --gap 1e-4 --inclusions 0.248 > pack.txt ||
  { echo "FAIL: fj_pack"; exit 1; }
f2=$(sed -n 's/.*inclusion volume fraction \([0-9.]*\).*/\1/p' pack.txt)
run single 1 -var case 4 -var data ../cell.data -var k1 1 -var k2 1 -var k12 1 -var dtth 0.19 -var tend 100 > single.txt &
run bi 1 -var case 4 -var data ../inc.data -var k1 1.1 -var k2 30 -var k12 $(awk 'BEGIN { printf "%.15g", 2 * 1.1 * 30 / 31.1 }') \
  -var dtth 0.007 -var tend 15 > bi.txt
wait
rs=$(cat single.txt) rb=$(cat bi.txt)
ks=$(awk -v q="$(field "$rs" flux)" 'BEGIN { printf "%.9g", -q / 1000 }')
ka=$(awk -v q="$(field "$rs" affine)" 'BEGIN { printf "%.9g", -q / 1000 }')
kb=$(awk -v q="$(field "$rb" flux)" 'BEGIN { printf "%.9g", -q / 1000 }')
hs=$(awk -v s="$ks" -v f2="$f2" 'BEGIN { k1 = 1.1 * s; k2 = 30 * s; f1 = 1 - f2
  lo = k1 + f2 / (1 / (k2 - k1) + f1 / (3 * k1)); hi = k2 + f1 / (1 / (k1 - k2) + f2 / (3 * k2)); printf "%.6g %.6g", lo, hi }')
lo=${hs% *} hi=${hs#* }
check "3. random cell, single phase: k*/k $ks below its affine estimate $ka" "$ks > 0 && $ks < $ka"
check "3. glass/alumina cell (f $f2): k* $kb W/(m K), HS bounds of the phases' k* [$lo, $hi] (position $(awk -v k=$kb -v l=$lo -v h=$hi 'BEGIN { printf "%.4f", (k - l) / (h - l) }'))" \
  "$kb > 0.99 * $lo && $kb < $hi"

# 4. quenched slab: alpha 8e-6, T_ref 300 K, outer layers at 100 K
run slab 1 -var case 3 -var alpha 8e-6 -var dtth 0.01 -var tend 0.03 -var every 3000 > /dev/null
worst=$(awk -v p=$pi 'NR > 9 { l = int($2 / 0.002 + 0.5); T[l] += $3; s[l] += $4; n[l]++ }
  END { for (l in n) { t = T[l] / n[l]; e = 8e-6 * (t - 300); sig = s[l] / (0.008 * 0.008 * 0.002)
        ex = -p * 78e9 / 4 * (1 + e) * e; d = (sig - ex) / ex; if (d < 0) d = -d; if (d > w) w = d; if (l == 0) surf = sig; layers++ }
        if (layers != 6) print "missing"; else printf "%.3e %.8g", w, surf }' slab/slab.txt)
check "4. quenched slab: layer stresses against -C11 (1 + e) e of their temperatures $(cut -d' ' -f1 <<< "$worst") (< 1e-9); surface $(cut -d' ' -f2 <<< "$worst") Pa = E alpha dT / (1 - nu) (1 - alpha dT) = $(awk -v p=$pi 'BEGIN { printf "%.8g", p * 78e9 / 4 * 8e-6 * 200 * (1 - 8e-6 * 200) }') Pa" \
  "$(cut -d' ' -f1 <<< "$worst") < 1e-9"

# 6. quenched plate of a random packing (1,500 spheres, periodic in x, y, box held, free in z): the
# outer 30 % of the thickness at each face cooled by 200 K (Biot -> infinity, before any
# conduction). The cooled skins' in-plane stress (away from the free faces and the cold/warm
# boundary by 1.5 sphere diameters) against the biaxial modulus of the packing times alpha dT:
# M_b = (C11 + 2 C12 + C22) / 2 - (C13 + C23)^2 / (2 C33) from the exact static stiffness of a
# periodic cell of the same packing statistics (flatjoint/stiffness), i.e. E alpha dT / (1 - nu)
# for an isotropic solid; the warm core carries nothing
"$build/fj_pack" slab.data --count 1500 --aspect 1 1 2 --periodic xy --seed 5 --gap 1e-4 > /dev/null &&
  "$build/fj_pack" pcell.data --count 1500 --periodic xyz --seed 5 --gap 1e-4 > /dev/null &&
  sed -i 's/^1 atom types/2 atom types/' slab.data pcell.data || { echo "FAIL: fj_pack"; exit 1; }
mkdir -p pstatic && (cd pstatic && "$build/liggghts-fj" -log none -echo none -var data ../pcell.data -var E2 78e9 \
  -in "$decks/static_cell.in" > screen 2>&1) || { echo "FAIL: static stiffness of the plate's cell"; tail -n 5 pstatic/screen; }
cv() { awk -v k="\"$1\":" '$1 == k { v = $2; sub(/,$/, "", v); print v; exit }' pstatic/stiffness.json; }
r=$(run plate 1 -var case 6 -var data ../slab.data -var alpha 8e-6 -var dT 200 -var igap 1e-4)
read -r sq sc mb nq nc < <(awk -v lx="$(field "$r" lx)" -v ly="$(field "$r" ly)" -v z0="$(field "$r" zlo)" -v z1="$(field "$r" zhi)" \
  -v skin=0.3 -v d=0.00133 -v e=1.6e-3 -v C11="$(cv C11)" -v C22="$(cv C22)" -v C33="$(cv C33)" -v C12="$(cv C12)" \
  -v C13="$(cv C13)" -v C23="$(cv C23)" '
  BEGIN { Mb = (C11 + 2 * C12 + C22) / 2 - (C13 + C23) ^ 2 / (2 * C33); c1 = z0 + skin * (z1 - z0); c2 = z1 - skin * (z1 - z0); m = 1.5 * d }
  NR > 9 { s = ($4 + $5) / 2
    if (($2 > z0 + m && $2 < c1 - m) || ($2 > c2 + m && $2 < z1 - m)) { q += s; nq++ }
    if ($2 > c1 + m && $2 < c2 - m) { cc += s; nc++ } }
  END { if (nq < 100 || nc < 100 || Mb <= 0) print "0 0 0 0 0"
        else printf "%.6g %.6g %.6g %d %d\n", q / (lx * ly * 2 * (c1 - z0 - 2 * m)), cc / (lx * ly * (c2 - c1 - 2 * m)), Mb * e, nq, nc }' plate/plate.txt)
check "6. quenched plate, random packing: skins' stress $sq Pa ($nq spheres) = M_b alpha dT $mb Pa to $(awk -v a="$sq" -v b="$mb" 'BEGIN { printf "%.4f", a / b - 1 }') (< 0.03); warm core $sc Pa ($nc spheres, < 0.01 of it); no failure" \
  "$mb > 0 && ($sq / $mb - 1)^2 < 0.03^2 && ($sc / $sq)^2 < 0.01^2 && $(field "$r" failures) == 0"

# 5. 1 vs 2 ranks, restart
args=(-var case 5 -var alpha 8e-6 -var frac2 0.3 -var k2 30 -var k12 2 -var h 5000 -var T1 1000 -var dtth 0.002 -var tend 0.02 -var every 200)
run np1 1 "${args[@]}" > /dev/null & run np2 2 "${args[@]}" > /dev/null; wait
dt=$(run write 2 "${args[@]}" -var split 1 | sed -n 's/.*dt \([0-9.e+-]*\).*/\1/p')
run read1 1 "${args[@]}" -var split 2 -var restart_file ../write/conduction.restart -var restart_dt "$dt" > /dev/null
for c in np2 read1; do
  if [ -s np1/block.txt ] && cmp -s np1/block.txt $c/block.txt; then echo "ok   5. conducting block: $c byte-identical to 1 rank"
  else echo "FAIL 5. conducting block: $c differs from 1 rank"; status=1; fi
done
[ $status = 0 ] && echo PASS || echo FAIL
exit $status
