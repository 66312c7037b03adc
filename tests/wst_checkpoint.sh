#!/usr/bin/env bash
# Checkpoints of the WST (examples/wst/in.wst -var checkpoint, run.sh FJ_CHECKPOINT): a run stopped
# after a checkpoint and continued by the same command equals, bit for bit, one that never stopped
# (the same checkpoint interval): the joined series and the bond dump are byte-identical, and so
# fjpost's figures; a checkpointed run against one without checkpoints: the same up to the first
# checkpoint, the F_H-opening curve within 2e-3 of its peak and G_f within 1e-4 after it (LIGGGHTS
# rebuilds the rigid load pieces from their atoms at each segment's set-up: a last-bit change);
# join_series.sh on stored segments that overlap; a missing restart file and a state file cut short
# refused; a work directory of other settings refused.
# 1,400 spheres, opening rate 0.04 m/s, a checkpoint every 8,000 steps (about 1 min on 2 cores).
# usage: wst_checkpoint.sh BUILD_DIR WORK_DIR
set -uo pipefail   # no -e: each check reports PASS or FAIL; the set-up steps exit on failure
build=$(cd "$1" && pwd) work=$2
ex=$(cd "$(dirname "$0")/../examples/wst" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
check() { if [ "$1" -eq 0 ]; then echo "PASS: $2"; else echo "FAIL: $2"; fail=1; fi; }
trap 'kill $(jobs -p) 2> /dev/null || true' EXIT
wst() {  # OUT [VAR=VALUE...]: run.sh on the small prism, one case (m = inf, softening)
  local o=$1; shift
  env FJ_BUILD="$build" FJ_COUNT=1400 FJ_CASES=inf FJ_RATE=0.04 FJ_GI=20 FJ_MAXOPEN=1.5e-4 FJ_PROGRESS=0 FJ_JOBS=1 \
    FJ_OUT="$work/$o" "$@" bash "$ex/run.sh" > "$o.txt" 2>&1
}

# (1) join_series.sh: the first file up to the first segment's start, each segment up to the next's
mkdir -p join && cd join || exit 1
printf '# @maxopen 1\n# wst step fh\n100 1\n200 2\n300 3\n' > wst_series.txt
printf '# wst step fh\n300 30\n400 40\n500 50\n' > wst_series_from_200.txt    # stopped after the next checkpoint
printf '# wst step fh\n500 5\n600 6\n' > wst_series_from_400.txt
bash "$ex/join_series.sh" . && [ "$(cat wst_series.txt)" = "$(printf '# @maxopen 1\n# wst step fh\n100 1\n200 2\n300 30\n400 40\n500 5\n600 6')" ] &&
  [ ! -e wst_series_from_200.txt ] && [ ! -e wst_series_from_400.txt ]
check $? "join_series: rows up to each next segment's start, the header once, the segments removed"
cd "$work" || exit 1

# (2) the same run three ways, side by side: without checkpoints, with them, with them and stopped
wst plain & p1=$!
wst whole FJ_CHECKPOINT=8000 & p2=$!
wst stopped FJ_CHECKPOINT=8000 & p3=$!
# stop the third once its second checkpoint was read back (checkpoint.in names it; LIGGGHTS ends on
# a signal with status 0: run.sh must see it)
while ! grep -qsx "variable ck equal 16000" stopped.resume/m_inf/checkpoint.in; do
  kill -0 "$p3" 2> /dev/null || break; sleep 0.2; done
for d in /proc/[0-9]*; do
  [ "$(readlink "$d/cwd" 2> /dev/null)" = "$work/stopped.resume/m_inf" ] && [[ $(readlink "$d/exe" 2> /dev/null) == */liggghts-fj ]] && kill "${d#/proc/}"
done
wait "$p3"; st=$?
cp stopped.txt stopped_first.txt
grep -q "LIGGGHTS ended before the test did" stopped.txt && [ "$st" -ne 0 ] && [ ! -e stopped ] && [ -s stopped.resume/m_inf/checkpoint.in ]
check $? "a run stopped by a signal after a checkpoint fails (exit $st), its work kept in OUT.resume with the checkpoint"
wait "$p1" && wait "$p2" || { tail -5 plain.txt whole.txt; exit 1; }
# two broken copies of the stopped run: a checkpoint's restart file missing, a state file cut short
cp -r stopped.resume lost.resume && cp -r stopped.resume cut.resume
rm lost.resume/m_inf/wst_16000.restart
sed -i '$d' cut.resume/m_inf/wst_16000.state
wst lost FJ_CHECKPOINT=8000; st=$?
[ "$st" -ne 0 ] && grep -q "checkpoint.in names a checkpoint (step '16000') whose wst_STEP.restart or .state is missing" lost.txt
check $? "a checkpoint whose restart file is missing: refused with what to remove (exit $st)"
wst cut FJ_CHECKPOINT=8000; st=$?
[ "$st" -ne 0 ] && grep -q "ERROR: in.wst: resume: wst_16000.state is not whole" cut.resume/m_inf/screen.wst.2
check $? "a state file cut short: the deck refuses to continue from it (exit $st)"
wst stopped FJ_CHECKPOINT=8000; st=$?
# the second segment read the checkpoint (no set-up of its own) and continued from step 16000
[ "$st" -eq 0 ] && ! grep -q "^SPECIMEN:" stopped/m_inf/screen.wst.2 && [ "$(grep -m1 -o "^WST: continued at step [0-9]*" stopped/m_inf/screen.wst.2)" = "WST: continued at step 16000" ]
check $? "the same command continues it from its last checkpoint, step 16000 (exit $st)"
cmp -s whole/m_inf/wst_series.txt stopped/m_inf/wst_series.txt && cmp -s whole/m_inf/wst.dump stopped/m_inf/wst.dump &&
  diff <(grep -v wrote whole/m_inf/fjpost.txt) <(grep -v wrote stopped/m_inf/fjpost.txt) > /dev/null
check $? "continued = never stopped, bit for bit: the joined series, the bond dump, fjpost's figures ($(grep -c '^[0-9]' whole/m_inf/wst_series.txt) rows)"
ls stopped/m_inf | grep -q "restart\|wst_series_from\|checkpoint.in" && r=1 || r=0
check $r "a finished case keeps no restart, state or segment files"
[ "$(awk '{ print $1, $2 }' stopped/m_inf/segments.txt | tr '\n' ' ')" = "start 1 end 1 start 2 end 2 " ] &&
  awk 'FNR == NR { w = $1; next } { d = $1 - w; if (d < 0) d = -d; exit !(w > 0 && d <= 0.3 * $1) }' stopped/m_inf/wall.txt whole/m_inf/wall.txt
check $? "the wall time counts both segments ($(cat stopped/m_inf/wall.txt) s, the uninterrupted run $(cat whole/m_inf/wall.txt) s: within 30 %)"

# (3) checkpoints against none: identical to the first checkpoint, close after it
paste <(grep '^[0-9]' plain/m_inf/wst_series.txt) <(grep '^[0-9]' whole/m_inf/wst_series.txt) | awk '
  { n++; h = NF / 2; if ($1 != $(h + 1)) bad++
    if ($1 <= 8000) { for (i = 1; i <= h; i++) if ($i != $(i + h)) same_bad++ }
    d = $4 - $(h + 4); if (d < 0) d = -d; if (d > dm) dm = d; if ($4 > pk) pk = $4 }
  END { printf "  %d rows; up to step 8000 identical: %s; largest F_H difference after it %.3g of the peak\n", n, same_bad ? "no" : "yes", dm / pk
        exit !(n > 100 && !bad && !same_bad && dm <= 2e-3 * pk) }'
check $? "with checkpoints against without: the same rows to the first checkpoint, F_H within 2e-3 of its peak after it (4.4e-4 measured)"
awk 'FNR == NR { if ($1 == "G_f_J_per_m2") a = $2; next } $1 == "G_f_J_per_m2" { d = (a - $2) / a; if (d < 0) d = -d
      printf "  G_f %s against %s J/m^2 (%.2g)\n", a, $2, d; exit !(d <= 1e-4) }' plain/m_inf/fjpost.txt whole/m_inf/fjpost.txt
check $? "G_f with checkpoints within 1e-4 of G_f without"

# (4) a work directory of other settings is refused before any work
mkdir -p other.resume && echo "box 1 1 1" > other.resume/settings.txt
wst other FJ_CHECKPOINT=8000; st=$?
[ "$st" -eq 2 ] && grep -q "FJ_CHECKPOINT: $work/other.resume holds a run of other settings" other.txt && [ ! -e other ]
check $? "OUT.resume of other settings refused (exit $st)"
[ "$fail" -eq 0 ] && echo "ALL PASS" || { echo "FAIL"; exit 1; }
