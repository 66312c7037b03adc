#!/usr/bin/env bash
# Under a file-size limit (ulimit -f) liggghts-fj reports the failed write and exits 1: the JSON of
# flatjoint/stiffness is whole or absent (no .part left, the moduli still printed), and a log file or
# a LIGGGHTS dump cut short is reported at the end. Before, SIGXFSZ killed the run with no message and left t.json.part.
# Usage: file_limit.sh BUILD_DIR DECKS_DIR
set -u
build=$1 decks=$2
work=$(mktemp -d)
trap '[ -n "${FJ_KEEP:-}" ] || rm -rf "$work"' EXIT
cd "$work" || exit 1
printf 'while [ ! -e go ]; do sleep 0.05; done\n' > wait_for_go.sh
fail() { echo "FAIL: $*"; cat out.txt; exit 1; }

# run_limited LIMIT_BYTES|log ARGS...: liggghts-fj with the limit set once MPI has started; its screen
# goes through a pipe (not limited); "rc=N" is the last line of out.txt
run_limited() {
  local limit=$1; shift
  rm -f ready go
  ( "$build/liggghts-fj" -echo none "$@" -in "$decks/file_limit.in" 2>&1 & echo $! > pid; wait $!; echo "rc=$?" ) |
    cat > out.txt &
  for _ in $(seq 200); do [ -e ready ] && break; sleep 0.05; done
  [ -e ready ] || fail "the deck did not start"
  [ "$limit" = log ] && limit=$(( $(stat -c %s log.txt) + 64 ))  # 64 bytes more than the log has now
  prlimit --pid "$(cat pid)" --fsize="$limit" || fail "prlimit"
  touch go
  wait
}
cell=(-var deck "$decks/static_cell.in" -var data "$decks/static_floating.data" -var gap 1e-6 -var bc "f f f" -var grips 1)

# 1. the JSON (676 bytes) above a 512-byte limit
run_limited 512 -log none "${cell[@]}" -var opts "tension bot top z file t.json"
grep -q '^rc=1$' out.txt || fail "exit status not 1"
grep -q 'ERROR: flatjoint/stiffness: t.json: cannot write (File too large); nothing of it is left' out.txt || fail "no message"
grep -q 'apparent E' out.txt || fail "the moduli were not printed before the write"
[ ! -e t.json ] && [ ! -e t.json.part ] || fail "a part of t.json is left"

# 2. the log file (1.4 kB) cut short by a limit 64 bytes above what it holds once the deck starts
run_limited log -log log.txt "${cell[@]}" -var opts "tension bot top z"
grep -q '^rc=1$' out.txt || fail "exit status not 1 with the log cut short"
grep -q 'liggghts-fj: the log file could not be written whole' out.txt || fail "no message for the log"
grep -q 'STATIC: done' out.txt || fail "the run did not end"
# 3. a LIGGGHTS dump (600 bytes; its writer checks nothing) above a 256-byte limit: reported at the end, exit 1
run_limited 256 -log none "${cell[@]}" -var opts "tension bot top z" -var dump 1
grep -q '^rc=1$' out.txt || fail "exit status not 1 with the dump cut short"
grep -q 'liggghts-fj: a file reached the file-size limit (ulimit -f): dumps, restart files' out.txt || fail "no message for the dump"
echo "PASS: file-size limit reported (JSON whole or absent, log cut short reported)"
