#!/usr/bin/env bash
# fjpost's crack map on a stored WST-like bond dump (tests/post/data/wst_map.dump and its series,
# written by tests/post/make_map_data.py): the bonds drawn per state and mode equal those counted
# in the dump (independently, here with awk), the map is projected along the thinnest axis (z),
# the lone broken-in-shear bond at (5, 20) mm is drawn in the shear colour at the pixel
# crack_map.csv gives it, and the notch tip line of the series' outline is black where the
# pixel mapping (fitted here from two drawn bonds) puts it.     usage: crack_map.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
data=$here/post/data
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$build/fjpost" "$data/wst_map.dump" --out map > report.txt
value() { awk -v k="$1" '$1 == k { print $2 }' report.txt; }
# the dump's own counts: state (column 12) and mode from the failed elements (10 tension, 11 shear)
read -r bt bs bm dt ds dm < <(awk '/^ITEM: ENTRIES/ { on = 1; next } on && NF > 12 && $12 > 0 {
    mode = ($10 > 0 && $11 > 0) ? "m" : ($11 > 0 ? "s" : "t"); n[($12 == 2 ? "b" : "d") mode]++ }
  END { print n["bt"] + 0, n["bs"] + 0, n["bm"] + 0, n["dt"] + 0, n["ds"] + 0, n["dm"] + 0 }' "$data/wst_map.dump")
got="$(value map_broken_tension) $(value map_broken_shear) $(value map_broken_mixed) $(value map_damaged_tension) $(value map_damaged_shear) $(value map_damaged_mixed)"
[ "$got" = "$bt $bs $bm $dt $ds $dm" ] || { echo "FAIL: drawn $got, the dump has $bt $bs $bm $dt $ds $dm"; exit 1; }
rows=$(awk -F, 'NR > 1' map/crack_map.csv | wc -l)
[ "$rows" -eq $((bt + bs + bm + dt + ds + dm)) ] || { echo "FAIL: crack_map.csv has $rows bonds"; exit 1; }
[ "$(value map_normal_axis)" = 2 ] || { echo "FAIL: projected along axis $(value map_normal_axis), not z (2)"; exit 1; }
echo "crack map: broken tension/shear/mixed $bt/$bs/$bm, damaged $dt/$ds/$dm drawn, as in the dump; projected along z"
# the lone broken-in-shear bond: its pixel is in the shear colour (30, 60, 200), +-1 pixel
read -r col row < <(awk -F, '$1 == 0.005 && $2 == 0.02 { print $3, $4 }' map/crack_map.csv)
[ -n "${col:-}" ] || { echo "FAIL: the bond at (5, 20) mm is not in crack_map.csv"; exit 1; }
python3 "$here/lib/png_pixel.py" map/crack_map.png "$col" "$row" 1 > lone.txt
grep -qv "^30 60 200$" lone.txt && { echo "FAIL: pixels about ($col, $row) are not the shear colour: $(tr '\n' ' ' < lone.txt)"; exit 1; }
echo "the broken-in-shear bond at (5, 20) mm is drawn in blue at pixel ($col, $row)"
# pixel = a + b u (column), c - d v (row): from the lone bond and a crack bond at (12, 1.5) mm
read -r col2 row2 < <(awk -F, '$1 == 0.012 && $2 == 0.0015 { print $3, $4; exit }' map/crack_map.csv)
read -r tc tr < <(awk -v c1="$col" -v r1="$row" -v c2="$col2" -v r2="$row2" 'BEGIN {
  b = (c2 - c1) / (12 - 5); d = (r2 - r1) / (1.5 - 20)   # pixels per mm
  # the notch tip (y 15.4 mm) at x = 12.6 mm (inside the 2.4 mm wide notch, off the crack bonds column)
  printf "%d %d\n", c1 + b * (12.6 - 5) + 0.5, r1 + d * (15.4 - 20) + 0.5 }')
python3 "$here/lib/png_pixel.py" map/crack_map.png "$tc" "$tr" 1 | awk '$1 < 80 && $2 < 80 && $3 < 80 { dark++ } END { exit !(dark > 0) }' ||
  { echo "FAIL: no black notch-tip line near pixel ($tc, $tr)"; exit 1; }
echo "the notch tip outline is at pixel row $tr, where the mapping puts y = 15.4 mm"
# softening bonds (column 22: elements softening, none separated) drawn apart: a grid of intact bonds,
# 3 softening ones and a lone softening bond at (5, 20) mm in amber (240, 170, 40), counted apart
awk 'BEGIN { print "ITEM: TIMESTEP\n1000\nITEM: NUMBER OF ENTRIES\n148\nITEM: BOX BOUNDS ff ff ff\n0 0.024\n0 0.024\n0 0.012"
  printf "ITEM: ENTRIES"; for (k = 1; k <= 23; k++) if (k != 16 && k != 18 && k != 19) printf " c_fjl[%d]", k; print ""
  t = 1
  for (i = 0; i < 12; i++) for (j = 0; j < 12; j++) {
    x = 0.001 + 0.002 * i; y = 0.001 + 0.002 * j
    printf "%d %d %.6g %.6g 0.006 1 0 0 16 0 0 0 -1 -1 6e6 1e-4 1 1 0 0\n", t, t + 1, x, y; t += 2 }
  for (k = 0; k < 3; k++) printf "%d %d 0.012 %.6g 0.006 1 0 0 12 0 0 1 100 100 6e6 1e-4 1 1 4 0.1\n", t + 2 * k, t + 2 * k + 1, 0.002 + 0.004 * k
  printf "%d %d 0.005 0.02 0.006 1 0 0 10 0 0 1 100 100 6e6 1e-4 1 1 6 0.2\n", t + 6, t + 7 }' > softening.dump
"$build/fjpost" softening.dump --out soft > report_soft.txt
[ "$(awk '$1 == "map_softening" { print $2 }' report_soft.txt)" = 4 ] || { echo "FAIL: map_softening $(awk '$1 == "map_softening" { print $2 }' report_soft.txt), not 4"; exit 1; }
read -r scol srow < <(awk -F, '$1 == 0.005 && $2 == 0.02 && $5 == 3 { print $3, $4 }' soft/crack_map.csv)
[ -n "${scol:-}" ] || { echo "FAIL: the softening bond at (5, 20) mm is not in crack_map.csv as mode 3"; exit 1; }
python3 "$here/lib/png_pixel.py" soft/crack_map.png "$scol" "$srow" 0 | grep -q "^240 170 40$" ||
  { echo "FAIL: pixel ($scol, $srow) of the softening bond is not amber: $(python3 "$here/lib/png_pixel.py" soft/crack_map.png "$scol" "$srow" 0)"; exit 1; }
echo "softening bonds: 4 counted apart (map_softening), the lone one drawn in amber at pixel ($scol, $srow)"
# --map-normal: the same bonds seen along x
"$build/fjpost" "$data/wst_map.dump" --out mapx --map-normal x > reportx.txt
[ "$(awk '$1 == "map_normal_axis" { print $2 }' reportx.txt)" = 0 ] || { echo "FAIL: --map-normal x"; exit 1; }
echo PASS
