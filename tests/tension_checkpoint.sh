#!/usr/bin/env bash
# Checkpoints of the tension test (examples/tension/in.tension -var checkpoint) through fjcalibrate
# --checkpoint, on one 1,000-sphere softening bar (G_I 20 J/m^2, grip strain rate 0.4 /s, stop at 0.8
# of the peak), three ways side by side, each fjcalibrate's first simulation alone (--max-simulations 1):
#  whole    with a checkpoint every 2,000 steps, never stopped;
#  stopped  the same, fjcalibrate stopped by SIGTERM once its simulation's second checkpoint was read
#           back (checkpoint.in names step 4,000), then run again: it continues the simulation in
#           its directory from that checkpoint and logs the same result, bit for bit, as `whole`
#           (every series segment and the bond dump byte-identical; the seconds summed over both);
#  plain    without checkpoints: the series identical up to the first checkpoint, the apparent
#           strength and E_ap within 1e-5 after it (a continued segment's set-up re-shrink-wraps the
#           box whose section divides the grip force: a last-bit change of the stress).
# fjpost on the checkpointed run's series joins its segments (E_ap as logged).
# Then a continued deck refuses a state file cut short.
# usage: tension_checkpoint.sh BUILD_DIR WORK_DIR
set -uo pipefail   # no -e: each check reports PASS or FAIL; the set-up steps exit on failure
build=$(cd "$1" && pwd) work=$2
src=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_hwloc_base_binding_policy=none
fail=0
check() { if [ "$1" -eq 0 ]; then echo "PASS: $2"; else echo "FAIL: $2"; fail=1; fi; }
trap 'kill $(jobs -p) 2> /dev/null || true' EXIT
read -r _ _ gap < <(bash "$src/examples/common/make_specimen.sh" "$build" 1000 7 bar.data 2> pack.txt) || { cat pack.txt; exit 1; }
cal() {  # WORK [options]: fjcalibrate's first tension simulation (exec: a background call's PID is fjcalibrate's)
  local w=$1; shift
  exec "$build/fjcalibrate" --work "$w" --specimen bar.data --strength 6.5e6 --gap "$gap" --start-sigma0 6e6 --start-gI 20 \
    --erate 0.4 --tension-stop 0.8 --max-simulations 1 --progress 0 --np 1 --jobs 1 --decks "$src" "$@"
}
cal plain > plain.txt 2>&1 & p1=$!
cal whole --checkpoint 2000 > whole.txt 2>&1 & p2=$!
cal stopped --checkpoint 2000 > stopped_first.txt 2>&1 & p3=$!
sim=stopped/sims/0000
while ! grep -qsx "variable ck equal 4000" "$sim/checkpoint.in"; do kill -0 "$p3" 2> /dev/null || break; sleep 0.2; done
kill -TERM "$p3"; wait "$p3"; st=$?
[ "$st" -ne 0 ] && [ -s "$sim/specimen_4000.restart" ] && ! grep -q " | " stopped/calibration.log
check $? "fjcalibrate stopped by SIGTERM after its simulation's second checkpoint: nothing logged (exit $st), the checkpoint kept"
(cal stopped --checkpoint 2000) > stopped.txt 2>&1; st=$?
[ "$st" -eq 3 ] && grep -q "fjcalibrate: continue tension .* ($work/$sim, from its checkpoint at step 4000)" stopped.txt &&
  [ ! -e stopped/sims/0001 ] && [ "$(grep -c "^TENSION: continued at step 4000 from specimen_4000.restart (peak so far .* Pa)$" "$sim/screen")" -eq 2 ]
check $? "run again, it continues the simulation in its directory from step 4000 (exit $st)"
wait "$p1" && wait "$p2"; st=$?
[ "$st" -eq 3 ] || { tail -5 plain.txt whole.txt; exit 1; }
result() {  # WORK: the logged results (E nu strength es_ratio, 17 digits) of its one simulation, without the run time
  grep " | " "$1/calibration.log" | awk -F' [|] ' '{ n = split($2, w, " "); s = ""
    for (i = 1; i < n; i += 2) if (w[i] != "seconds") s = s " " w[i] " " w[i + 1]; print s }'
}
[ -n "$(result whole)" ] && [ "$(result whole)" = "$(result stopped)" ] ||
  { echo "the logs:"; cat whole/calibration.log stopped/calibration.log; false; }
check $? "the continued simulation logs the result of the uninterrupted one bit for bit:$(result stopped)"
same=0
for f in whole/sims/0000/tension_series*.txt whole/sims/0000/tension_bonds.dump; do
  cmp -s "$f" "stopped/sims/0000/${f##*/}" || { echo "differs: ${f##*/}"; same=1; }
done
[ "$(ls whole/sims/0000/tension_series_from_*.txt | wc -l)" -ge 2 ] && [ "$same" -eq 0 ]
check $? "every series segment and the bond dump byte-identical ($(ls whole/sims/0000/tension_series_from_*.txt | wc -l) segments after the first)"
rows=$(grep -vc '^#' whole/sims/0000/tension_series.txt)
cmp -s whole/sims/0000/tension_series.txt <(head -n "$((rows + 1))" plain/sims/0000/tension_series.txt) &&
  [ "$(awk '!/^#/ { s = $1 } END { print s }' whole/sims/0000/tension_series.txt)" = 2000 ]
check $? "up to the first checkpoint the series is that of the run without checkpoints ($rows rows to step 2000)"
awk -v a="$(result whole)" -v b="$(result plain)" 'BEGIN {
  sub(/.*[|]/, "", a); sub(/.*[|]/, "", b); n = split(a, x, " "); split(b, y, " ")   # the results, after the key
  for (i = 1; i < n; ++i) if (x[i] == "strength" || x[i] == "E") {
    d = x[i + 1] / y[i + 1] - 1; printf "%s: %s with checkpoints, %s without (%.2g)\n", x[i], x[i + 1], y[i + 1], d
    if (d * d > 1e-10) bad = 1; seen++ }
  exit bad || seen != 2 }'
check $? "E_ap and the strength within 1e-5 of those without checkpoints"
# fjpost reads the segments too (joined in memory): its E_ap is the logged one
"$build/fjpost" whole/sims/0000/tension_series.txt --out fjpost_whole --no-png > fjpost_whole.txt 2>&1
awk -v a="$(result whole)" '$1 == "E_ap_Pa" { f = $2 } END {
  sub(/.*[|]/, "", a); n = split(a, x, " "); for (i = 1; i < n; ++i) if (x[i] == "E") e = x[i + 1]
  printf "fjpost E_ap %s, logged %s\n", f, e; exit !(f > 0 && (f / e - 1) ^ 2 < 1e-11) }' fjpost_whole.txt
check $? "fjpost on the series of a checkpointed run joins its segments: E_ap as logged"
# the seconds of the continued simulation: both segments (the logged seconds exceed the stopped one's)
ended=$(awk '$1 == "start" { s = $2 } $1 == "end" { t += $2 - s } END { print t + 0 }' "$sim/segments.txt")
logged=$(grep " | " stopped/calibration.log | awk '{ for (i = 1; i < NF; ++i) if ($i == "seconds") print $(i + 1) }')
awk -v e="$ended" -v l="$logged" 'BEGIN { exit !(e > 0 && l > e) }'
check $? "the stopped segment counted in the logged run time ($logged s, of which $ended s before the stop)"
# a state file cut short: the continued deck refuses it (nothing run)
mkdir cut && cp "$sim"/specimen_*.restart "$sim"/specimen_*.state cut/ 2> /dev/null
ck=$(ls cut/specimen_*.state | sed 's/.*specimen_\([0-9]*\)\.state/\1/' | sort -n | tail -n 1)
printf 'variable ck equal %s\nvariable ckold equal 0\n' "$ck" > cut/checkpoint.in && sed -i '$d' "cut/specimen_$ck.state"
(cd cut && "$build/liggghts-fj" -log none -echo none -var common "$src/examples/common" -var data ../bar.data -var gap "$gap" \
  -var checkpoint 2000 -var resume 1 -in "$src/examples/tension/in.tension" > screen 2>&1); st=$?
[ "$st" -ne 0 ] && grep -q "ERROR: in.tension: resume: specimen_$ck.state is not whole" cut/screen
check $? "a continued deck refuses a state file cut short (exit $st)"
[ "$fail" -eq 0 ] && echo "ALL PASS"
exit $fail
