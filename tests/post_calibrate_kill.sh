#!/usr/bin/env bash
# fjcalibrate killed with SIGKILL (or SIGTERM, SIGINT: forwarded) while its simulations run: within
# 2 s no process of theirs (sh, mpirun, liggghts-fj) is left (issue 14: they ran on as orphans). Processes are found by their
# working directory under this test's WORK_DIR, so other runs on the machine are not touched.
# The 6,000-sphere cell makes each simulation run for about 7 s, so that orphans would be seen.
# usage: post_calibrate_kill.sh BUILD_DIR WORK_DIR [SIGNAL: KILL (default), TERM, INT]
set -euo pipefail
build=$(cd "$1" && pwd) sig=${3:-KILL}
rm -rf "$2" && mkdir -p "$2" && cd "$2"
work=$(pwd -P)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
"$build/fj_pack" cell.data --count 6000 --phi 0.63 --periodic xyz --seed 11 > /dev/null   # a 7 s probe
left() {  # "pid:command" of the processes working in a simulation directory of this test
  local p
  for p in $(find /proc -mindepth 2 -maxdepth 2 -name cwd -lname "$work/cal/*" 2> /dev/null | cut -d/ -f3); do
    printf '%s:%s\n' "$p" "$(tr '\0' ' ' < "/proc/$p/cmdline" 2> /dev/null | cut -c1-60)"
  done
}
"$build/fjcalibrate" --work cal --cell cell.data --E 5e9 --jobs 2 > cal.txt 2>&1 &
cal=$!
for _ in $(seq 100); do
  [[ $(left) == *liggghts-fj* ]] && break
  sleep 0.05
done
if [[ $(left) != *liggghts-fj* ]]; then
  kill -9 "$cal" 2> /dev/null || true; cat cal.txt; echo "FAIL: no simulation seen running within 5 s"; exit 1
fi
kill -s "$sig" "$cal"
wait "$cal" 2> /dev/null || true
for _ in $(seq 40); do
  [ -z "$(left)" ] && break
  sleep 0.05
done
survivors=$(left)
if [ -n "$survivors" ]; then
  echo "FAIL: left behind by fjcalibrate killed by SIG$sig:"; echo "$survivors"
  while IFS= read -r line; do   # this test's own orphans, by id
    pid=${line%%:*}
    [[ $pid =~ ^[0-9]+$ ]] && kill -9 "$pid" 2> /dev/null || true
  done <<< "$survivors"
  exit 1
fi
echo "PASS: no simulation process survives fjcalibrate killed by SIG$sig"
