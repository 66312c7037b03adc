#!/usr/bin/env bash
# fj_pack --image: a 2 x 2 x 2 image of labels 0 | 1 over a periodic cell of edge L (voxel L / 2):
# every sphere with its centre at x < L/2 gets type 1, the others type 2, and the reported
# voxel fractions are 0.5 each, the sphere fractions within 4 binomial standard errors of them.
# usage: image_phases.sh FJ_PACK WORK_DIR
set -u
pack=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
"$pack" cell.data --count 2000 --periodic xyz --phi 0.6 > /dev/null || { echo "FAIL: packing"; exit 1; }
L=$(awk '$3 == "xlo" { print $2 - $1 }' cell.data)
printf '\000\001\000\001\000\001\000\001' > half.raw   # i fastest: label = i
voxel=$(awk -v l="$L" 'BEGIN { printf "%.17g", l / 2 }')
"$pack" image.data --count 2000 --periodic xyz --phi 0.6 --image half.raw --image-dims 2 2 2 --voxel "$voxel" > out.txt ||
  { echo "FAIL: fj_pack --image"; cat out.txt; exit 1; }
cat out.txt
grep -q "image label 0 -> type 1: .* (voxel fraction 0.5000)" out.txt && grep -q "image label 1 -> type 2: .* (voxel fraction 0.5000)" out.txt ||
  { echo "FAIL: the fractions are not reported"; exit 1; }
awk -v half="$(awk -v l="$L" 'BEGIN { print l / 2 }')" '
  /^Atoms/ { on = 1; next } on && NF == 7 { n++; want = ($5 < half) ? 1 : 2; if ($2 != want) bad++; if ($2 == 2) two++ }
  END { se = sqrt(0.25 / n); f = two / n
        if (bad) { print "FAIL: " bad " spheres with the type of the other half"; exit 1 }
        if (f - 0.5 > 4 * se || 0.5 - f > 4 * se) { print "FAIL: fraction of type 2 " f; exit 1 }
        print "PASS: " n " spheres, each with its half'"'"'s type; type 2 fraction " f " (4 s.e. " 4 * se ")" }' image.data
