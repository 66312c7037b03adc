#!/usr/bin/env bash
# Thermal expansion of a bonded glass / alumina composite against closed forms (issue 15, checks 3
# and 4; tests/decks/thermal_cell.in; docs/thermal_validation.md). One 2,500-sphere periodic packing
# (fj_pack, seed 3), glass (type 1: E* 128.71 GPa, K* 4.72, alpha 9e-6 /K) and alumina (type 2:
# E* 646.97 GPa, K* 8, alpha 5e-6 /K), interface bonds the series combination of the two halves,
# cooled by 20 K from T_ref = 1500 K, bonds intact. Each cell: three normal probes (C_ij), the
# temperature step at the fixed box, then the box set to the free strain -C^-1 sigma_T and relaxed.
#  0. the two single-phase cells (all bonds glass, all alumina): alpha* = alpha of the phase to 2e-5
#     (a uniform thermal strain is stress-free; measured +7.2e-6 and +4.0e-6, the same at relaxation
#     tolerance 1e-7 and proportional to dT (+1.8e-6 at 5 K, +2.9e-5 at 80 K): second order in the
#     thermal strain e = alpha dT, ~0.04 e);
#  3. the same packing with FCC alumina inclusions (4, volume fraction 0.248 asked): alpha* against
#     Levin's exact relation with the cell's own K* (1 / sum of the normal compliances) and the
#     phases' K from 0, to 2 % (measured -0.10 %); alpha* against the interval that the
#     Hashin-Shtrikman bounds of K give through Levin's relation: position in it (0 = the bound from
#     HS- of K, 1 = from HS+) in [-0.1, 1], the allowance tests/homogenisation.sh makes for E. Strictly
#     the cell is OUTSIDE (measured -0.028): its K* is 0.6 % below K_HS- (E 0.8 % below HS- in
#     tests/homogenisation.sh), the bond network's resolution error, which alpha* inherits through
#     Levin; printed as "outside" when it happens. The box really stress-free (residual < 1e-3 of sigma_T);
#  4. one central alumina sphere (volume fraction 0.05, ~134 spheres, ~6 spheres across) in the same
#     packing: the mean pressure of the inclusion spheres against Selsing's
#     p = (alpha_m - alpha_i) (T_ref - T) / ((1 + nu_m) / (2 E_m) + (1 - 2 nu_i) / E_i), E and nu the
#     single-phase cells' apparent values. Selsing is for an infinite matrix; at this fraction the
#     composite-sphere form (matrix shell of the same fraction f, free outside; tends to Selsing as
#     f -> 0) p_f = (alpha_m - alpha_i) (T_ref - T) / (((1 + nu_m) / 2 + (1 - 2 nu_m) f) / (E_m (1 - f))
#     + (1 - 2 nu_i) / E_i) is 8 % below it. Checked: p against p_f to 5 % (measured -2.4 %) and
#     against Selsing to 12 % (measured -10.4 %); the resolution and fraction study is
#     bench/thermal_study.sh (docs/thermal_validation.md).
# usage: thermal_composite.sh BUILD_DIR DECKS_DIR WORK_DIR
#        (FJ_THERMAL_LIB=1 source thermal_composite.sh: only defines the functions, for bench/)
thermal_cell_run() {  # BUILD DECKS DIR DATA [vars...]: one cell in DIR; CELL_RESULT in DIR/result, seconds in DIR/wall
  local build=$1 decks=$2 dir=$3 data=$4; shift 4
  mkdir -p "$dir" && (cd "$dir" && local t0=$(date +%s.%N) &&
    nice "$build/liggghts-fj" -log none -echo none -var data "$data" "$@" -in "$decks/thermal_cell.in" > screen 2>&1 &&
    awk -v s="$t0" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f\n", e - s }' > wall &&
    grep "^CELL_RESULT:" screen > result) || { tail -n 5 "$dir/screen"; echo "FAIL: the cell run in $dir"; return 1; }
  if grep -q "WARNING: not relaxed" "$dir/screen"; then echo "FAIL: $dir: a relaxation did not settle"; return 1; fi
}
# thermal_cell_eval A1 A2 PHASE1 PHASE2 [LEVIN_CELL|-] [SELSING_CELL|-]: one line of key value pairs
thermal_cell_eval() {
  local files=("$3/result" "$4/result")
  [ "${5:--}" != - ] && files+=("$5/result") || files+=(/dev/null)
  [ "${6:--}" != - ] && files+=("$6/result") || files+=(/dev/null)
  awk -v a1="$1" -v a2="$2" '
    BEGIN { for (i = 1; i < ARGC; ++i) slot[ARGV[i]] = i }   # cell 1, 2, 3, 4 by position (empty ones: /dev/null)
    { n = slot[FILENAME]; for (i = 2; i < NF; i += 2) v[n, $i] = $(i + 1) }
    function inv(c, S,   i, j, d) {  # S = C^-1 of cell c, Cij = stress i per unit strain j
      for (i = 1; i <= 3; ++i) for (j = 1; j <= 3; ++j) M[i, j] = v[c, "c" i j]
      d = M[1,1] * (M[2,2] * M[3,3] - M[2,3] * M[3,2]) - M[1,2] * (M[2,1] * M[3,3] - M[2,3] * M[3,1]) + M[1,3] * (M[2,1] * M[3,2] - M[2,2] * M[3,1])
      S[1,1] = (M[2,2] * M[3,3] - M[2,3] * M[3,2]) / d; S[1,2] = (M[1,3] * M[3,2] - M[1,2] * M[3,3]) / d; S[1,3] = (M[1,2] * M[2,3] - M[1,3] * M[2,2]) / d
      S[2,1] = (M[2,3] * M[3,1] - M[2,1] * M[3,3]) / d; S[2,2] = (M[1,1] * M[3,3] - M[1,3] * M[3,1]) / d; S[2,3] = (M[1,3] * M[2,1] - M[1,1] * M[2,3]) / d
      S[3,1] = (M[2,1] * M[3,2] - M[2,2] * M[3,1]) / d; S[3,2] = (M[1,2] * M[3,1] - M[1,1] * M[3,2]) / d; S[3,3] = (M[1,1] * M[2,2] - M[1,2] * M[2,1]) / d
    }
    function cell(c,   S, i, j, s, dx, fr) {  # K (Reuss, normal block), E, nu, G; alpha*, free-box residual, inclusion stress
      inv(c, S); s = 0; E[c] = 0; nu[c] = 0
      for (i = 1; i <= 3; ++i) { E[c] += 1 / S[i,i] / 3; for (j = 1; j <= 3; ++j) { s += S[i,j]; if (i != j) nu[c] += -S[i,j] / S[i,i] / 6 } }
      K[c] = 1 / s; G[c] = E[c] / (2 * (1 + nu[c]))
      fs[1] = v[c, "free_sxx"]; fs[2] = v[c, "free_syy"]; fs[3] = v[c, "free_szz"]
      alpha[c] = 0; sinc[c] = v[c, "free_sinc"]
      for (i = 1; i <= 3; ++i) {   # the free strain, corrected linearly for the residual of the free box
        dx = 0; for (j = 1; j <= 3; ++j) dx -= S[i,j] * fs[j]
        alpha[c] += (v[c, "x" i] + dx) / v[c, "dT"] / 3; sinc[c] += v[c, "pinc" i] * dx
      }
      fr = sqrt(fs[1]^2 + fs[2]^2 + fs[3]^2) / sqrt(v[c, "sTx"]^2 + v[c, "sTy"]^2 + v[c, "sTz"]^2)
      resid[c] = fr; f[c] = v[c, "fraction"]
    }
    function levin(k) { return a1 + (a2 - a1) * (1 / k - 1 / K[1]) / (1 / K[2] - 1 / K[1]) }
    END {
      cell(1); cell(2)
      printf "K1 %.7g G1 %.7g E1 %.7g nu1 %.5f K2 %.7g G2 %.7g E2 %.7g nu2 %.5f alpha_p1 %.9g alpha_p2 %.9g resid_p1 %.3g resid_p2 %.3g", \
        K[1], G[1], E[1], nu[1], K[2], G[2], E[2], nu[2], alpha[1], alpha[2], resid[1], resid[2]
      if ((3, "c11") in v) {
        cell(3); ff = f[3]
        klo = K[1] + ff / (1 / (K[2] - K[1]) + 3 * (1 - ff) / (3 * K[1] + 4 * G[1]))
        khi = K[2] + (1 - ff) / (1 / (K[1] - K[2]) + 3 * ff / (3 * K[2] + 4 * G[2]))
        al = levin(K[3]); b1 = levin(klo); b2 = levin(khi)
        printf " fraction %.5f Kstar %.7g K_HS_lo %.7g K_HS_hi %.7g alpha %.9g alpha_levin %.9g levin_err %.3e levin_err_of_mismatch %.3e alpha_HS_a %.9g alpha_HS_b %.9g hs_pos %.4f resid %.3g", \
          ff, K[3], klo, khi, alpha[3], al, alpha[3] / al - 1, (alpha[3] - al) / (a2 - a1), b1, b2, (alpha[3] - b1) / (b2 - b1), resid[3]
      }
      if ((4, "c11") in v) {
        cell(4); ff = f[4]; dTc = -v[4, "dT"]
        ps = (a1 - a2) * dTc / ((1 + nu[1]) / (2 * E[1]) + (1 - 2 * nu[2]) / E[2])
        pc = (a1 - a2) * dTc / (((1 + nu[1]) / 2 + (1 - 2 * nu[1]) * ff) / (E[1] * (1 - ff)) + (1 - 2 * nu[2]) / E[2])
        printf " sel_fraction %.5f sel_spheres %d p %.7g p_selsing %.7g selsing_err %.3e p_csa %.7g csa_err %.3e sel_resid %.3g", \
          ff, v[4, "inclusion_spheres"], -sinc[4], ps, -sinc[4] / ps - 1, pc, -sinc[4] / pc - 1, resid[4]
      }
      printf "\n"
    }' "${files[@]}"
}
thermal_series_interface() {  # E1 K1 E2 K2 -> E12 K12: the two halves in series (examples/homogenisation/run.sh)
  awk -v e1="$1" -v k1="$2" -v e2="$3" -v k2="$4" 'BEGIN { e = 2 * e1 * e2 / (e1 + e2); s1 = e1 / k1; s2 = e2 / k2
    s = 2 * s1 * s2 / (s1 + s2); printf "%.10g %.10g\n", e, e / s }'
}
thermal_inclusion_radius() {  # DATA FRACTION: the radius of a central sphere of that volume fraction of the cubic box
  awk -v f="$2" '$3 == "xlo" { L = $2 - $1 } END { printf "%.10g", (3 * f * L^3 / (4 * 3.14159265358979))^(1 / 3) }' "$1"
}
[ "${FJ_THERMAL_LIB:-0}" = 1 ] && return 0

set -uo pipefail
build=$1 decks=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_hwloc_base_binding_policy=none
start=$(date +%s.%N)
a1=9e-6 a2=5e-6
glass=(-var E1 128.71e9 -var K1 4.72) alumina=(-var E1 646.97e9 -var K1 8 -var alpha1 "$a2")
read -r E12 K12 < <(thermal_series_interface 128.71e9 4.72 646.97e9 8)
both=(-var E1 128.71e9 -var K1 4.72 -var E2 646.97e9 -var K2 8 -var E12 "$E12" -var K12 "$K12" -var alpha1 "$a1" -var alpha2 "$a2")
"$build/fj_pack" cell.data --count 2500 --phi 0.63 --periodic xyz --seed 3 --gap 1e-4 > /dev/null &&
  sed -i 's/^1 atom types/2 atom types/' cell.data &&
  "$build/fj_pack" inc.data --count 2500 --phi 0.63 --periodic xyz --seed 3 --gap 1e-4 --inclusions 0.248 > /dev/null ||
  { echo "FAIL: fj_pack"; exit 1; }
status=0
thermal_cell_run "$build" "$decks" glass ../cell.data "${glass[@]}" & p1=$!
thermal_cell_run "$build" "$decks" alumina ../cell.data "${alumina[@]}" || status=1
wait $p1 || status=1
thermal_cell_run "$build" "$decks" levin ../inc.data "${both[@]}" & p1=$!
thermal_cell_run "$build" "$decks" selsing ../cell.data -var incr "$(thermal_inclusion_radius cell.data 0.05)" "${both[@]}" || status=1
wait $p1 || status=1
[ $status = 0 ] || { echo FAIL; exit 1; }
r=$(thermal_cell_eval "$a1" "$a2" glass alumina levin selsing)
echo "$r" | tr ' ' '\n' | paste - - | column -t | sed 's/^/  /'
field() { awk -v k="$1" '{ for (i = 1; i < NF; i += 2) if ($i == k) print $(i + 1) }' <<< "$r"; }
check() {  # LABEL CONDITION(awk)
  if awk "BEGIN { exit !($2) }"; then echo "ok   $1"; else echo "FAIL $1"; status=1; fi
}
abs() { awk -v x="$1" 'BEGIN { print (x < 0 ? -x : x) }'; }
for p in 1 2; do
  a=$(field alpha_p$p) want=$([ $p = 1 ] && echo $a1 || echo $a2)
  check "0. single phase $p: alpha* $a = $want to 2e-5 (free-box residual $(field resid_p$p) of sigma_T)" \
    "$(abs "$(awk -v a="$a" -v w="$want" 'BEGIN { print a / w - 1 }')") < 2e-5 && $(field resid_p$p) < 1e-3"
done
check "3. Levin: alpha* $(field alpha) vs $(field alpha_levin) /K (K* $(field Kstar) Pa, fraction $(field fraction)): error $(field levin_err) < 2e-2 ($(field levin_err_of_mismatch) of alpha2 - alpha1)" \
  "$(abs "$(field levin_err)") < 0.02"
hs=$(field hs_pos)
awk -v h="$hs" 'BEGIN { exit !(h < 0 || h > 1) }' && echo "note 3. alpha* is strictly OUTSIDE the HS-derived interval (position $hs): K* $(field Kstar) Pa vs K_HS- $(field K_HS_lo) Pa"
check "3. HS: alpha* $(field alpha) at position $hs in [$(field alpha_HS_a) (from HS- of K), $(field alpha_HS_b) (HS+)], K_HS [$(field K_HS_lo), $(field K_HS_hi)] Pa; allowed [-0.1, 1]" \
  "$hs >= -0.1 && $hs <= 1"
check "3. stress-free box: residual $(field resid) of sigma_T < 1e-3" "$(field resid) < 1e-3"
check "4. inclusion pressure $(field p) Pa vs the finite-fraction form $(field p_csa) Pa ($(field sel_spheres) spheres, fraction $(field sel_fraction)): error $(field csa_err), tolerance 5e-2" \
  "$(abs "$(field csa_err)") < 0.05"
check "4. Selsing: inclusion pressure $(field p) Pa vs $(field p_selsing) Pa: error $(field selsing_err), tolerance 12e-2" \
  "$(abs "$(field selsing_err)") < 0.12"
echo "run time $(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f", e - s }') s (cells: $(cat glass/wall alumina/wall levin/wall selsing/wall | tr '\n' ' ')s)"
[ $status = 0 ] && echo PASS || echo FAIL
exit $status
