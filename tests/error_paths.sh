#!/usr/bin/env bash
# Every error reaches the screen and the log whole, once, with nothing after it: a refusal
# (all ranks), a stop found by one rank, LIGGGHTS' own Error::one and Error::all; on 1 rank
# without mpirun, with mpirun -np 1 and -np 2; stdout redirected to a file and on a terminal
# (script); LIGGGHTS' "tip of the day" branch forced (LD_PRELOAD, rand() = 0).
# usage: error_paths.sh BUILD_DIR DECKS_DIR WORK_DIR SHIM.so        prints PASS or FAIL lines
set -u
build=$1 decks=$2 work=$3 shim=$4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_hwloc_base_binding_policy=none
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
printf 'include no_such_file.in\n' > own_one.in     # LIGGGHTS' Error::one (input.cpp)
printf 'no_such_command 1\n' > own_all.in           # LIGGGHTS' Error::all (Unknown command)
bin="$build/liggghts-fj"
# name | deck arguments | regex of the message line (without its "(file:line)" suffix) | log expected
cases=(
  "refusal|-var dt 1 -in $decks/bad_input.in|ERROR: flatjoint: timestep 1 s is above the stable limit|yes"
  "stop0|-var same 1 -var same_at -0.005 -in $decks/bad_input.in|ERROR on proc 0: flatjoint: non-finite force or torque .* at step 0|yes"
  "stop1|-var same 1 -var same_at 0.005 -in $decks/bad_input.in|ERROR on proc [01]: flatjoint: non-finite force or torque .* at step 0|${FJ_LOG_RANK1:-no}"
  "own_one|-in own_one.in|ERROR on proc 0: Cannot open input script no_such_file.in|${FJ_LOG_OWN_ONE:-yes}"
  "own_all|-in own_all.in|ERROR: Unknown command: no_such_command 1|yes"
  "own_universe|-nosuchflag -in own_all.in|ERROR: Invalid command-line argument|no"
  "own_fix|-var thermal 7 -in $decks/bad_input.in|ERROR: Fix property/global \\(id th3\\): There is already a fix|yes"
)
fail=0
check() {  # name file regex: the message line once, whole; no other line with a (file:line) suffix; valid UTF-8
  local n=$1 f=$2 re=$3 k o
  tr -d '\r' < "$f" > "$f.lf"
  k=$(grep -aEc "^$re.* \([^ ()]+:[0-9]+\)$" "$f.lf")
  o=$(grep -aEc '\([^ ()]+\.(cpp|h):[0-9]+\)$' "$f.lf")
  if [ "$k" != 1 ] || [ "$o" != 1 ] || ! iconv -f UTF-8 -t UTF-8 "$f.lf" > /dev/null 2>&1; then
    echo "FAIL $n: $f: message lines $k, lines with a (file:line) suffix $o (want 1 and 1), UTF-8 $(iconv -f UTF-8 -t UTF-8 "$f.lf" > /dev/null 2>&1 && echo ok || echo invalid)"
    fail=1
  else echo "ok   $n: $f"; fi
}
for c in "${cases[@]}"; do
  IFS='|' read -r name args re want_log <<< "$c"
  for how in single mpirun1 mpirun2; do
    [ "$name" = stop0 ] && [ "$how" != mpirun2 ] && continue   # one rank: stop1 covers it
    case $how in single) pre=();; mpirun1) pre=(mpirun -np 1);; mpirun2) pre=(mpirun -np 2);; esac
    for tty in file terminal; do
      n=$name.$how.$tty
      cmd=("${pre[@]}" env LD_PRELOAD="$shim" "$bin" -log "log.$n" -echo none $args)
      if [ $tty = file ]; then "${cmd[@]}" > "screen.$n" 2> "stderr.$n"; rc=$?
      else script -qec "$(printf '%q ' "${cmd[@]}")" /dev/null < /dev/null > "screen.$n" 2>&1; rc=$?; fi
      [ $rc != 0 ] || { echo "FAIL $n: exit status 0"; fail=1; }
      check "$n" "screen.$n" "$re"
      # the log: LIGGGHTS' first line survives the abort; the message in it where it can be
      if [ "$name" != own_universe ] && ! grep -aq '^LIGGGHTS (Version' "log.$n" 2>/dev/null; then echo "FAIL $n: log.$n lost its first line"; fail=1; fi
      [ "$want_log" = yes ] && [ ! "$name" = stop1 -o "$how" != mpirun2 ] && check "$n" "log.$n" "$re"
      [ "$name" = stop1 ] && [ "$how" = mpirun2 ] && [ "$want_log" = yes ] && check "$n" "log.$n" "$re"
    done
  done
done
[ $fail = 0 ] && echo PASS || echo FAIL
