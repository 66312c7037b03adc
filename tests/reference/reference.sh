#!/usr/bin/env bash
# The stored-reference tier (issue 13), in the style of LAMMPS' force-style YAML tests: one case
# of tests/decks/reference.in (a 320-sphere block, tests/reference/block.data, pulled and sheared,
# then compressed and sheared: partial failure, friction on closed failed elements, Weibull
# strengths) is run for N steps
#   np1      on 1 rank, in one run,
#   np2      on 2 ranks,
#   restart  to step FIRST on 2 ranks, write_restart, then read on 1 rank and run to N,
# and each result (per-atom x, force, torque; per-bond state, forces, strength; the global
# counts and energies of `compute flatjoint`) is compared with the stored file
# tests/reference/CASE.ref: integer columns exactly, every other column within 1e-10 of the
# largest |value| of that column in the stored file. The stored file itself must hold elements
# failed in tension and in shear, broken bonds and friction energy > 0 (and partly damaged
# bonds, with more than one element per bond), so that it cannot silently become trivial.
# For information (never a failure) it also prints how far a round-off change moves the result:
# the np1 run with flatjointExactSums 0 (the pair style's own summation order) against np1.
#
# The stored files are written only on purpose: FJ_REGENERATE_REFERENCE=1 (in the environment of
# this script or of `ctest -R reference`) writes CASE.ref from the np1 run, then compares the
# others with it. Without it a missing stored file is a FAIL, never rewritten.
# usage: reference.sh BUILD_DIR DECKS_DIR WORK_DIR CASE      (CASE: fj16, fj1, hooke)
set -uo pipefail
build=$1 decks=$2 work=$3 case=$4
here=$(cd "$(dirname "$0")" && pwd)
stored=$here/$case.ref
TOL=1e-10
case $case in   # the deck's variables of each case (the loading: reference.in's defaults, or as given)
  fj16)  total=200 first=120
         vars=(-var elements_r 2 -var elements_a 8 -var model hertz -var m 5 -var scatter tensile -var turn 150)
         what="2 x 8 elements, hertz, Weibull m 5 on t; tension + shear to step 150, then compression + shear" ;;
  fj1)   total=200 first=120
         vars=(-var elements_r 1 -var elements_a 1 -var model hertz -var m 3 -var scatter tensile -var turn 150)
         what="1 element, hertz, Weibull m 3 on t; tension + shear to step 150, then compression + shear" ;;
  hooke) total=200 first=100
         vars=(-var elements_r 2 -var elements_a 8 -var model hooke/stiffness -var m 5 -var scatter both -var coh 8e6
               -var turn 120 -var vx1 0.5)
         what="2 x 8 elements, hooke/stiffness, Weibull m 5 on t and c; tension + shear to step 120, then compression + shear" ;;
  *) echo "FAIL unknown case '$case' (fj16, fj1, hooke)"; exit 1 ;;
esac
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
cp "$here/block.data" . || { echo "FAIL no $here/block.data"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_hwloc_base_binding_policy=none
trap 'kill $(jobs -p) 2> /dev/null || true' EXIT
run() {  # run NAME RANKS ARGS...: in its own directory
  mkdir -p "$1" && (cd "$1" && mpirun -np "$2" "$build/liggghts-fj" -log none -echo none -var data ../block.data \
    -var total $total -var first $first "${@:3}" "${vars[@]}" -in "$decks/reference.in" > screen 2>&1) ||
    { echo "FAIL run $1 ($2 ranks) stopped:"; grep -m3 ERROR "$1/screen" || tail -5 "$1/screen"; return 1; }
}
status=0
run np1 1 & p1=$!
run np2 2 || status=1
wait $p1 || status=1
run write 2 -var split 2 -var restart_file ../reference.restart & p1=$!
run exact0 1 -var exact 0 || status=1
wait $p1 || status=1
run restart 1 -var split 3 -var restart_file ../reference.restart || status=1
[ $status = 0 ] || { echo "FAIL a run stopped"; exit 1; }

# extract DIR: the result of a run in the stored format: "# " comments, then per section a line
# "SECTION name[:int] ..." and its rows (columns by name from the dump headers; the bond names
# are those of src/common/bond_columns.h; rows sorted by atom id and by tag1 tag2; 17 digits)
extract() {
  echo "# liggghts-fj stored reference (tests/reference/reference.sh): case $case, $what"
  echo "# tests/decks/reference.in, step $total; regenerate only on purpose: FJ_REGENERATE_REFERENCE=1"
  awk -v step=$total '/^REFERENCE step/ && $3 == step {
      printf "global"; for (k = 4; k < NF; k += 2) printf " %s%s", $k, ($k ~ /energy/ ? "" : ":int"); printf "\n"
      for (k = 5; k <= NF; k += 2) printf "%s%.17g", (k > 5 ? " " : ""), $k; printf "\n"; found = 1 }
    END { if (!found) print "global missing" }' "$1/screen"
  echo "atoms id:int x y z fx fy fz tqx tqy tqz"
  snapshot "$1/ref.atoms" "id x y z fx fy fz tqx tqy tqz" | sort -n -k1,1
  echo "bonds tag1:int tag2:int intact:int failed_tension:int failed_shear:int state:int step_first:int step_last:int tensile_strength normal_force shear_force"
  snapshot "$1/ref.bonds" "c_fjl[1] c_fjl[2] c_fjl[9] c_fjl[10] c_fjl[11] c_fjl[12] c_fjl[13] c_fjl[14] c_fjl[15] c_fjl[18] c_fjl[19]" |
    sort -n -k1,1 -k2,2
}
snapshot() {  # snapshot DUMP "DUMP COLUMN NAMES": those columns of the rows at step $total
  awk -v step=$total -v cols="$2" '
    /^ITEM: TIMESTEP/ { getline; s = $1; rows = 0; next }
    /^ITEM: (ATOMS|ENTRIES)/ { rows = 0; if (s != step) next
      for (i = 3; i <= NF; i++) pos[$i] = i - 2
      n = split(cols, c, " "); for (k = 1; k <= n; k++) if (!(c[k] in pos)) { print "missing column " c[k]; exit }
      rows = 1; found = 1; next }
    /^ITEM:/ { rows = 0; next }
    rows { for (k = 1; k <= n; k++) printf "%s%s", (k > 1 ? " " : ""), $(pos[c[k]]); printf "\n" }
    END { if (!found) print "missing snapshot at step " step }' "$1"
}
# compare NAME STORED RESULT [INFO]: integer columns (":int") exactly, the others within TOL x
# the largest |value| of the column in the stored file; prints the largest difference found.
# With INFO: only that line, never a FAIL.
compare() {
  awk -v name="$1" -v tol=$TOL -v info="${4:-0}" '
    FNR == 1 { f++ }
    /^#/ { next }
    /^[a-z]/ { sec = $1; head[f, sec] = $0; nrow[f, sec] = 0; if (f == 1) order[++nsec] = sec; next }
    { r = ++nrow[f, sec]; line[f, sec, r] = $0
      if (f == 1) for (k = 1; k <= NF; k++) { m = $k < 0 ? -$k : $k; if (m > scale[sec, k]) scale[sec, k] = m } }
    function fail(msg) { bad++; if (!info && bad <= 5) print "FAIL " name ": " msg }
    END {
      worst = 0; wname = "-"; ints = 0
      if (nsec == 0) fail("empty stored file")
      for (s = 1; s <= nsec; s++) {
        sec = order[s]
        if (head[1, sec] != head[2, sec]) { fail(sprintf("section \"%s\" vs stored \"%s\"", head[2, sec], head[1, sec])); continue }
        if (nrow[1, sec] != nrow[2, sec]) { fail(sprintf("%s: %d rows vs %d stored", sec, nrow[2, sec], nrow[1, sec])); continue }
        nc = split(head[1, sec], h, " ")
        for (r = 1; r <= nrow[1, sec]; r++) {
          split(line[1, sec, r], a, " "); split(line[2, sec, r], b, " ")
          for (k = 1; k < nc; k++) {
            if (h[k + 1] ~ /:int$/) {
              if (a[k] != b[k]) { ints++; fail(sprintf("%s row %d (%s %s): %s %s vs stored %s", sec, r, a[1], a[2], h[k + 1], b[k], a[k])) }
              continue }
            d = a[k] - b[k]; if (d < 0) d = -d
            rel = scale[sec, k] > 0 ? d / scale[sec, k] : d
            if (rel > worst) { worst = rel; wname = sec "." h[k + 1] }
            if (rel > tol) fail(sprintf("%s row %d (%s %s): %s %.17g vs stored %.17g (%.3g of the largest |%s|)", sec, r, a[1], a[2], h[k + 1], b[k], a[k], rel, h[k + 1]))
          }
        }
      }
      if (info) { printf "%s: largest difference %.3g of its column (%s), %d integer values differ\n", name, worst, wname, ints; exit 0 }
      printf "%s %s: %d values off; largest difference %.3g of its column (%s), tolerance %g\n", bad ? "FAIL" : "ok", name, bad, worst, wname, tol
      exit bad > 0 }' "$2" "$3"
}
# identical A B NAME: which sections of two results are byte-identical (information)
identical() {
  local out="" sec
  for sec in global atoms bonds; do
    if cmp -s <(sed -n "/^$sec /,/^[a-z]/p" "$1" | sed '1d;$d') <(sed -n "/^$sec /,/^[a-z]/p" "$2" | sed '1d;$d'); then
      out="$out $sec identical,"; else out="$out $sec differ,"; fi
  done
  echo "  $3 bit for bit:${out%,}"
}
# nontrivial FILE: the stored case exercises what it is for
nontrivial() {
  awk -v elements="$case" '
    $1 == "global" { for (k = 2; k <= NF; k++) { n = $k; sub(/:int$/, "", n); g[k - 1] = n }; getline
      for (k = 1; k <= NF; k++) v[g[k]] = $k }
    $1 == "atoms" { nb = 0; next }
    $1 == "bonds" { nb = 1; for (k = 2; k <= NF; k++) { n = $k; sub(/:int$/, "", n); c[n] = k - 1 }; next }
    nb && /^[0-9]/ { bonds++; if ($c["failed_tension"] > 0) ft++; if ($c["failed_shear"] > 0) fs++
      if ($c["state"] == 1) part++; if ($c["state"] == 2) broken++ }
    END {
      printf "  stored: %d bonds, %d partly damaged, %d fully broken; %d elements failed in tension, %d in shear; friction energy %.4g J, released %.4g J, stored %.4g J\n", \
        bonds, part, broken, v["failed_tension"], v["failed_shear"], v["friction_energy"], v["released_energy"], v["stored_energy"]
      ok = bonds > 0 && v["failed_tension"] > 0 && v["failed_shear"] > 0 && v["broken"] > 0 && broken == v["broken"] && v["friction_energy"] > 0 && ft > 0 && fs > 0
      if (elements != "fj1") ok = ok && v["partly_damaged"] > 0 && part == v["partly_damaged"]
      exit !ok }' "$1"
}

for d in np1 np2 restart exact0; do extract $d > $d.ref; done
grep -q "continues the last one exactly" restart/screen || { echo "FAIL the restarted run did not continue the written one exactly"; status=1; }
if [ "${FJ_REGENERATE_REFERENCE:-0}" = 1 ]; then
  if grep -q missing np1.ref; then echo "FAIL np1: incomplete result, not stored"; grep missing np1.ref; exit 1; fi
  nontrivial np1.ref || { echo "FAIL the np1 result does not exercise partial failure with friction: not stored"; exit 1; }
  cp np1.ref "$stored" && echo "regenerated $stored (FJ_REGENERATE_REFERENCE=1)"
fi
[ -s "$stored" ] || { echo "FAIL no stored reference $stored (write it on purpose: FJ_REGENERATE_REFERENCE=1)"; exit 1; }
echo "case $case: $what"
nontrivial "$stored" || { echo "FAIL the stored reference is trivial (no partial failure, shear failure or friction)"; status=1; }
for d in np1 np2 restart; do compare "$d vs stored" "$stored" $d.ref || status=1; done
for d in np2 restart; do identical np1.ref $d.ref "$d vs np1"; done
compare "  round-off probe (information): np1 with flatjointExactSums 0 vs np1" np1.ref exact0.ref 1
[ $status = 0 ] && echo "PASS reference $case" || echo "FAIL reference $case"
exit $status
