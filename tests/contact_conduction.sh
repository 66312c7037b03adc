#!/usr/bin/env bash
# Flat-joint conduction beside LIGGGHTS' fix heat/gran/conduction (tests/decks/contact_conduction.in;
# docs/fix_flatjoint_conduction.md, "Contacts"): three spheres at 300 / 400 / 500 K, 1-2 bonded and
# overlapping, 2-3 an unbonded contact with the same overlap, one step dt with both fixes:
#  1. the bonded pair conducts through its bond alone: dT1 equals that of fix flatjoint/conduction
#     alone (to 1e-9), although fix heat/gran/conduction alone conducts it as a contact (its dT1 is
#     dt hc (T2 - T1) / (m c), hc = 4 k k / (k + k) sqrt(A), A the lens of the overlap, to 1e-9);
#  2. the unbonded contact keeps LIGGGHTS' conduction: dT3 = dt hc (T2 - T3) / (m c) to 1e-9;
#  3. energy: m c (dT1 + dT2 + dT3) = 0 to 1e-9 of m c |dT1|.
# usage: contact_conduction.sh BUILD_DIR DECKS_DIR WORK_DIR
set -uo pipefail
build=$1 decks=$2 work=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$here/lib/deck_test.sh"
run() {  # run NAME HG FJ: the three temperatures after the step
  mkdir -p "$1" && (cd "$1" && "$build/liggghts-fj" -log none -echo none -var hg "$2" -var fj "$3" \
    -in "$decks/contact_conduction.in" > screen 2>&1; grep -q "^CONTACT: bonds 1 " screen &&
    awk 'NR > 9 { printf "%s ", $3 }' temps.txt)
}
read -r c1 c2 c3 < <(run coupled 1 1)
read -r b1 _ _ < <(run bonds 0 1)
read -r h1 _ h3 < <(run contacts 1 0)
[ -n "${c3:-}" ] && [ -n "${b1:-}" ] && [ -n "${h3:-}" ] || { echo "FAIL: a run stopped or did not install one bond"; tail -n 5 */screen; exit 1; }
# closed form of LIGGGHTS' contact: r = 2R - ovl, A = pi (4 R^2 - r^2) / 4, hc = 2 k sqrt(A)
read -r e1 e2 e3 ec1 ec3 < <(awk -v c1="$c1" -v c2="$c2" -v c3="$c3" -v b1="$b1" -v h1="$h1" -v h3="$h3" 'BEGIN {
  pi = 3.14159265358979323846; R = 1e-3; ovl = 2e-6; k = 5; dt = 1e-8; C = 2500 * 4 / 3 * pi * R ^ 3 * 1
  r = 2 * R - ovl; hc = 2 * k * sqrt(pi * (4 * R * R - r * r) / 4)
  a = function_abs((c1 - 300) / (b1 - 300) - 1)
  d1 = c1 - 300; d2 = c2 - 400; d3 = c3 - 500
  printf "%.3e %.3e %.3e %.3e %.3e\n", a, function_abs(d3 / (dt * hc * (400 - 500) / C) - 1), function_abs((d1 + d2 + d3) / d1),
    function_abs((h1 - 300) / (dt * hc * (400 - 300) / C) - 1), function_abs((h3 - 500) / (dt * hc * (400 - 500) / C) - 1) }
  function function_abs(x) { return x < 0 ? -x : x }')
check "1. bonded pair: dT1 with both fixes = dT1 of the bond alone to $e1 (< 1e-9); fix heat/gran/conduction alone conducts it as a contact: its dT1 = dt hc (T2 - T1) / (m c) to $ec1 (< 1e-9)" \
  "$e1 < 1e-9 && $ec1 < 1e-9"
check "2. unbonded contact: dT3 = dt hc (T2 - T3) / (m c) to $e2 with both fixes (< 1e-9), $ec3 with heat/gran alone" "$e2 < 1e-9 && $ec3 < 1e-9"
check "3. energy: (dT1 + dT2 + dT3) / dT1 = $e3 (< 1e-9)" "$e3 < 1e-9"
[ $status = 0 ] && echo PASS || echo FAIL
exit $status
