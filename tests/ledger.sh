#!/usr/bin/env bash
# The energy ledger balances the work of the load in a tension test (tests/decks/ledger.in): the
# 640-sphere lattice with Weibull strengths (m = 3) and softening elements (G_I 5, G_II 25 J/m^2),
# its top grip pulled at 0.05 m/s for 4,500 steps, through the peak force and on into the specimen's
# softening (73 % of the peak, elements softening and separated). The grip's work (the trapezoidal
# rule over every step's force) must equal the kinetic energy of the free spheres + the bonds'
# stored energy + fracture + friction + damping (compute flatjoint 8, 9, 10, 16), with Cundall
# damping to 1e-6 of the work and without it to 1e-5 (velocity Verlet's own energy error), and the
# fracture energy's split by mode must add up.
# usage: ledger.sh BUILD_DIR DECKS_DIR WORK_DIR
set -uo pipefail
build=$1 decks=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
"$build/fj_lattice" lat.data 4 4 10 0.001 > /dev/null
dtcrit=6.54652e-08 fraction=0.5 vpull=0.05 steps=4500
status=0
for alpha in 0.7 0; do
  "$build/liggghts-fj" -log none -echo none -var decks "$decks" -var data lat.data -var dtcrit $dtcrit \
    -var fraction $fraction -var vpull $vpull -var alpha $alpha -var total $steps -in "$decks/ledger.in" > run_$alpha.log 2>&1 ||
    { echo "FAIL the deck did not run (alpha $alpha)"; tail -3 run_$alpha.log; status=1; continue; }
  tol=$([ "$alpha" = 0 ] && echo 1e-5 || echo 1e-6)
  awk -v v=$vpull -v dt="$(awk -v a=$fraction -v c=$dtcrit 'BEGIN { printf "%.17g", a * c }')" -v tol=$tol -v alpha=$alpha '
    /^ +Step/ { on = 1; next }
    on && NF == 13 && $1 ~ /^[0-9]+$/ {
      if ($1 > 0) work += -0.5 * ($2 + fprev) * v * dt
      fprev = $2; peak = ($2 < -peak ? -$2 : peak); force = -$2
      ke = $3 + $4; u = $5; fr = $6; fc = $7; damp = $8; f1 = $9; f2 = $10; soft = $11; sep = $12 + $13 }
    END {
      ledger = ke + u + fr + fc + damp; rel = (work - ledger) / work
      ok = (rel < tol && rel > -tol) && (f1 + f2 - fr < 1e-12 * fr && fr - f1 - f2 < 1e-12 * fr) && soft > 0 && sep > 0 && force < 0.9 * peak
      printf "%s damping alpha %s: work %.10e J, ledger %.10e J (kinetic %.3e, stored %.3e, fracture %.3e = I %.3e + II %.3e, friction %.3e, damping %.3e): |1 - ledger / work| = %.2e (limit %s); %d elements softening, %d separated, force %.1f %% of the peak\n",
             ok ? "ok" : "FAIL", alpha, work, ledger, ke, u, fr, f1, f2, fc, damp, rel < 0 ? -rel : rel, tol, soft, sep, 100 * force / peak
      exit ok ? 0 : 1 }' run_$alpha.log || status=1
done
[ $status = 0 ] && echo "PASS the energy ledger balances the work of the load" || echo "FAIL energy ledger"
exit $status
