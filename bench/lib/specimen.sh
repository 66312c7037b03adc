# The same-pairs specimen of the benchmarks (sourced; needs $build): specimen CELLS writes
#   lattice_CELLS.data  bench/run.sh's jittered FCC lattice (CELLS^3 x 4 spheres, R 0.95-1 mm), or with
#                       FJ_SIDE_SPECIMEN=pack a dense random packing of CELLS spheres (fj_pack, R 0.5-0.83
#                       mm, solid fraction 0.63, box 1 x 1 x 2.5; one atom type declared as two: the bench
#                       deck sets properties for two types)
#   hertz_CELLS.data    its twin for stock `hertz tangential history`: every diameter grown by the flat
#                       joints' installation gap (6e-5 m, + 1e-12), so that a pair overlaps iff it gets a bond
specimen() {
  if [ "${FJ_SIDE_SPECIMEN:-lattice}" = pack ]; then
    [ -f "lattice_$1.data" ] || { "$build/fj_pack" "lattice_$1.data" --count "$1" --phi 0.63 --aspect 1 1 2.5 --force > /dev/null &&
      sed -i 's/^1 atom types$/2 atom types/' "lattice_$1.data"; }
  else
    [ -f "lattice_$1.data" ] || "$build/fj_lattice" "lattice_$1.data" "$1" "$1" "$1" 0.001 > /dev/null
  fi
  [ -f "hertz_$1.data" ] || awk '/^Atoms/ { atoms = 1; print; next } atoms && NF >= 7 { $3 = sprintf("%.17g", $3 + 6e-5 + 1e-12) } { print }' \
    "lattice_$1.data" > "hertz_$1.data"
}
