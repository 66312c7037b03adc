#!/usr/bin/env bash
# A stock deck runs unchanged through liggghts-fj and gives the same numbers as
# /usr/bin/liggghts: the packing tutorial of liggghts-doc, shortened by variables only
# (its growth and relaxation phases; insertion, walls, Hertz contacts unchanged).
# usage: stock_deck.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
src=/usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public/packing/in.packing
[ -f "$src" ] || { echo "FAIL: $src missing (package liggghts-doc)"; exit 1; }
rm -rf "$work" && mkdir -p "$work/stock/post" "$work/fj/post"
# the deck hard-codes 50000 growth and 20000 relaxation steps; 2000 and 1000 keep the test short
sed -e 's/^variable\tgrowts equal 50000/variable\tgrowts equal 2000/' \
    -e 's/^variable\trelaxts equal 20000/variable\trelaxts equal 1000/' "$src" > "$work/in.packing"
grep -q "growts equal 2000" "$work/in.packing" || { echo "FAIL: could not shorten the deck"; exit 1; }
(cd "$work/stock" && /usr/bin/liggghts -log log.stock -echo none -in ../in.packing > /dev/null 2>&1)
(cd "$work/fj" && "$build/liggghts-fj" -log log.fj -echo none -in ../in.packing > /dev/null 2>&1)
thermo() { awk '/^ *Step/{on=1; next} /^Loop time/{on=0} on && /^ *[0-9]/' "$1"; }
thermo "$work/stock/log.stock" > "$work/stock.thermo"
thermo "$work/fj/log.fj" > "$work/fj.thermo"
lines=$(wc -l < "$work/stock.thermo")
[ "$lines" -gt 5 ] || { echo "FAIL: no thermo output from /usr/bin/liggghts"; exit 1; }
if cmp -s "$work/stock.thermo" "$work/fj.thermo"; then
  echo "packing tutorial: $lines thermo lines identical between /usr/bin/liggghts and liggghts-fj"
else
  echo "FAIL: thermo output differs"; diff "$work/stock.thermo" "$work/fj.thermo" | head; exit 1
fi
