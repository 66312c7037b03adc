#!/usr/bin/env bash
# Faults that must be caught, each with the message or the count it must give (issue 14):
#   pair_style issued again after installation is refused; a pair displaced beyond the bond
#   range between runs is counted as 16 tension failures releasing the energy it held; a run
#   pushed past the stable step (flatjointTimestepFraction 4, 2.5 and 3 x dt_crit) stops with a
#   blow-up message; the time step that a refusal suggests is accepted; a run continues the last
#   one exactly when nothing changed, and recomputes its forces when a property changed or a
#   bond partner was deleted.
# usage: faults.sh BUILD_DIR DECKS_DIR WORK_DIR
set -uo pipefail
build=$1 decks=$2 work=$3
mkdir -p "$work" && cd "$work" || exit 1
fj() { "$build/liggghts-fj" -log none -echo none "$@" 2>&1 | grep -av '^Style collision'; }
status=0
check() {  # check NAME REGEX OUTPUT
  if printf '%s\n' "$3" | grep -aqE -- "$2"; then echo "ok $1"; else echo "FAIL $1: no match for '$2'"; printf '%s\n' "$3" | tail -5; status=1; fi
}

out=$(fj -var decks "$decks" -var case 1 -in "$decks/faults.in")
check "pair_style issued again" "pair_style was issued again after the bonds were installed at step 0; LIGGGHTS drops the contact history" "$out"

out=$(fj -var decks "$decks" -var case 2 -in "$decks/faults.in")
line=$(printf '%s\n' "$out" | grep -a '^FAULTS case 2')
check "displaced beyond the range between runs" "^FAULTS case 2 tracked 0 failed_tension 16 released " "$line"
# the released energy equals what the bond held before the displacement (6 digits)
echo "$line" | awk '{ for (k = 1; k < NF; k++) v[$k] = $(k + 1)
  d = v["released"] - v["held_before"]; if (d < 0) d = -d
  ok = v["held_before"] > 0 && d <= 1e-6 * v["held_before"]
  printf "%s released %s J, held %s J\n", ok ? "ok" : "FAIL", v["released"], v["held_before"]; exit !ok }' || status=1

out=$(fj -var decks "$decks" -var case 3 -in "$decks/faults.in")
check "an unchanged state continues exactly" "flatjoint: this run continues the last one exactly" "$out"
out=$(fj -var decks "$decks" -var case 4 -in "$decks/faults.in")
if printf '%s\n' "$out" | grep -aq "continues the last one exactly"; then
  echo "FAIL a changed flat-joint property must not continue with the old forces"; status=1
else
  check "a changed property recomputes the forces" "^FAULTS case 4" "$out"
fi

out=$(fj -var decks "$decks" -var case 5 -in "$decks/faults.in")
if printf '%s\n' "$out" | grep -aq "continues the last one exactly"; then
  echo "FAIL a deleted partner must not continue with the old forces"; status=1
else
  # (its failures are not counted: LIGGGHTS rebuilds the history records from the old list, which
  # no longer names the deleted atom; docs/cohesion_flatjoint.md, "Bond range")
  check "a deleted partner: no bond left, forces recomputed" "^FAULTS case 5 tracked 0 " "$out"
fi

# the spinning pair of tests/energy.sh, pushed past the limit
printf 'LIGGGHTS data file\n\n2 atoms\n1 atom types\n\n-0.006 0.006 xlo xhi\n-0.006 0.006 ylo yhi\n-0.006 0.006 zlo zhi\n\nAtoms\n\n1 1 0.002 2500 0 0 0\n2 1 0.002 2500 0.002 0 0\n\nVelocities\n\n1 0 0 0 20 -20 0\n2 0 0 0 20 20 0\n' > pair.data
for fr in 2.5 3; do
  out=$(fj -var data pair.data -var fraction $fr -var tsfrac 4 -var steps 20000 -in "$decks/energy.in")
  check "blow-up at $fr x dt_crit stops" "ERROR on proc 0: flatjoint: blow-up at step [0-9]+: the bond between atoms 1 and 2 moved by .* the time step .* is $fr of the critical one" "$out"
done

# a refused step names a step that is accepted
out=$(fj -var dt 1e-6 -in "$decks/bad_input.in")
suggested=$(printf '%s\n' "$out" | sed -n 's/.*set timestep <= \([0-9.e+-]*\).*/\1/p' | head -1)
check "too large a step is refused with a suggestion" "set timestep <= [0-9.e+-]+" "$out"
out=$(fj -var dt "$suggested" -in "$decks/bad_input.in")
check "the suggested step $suggested is accepted" "Loop time of" "$out"

[ $status = 0 ] && echo "PASS faults" || echo "FAIL faults"
exit $status
