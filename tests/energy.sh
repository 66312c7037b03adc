#!/usr/bin/env bash
# Energy of undamped bonded assemblies at 0.9 of the critical time step (tests/decks/energy.in):
# the mean total energy over the last 10,000 of 100,000 steps against the first 10,000, for
#   1: the spinning pair of issue 14 (omega1 = (20, -20, 0), omega2 = (20, 20, 0) rad/s, bond on x),
#   2: a pair with random spins and velocities,
#   3: a 13-sphere FCC cluster (a centre and its 12 touching neighbours, 42 bonds), random motion,
# each with 1 and 16 elements, on 1 and 2 MPI ranks. Passes when every |drift| < 1e-5, nothing
# failed, the bonds exist and hold energy. Usage: energy.sh BUILD_DIR DECKS_DIR WORK_DIR
set -euo pipefail
build=$1 decks=$2 work=$3
mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
tolerance=1e-5

# data file: "x y z vx vy vz wx wy wz" per sphere on stdin; R = 1 mm, density 2500
write_data() {
  awk -v out="$1" '{ n++; line[n] = $0 }
    END {
      print "LIGGGHTS data file: tests/energy.sh\n\n" n " atoms\n1 atom types\n" > out
      print "-0.006 0.006 xlo xhi\n-0.006 0.006 ylo yhi\n-0.006 0.006 zlo zhi\n\nAtoms\n" > out
      for (i = 1; i <= n; i++) { split(line[i], a, " "); printf "%d 1 0.002 2500 %s %s %s\n", i, a[1], a[2], a[3] > out }
      print "\nVelocities\n" > out
      for (i = 1; i <= n; i++) { split(line[i], a, " "); printf "%d %s %s %s %s %s %s\n", i, a[4], a[5], a[6], a[7], a[8], a[9] > out }
    }'
}
# random velocity (+-0.01 m/s) and spin (+-20 rad/s) components, fixed seed
random_motion() {
  awk -v seed="$1" '{ srand(seed + NR); printf "%s", $0
    for (c = 0; c < 3; c++) printf " %.6f", 0.02 * (rand() - 0.5)
    for (c = 0; c < 3; c++) printf " %.6f", 40 * (rand() - 0.5)
    printf "\n" }'
}
printf '0 0 0 0 0 0 20 -20 0\n0.002 0 0 0 0 0 20 20 0\n' | write_data case1.data
printf '0 0 0\n0.002 0 0\n' | random_motion 11 | write_data case2.data
# FCC nearest neighbours of the origin at 2 R: the 12 permutations of (+-1, +-1, 0) sqrt2 R
awk 'BEGIN { d = 0.0014142135623730951; print "0 0 0"
  for (s1 = -1; s1 <= 1; s1 += 2) for (s2 = -1; s2 <= 1; s2 += 2) {
    printf "%.17g %.17g 0\n", s1 * d, s2 * d; printf "%.17g 0 %.17g\n", s1 * d, s2 * d
    printf "0 %.17g %.17g\n", s1 * d, s2 * d } }' | random_motion 23 | write_data case3.data

status=0
for c in 1 2 3; do
  for el in "1 1" "2 8"; do
    set -- $el
    for np in 1 2; do
      line=$(mpirun -np $np "$build/liggghts-fj" -log none -echo none -var case $c -var data case$c.data \
               -var nr "$1" -var nal "$2" -in "$decks/energy.in" 2>&1 | grep -a '^ENERGY' || true)
      if [ -z "$line" ]; then echo "FAIL case $c elements $1x$2 ranks $np: no ENERGY line"; status=1; continue; fi
      verdict=$(echo "$line" | awk -v tol=$tolerance '{ for (k = 1; k < NF; k++) v[$k] = $(k + 1)
        d = v["drift"] < 0 ? -v["drift"] : v["drift"]
        print (d < tol && v["broken"] == 0 && v["intact_bonds"] > 0 && v["mean"] > 0) ? "ok" : "FAIL" }')
      echo "$verdict ranks $np: $line"
      [ "$verdict" = ok ] || status=1
    done
  done
done
[ $status = 0 ] && echo "PASS energy drift below $tolerance in every case" || echo "FAIL energy drift"
exit $status
