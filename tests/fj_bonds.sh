#!/usr/bin/env bash
# fj_bonds on synthetic dumps: a known histogram, and a clear error (file and line) for bad input,
# never overwriting a file it did not create.   usage: fj_bonds.sh BUILD_DIR WORK_DIR
set -euo pipefail
bin=$1/fj_bonds work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
snap() {  # snap STEP N: header of a snapshot with N entries
  printf "ITEM: TIMESTEP\n%s\nITEM: NUMBER OF ENTRIES\n%s\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ENTRIES c_fjl[1] c_fjl[2] c_fjl[3] c_fjl[4] c_fjl[5] c_fjl[15]\n" "$1" "$2"
}
{ snap 0 2; echo "1 2 0 0 0 9"; echo "1 3 0 0 1 9"
  snap 10 4; echo "1 2 0 0 0 1"; echo "1 3 0 0 1 2"; echo "2 3 0 1 0 2"; echo "3 4 1 0 0 4"; } > good.dump
"$bin" good.dump --histogram h.csv --column "c_fjl[15]" --bins 3 --vtk b.vtp
# last snapshot: values 1 2 2 4 in 3 bins of width 1 -> counts 1 2 1
got=$(awk -F, 'NR > 2 { printf "%s ", $3 }' h.csv)
[ "$got" = "1 2 1 " ] || { echo "FAIL histogram counts '$got'"; exit 1; }
grep -q 'NumberOfPoints="4"' b.vtp || { echo "FAIL vtk points"; exit 1; }
# ParaView-ready: one vertex cell per point, arrays named as the compute names its columns
grep -qE 'NumberOfPoints="4" +NumberOfVerts="4"' b.vtp || { echo "FAIL vtk: no vertex cell per point"; exit 1; }
grep -q 'Name="tensile_strength"' b.vtp && grep -q 'Name="centre_x"' b.vtp && ! grep -q 'Name="c_fjl' b.vtp ||
  { echo "FAIL vtk array names: $(grep -o 'Name="[^"]*"' b.vtp | tr '\n' ' ')"; exit 1; }
# with the normal (columns 6-8) and the radius (17): the vector `normal` and `radius_m`, the disc of each bond
{ printf "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ENTRIES\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
  echo "ITEM: ENTRIES c_fjl[1] c_fjl[2] c_fjl[3] c_fjl[4] c_fjl[5] c_fjl[6] c_fjl[7] c_fjl[8] c_fjl[12] c_fjl[15] c_fjl[17]"
  echo "1 2 0 0 0 1 0 0 2 6e6 1e-4"; echo "1 3 0 0 1 0 0 1 0 7e6 2e-4"; } > disc.dump
"$bin" disc.dump --vtk disc.vtp > /dev/null
grep -q 'Name="normal" NumberOfComponents="3"' disc.vtp && grep -q 'Name="radius_m"' disc.vtp && grep -q 'Name="state"' disc.vtp &&
  ! grep -q 'Name="normal_x"' disc.vtp || { echo "FAIL vtk discs: $(grep -o 'Name="[^"]*"' disc.vtp | tr '\n' ' ')"; exit 1; }
"$bin" good.dump --step 0 --histogram h0.csv --bins 1 > /dev/null
[ "$(awk -F, 'NR == 3 { print $3 }' h0.csv)" = 2 ] || { echo "FAIL --step 0"; exit 1; }
expect_error() {  # expect_error REGEX ARGS...
  local re=$1; shift
  if "$bin" "$@" > out.txt 2>&1; then echo "FAIL: accepted $*"; exit 1; fi
  grep -Eq "$re" out.txt || { echo "FAIL: '$*' said: $(cat out.txt)"; exit 1; }
}
{ snap 0 3; echo "1 2 0 0 0 1"; } > truncated.dump
expect_error "truncated.dump:.*has 1 entries, its header says 3" truncated.dump --histogram t.csv
: > empty.dump
expect_error "empty.dump: not a LIGGGHTS dump" empty.dump --histogram e.csv
echo "hello world" > text.dump
expect_error "text.dump: not a LIGGGHTS dump" text.dump --histogram x.csv
expect_error "no column c_fjl\[99\]" good.dump --histogram c.csv --column "c_fjl[99]"
{ snap 0 1; echo "1 2 0 0"; } > short.dump
expect_error "short.dump:10: entry has 4 values, header names 6" short.dump --histogram s.csv
{ snap 10 1; echo "1 2 0 0 0 1"; snap 5 1; echo "1 2 0 0 0 1"; } > back.dump
expect_error "back.dump:.*time steps go backwards" back.dump --histogram b2.csv
expect_error "would overwrite the input" good.dump --histogram good.dump
{ snap 0 2; echo "1 2 0 x 0 1"; echo "1 3 0 0 1 2"; } > badnum.dump   # a number error names file:line, column and text
expect_error "badnum.dump:10: column 4 \(c_fjl\[4\]\): 'x' is not a finite number" badnum.dump --histogram n.csv
[ ! -e t.csv ] && [ ! -e e.csv ] && [ ! -e c.csv ] && [ ! -e s.csv ] && [ ! -e n.csv ] || { echo "FAIL: output written on error"; exit 1; }
# a truncated last snapshot is skipped with a warning, the complete one before it used (as fjpost)
{ snap 0 2; echo "1 2 0 0 0 1"; echo "1 3 0 0 1 2"; snap 10 3; echo "1 2 0 0 0 1"; } > cut.dump
"$bin" cut.dump --histogram cut.csv > out.txt 2>&1 || { echo "FAIL: truncated last snapshot: $(cat out.txt)"; exit 1; }
grep -q "fj_bonds: warning: cut.dump:12: last snapshot truncated" out.txt && grep -q "fj_bonds: step 0, 2 bonds" out.txt ||
  { echo "FAIL: truncated last snapshot: $(cat out.txt)"; exit 1; }
# --compute-id: the default columns of another compute flatjoint/local ID
sed 's/c_fjl\[/c_bd[/g' good.dump > bd.dump
"$bin" bd.dump --compute-id bd --histogram hb.csv --bins 3 --vtk hb.vtp > out.txt
[ "$(awk -F, 'NR > 2 { printf "%s ", $3 }' hb.csv)" = "$(awk -F, 'NR > 2 { printf "%s ", $3 }' h.csv)" ] || { echo "FAIL --compute-id"; exit 1; }
expect_error "no column c_fjl\[15\]" bd.dump --histogram hb2.csv
echo "fj_bonds: histogram and VTK of a known table right; 8 bad inputs refused with file and line; a cut last snapshot skipped; --compute-id"
# fj_plot: a PNG from a table; a short table refused
plot=$(dirname "$bin")/fj_plot
printf "# x y\n0 0\n1 1\n2 4\n" > curve.txt
"$plot" curve.txt curve.png --x 1 --y 2 > /dev/null
[ "$(head -c 8 curve.png | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || { echo "FAIL fj_plot: not a PNG"; exit 1; }
printf "0 0\n" > one.txt
if "$plot" one.txt one.png > out.txt 2>&1 || ! grep -q "fewer than 2 data lines" out.txt || [ -e one.png ]; then
  echo "FAIL fj_plot: one-line table"; exit 1; fi
echo "fj_plot: PNG written; a one-line table refused"
