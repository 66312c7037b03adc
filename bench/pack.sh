#!/usr/bin/env bash
# Packing generator: time, solid fraction, coordination for 5,000 / 20,000 / 50,000 spheres
# (periodic cells at phi 0.63, radii 0.5-0.83 mm, gap 5e-5 m) and a 20,000-sphere cut prism.
set -euo pipefail
build=$(cd "$(dirname "$0")/../build" && pwd)
tmp=$(mktemp -d)
for n in 5000 20000 50000; do
  echo "== $n spheres, periodic cell, phi 0.63"
  "$build/fj_pack" "$tmp/p.data" --count "$n" --phi 0.63 --periodic xyz --gap 5e-5 --force | grep -v wrote
done
echo "== 20000 spheres, prism 1 x 1 x 2.5 cut from a periodic cell, phi 0.63"
"$build/fj_pack" "$tmp/p.data" --count 20000 --phi 0.63 --aspect 1 1 2.5 --gap 5e-5 --force | grep -v wrote
echo "== 5000 spheres, periodic cell, phi 0.64 (near jamming)"
"$build/fj_pack" "$tmp/p.data" --count 5000 --phi 0.64 --periodic xyz --gap 5e-5 --force | grep -v wrote
rm -rf "$tmp"
