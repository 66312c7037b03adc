#!/usr/bin/env bash
# The post-processing tools and fj_pack under faults (issue 14, "Bad input and nothing lost"):
# a full disk (a file-size limit), bad numbers, cut and overlong files. Each case asserts the exit
# status, the message (tool, option or file:line, value, allowed range) and that no output and no
# .part file is left.   usage: post_faults.sh BUILD_DIR WORK_DIR CASE
set -euo pipefail
build=$(cd "$1" && pwd) case=$3
rm -rf "$2" && mkdir -p "$2" && cd "$2"

fail() { echo "FAIL: $case: $*"; exit 1; }
# expect STATUS REGEX CMD...: CMD exits with STATUS and says something matching REGEX (its output
# goes through a pipe, so that a file-size limit on CMD does not cut it)
expect() {
  local want=$1 re=$2 got=0 said; shift 2
  said=$("$@" 2>&1) || got=$?
  printf '%s\n' "$said" > out.txt
  [ "$got" -eq "$want" ] || fail "'$*' exited $got, not $want: $(head -c 600 out.txt)"
  grep -Eq -- "$re" out.txt || fail "'$*' said: $(head -c 600 out.txt)"
}
# limited KB CMD...: CMD with files limited to KB kilobytes, as on a full disk: the tool must
# ignore SIGXFSZ itself; ignored [KB] also ignores it in the caller (a full disk: ENOSPC, no signal)
limited() { local kb=$1; shift; ( ulimit -f "$kb"; exec "$@" ); }
ignored() { local kb=$1; shift; ( trap '' XFSZ; ulimit -f "$kb"; exec "$@" ); }
# full_disk REGEX KB CMD...: both ways, exit status 1 and the message
full_disk() {
  local re=$1 kb=$2; shift 2
  expect 1 "$re" limited "$kb" "$@"
  expect 1 "$re" ignored "$kb" "$@"
}
absent() {  # no such files, and no .part anywhere here
  local f
  for f in "$@"; do [ ! -e "$f" ] || fail "$f was left behind"; done
  [ -z "$(find . -name '*.part*')" ] || fail "left: $(find . -name '*.part*')"
}
header() {  # header STEP N: a dump local snapshot header of compute flatjoint/local
  printf "ITEM: TIMESTEP\n%s\nITEM: NUMBER OF ENTRIES\n%s\nITEM: BOX BOUNDS mm mm mm\n0 1\n0 2\n0 3\n" "$1" "$2"
  echo "ITEM: ENTRIES c_fjl[1] c_fjl[2] c_fjl[3] c_fjl[4] c_fjl[5] c_fjl[10] c_fjl[11] c_fjl[12] c_fjl[13] c_fjl[15] c_fjl[17]"
}
big_dump() {  # 3,000 random bonds: outputs of 30-200 kB
  header 0 3000
  awk 'BEGIN { srand(3); for (i = 1; i <= 3000; i++)
    printf "%d %d %.9g %.9g %.9g %d 0 %d %d %.9g 1e-3\n", i, i + 1, rand(), rand(), rand(), int(rand() * 16), int(rand() * 3), int(rand() * 100), 6e6 * rand() }'
}
two_rows() { echo "1 2 0 0 0.01 16 0 2 40 6e6 1e-3"; echo "1 3 0 0 0.012 4 0 1 50 6e6 1e-3"; }
png_whole() { [ "$(tail -c 12 "$1" | od -An -tx1 | tr -d ' \n')" = "0000000049454e44ae426082" ] || fail "$1 is not a whole PNG"; }
rss_below() {  # rss_below MB CMD...: peak resident memory of CMD (GNU time), when available
  local mb=$1; shift
  if [ ! -x /usr/bin/time ]; then echo "note: /usr/bin/time missing, memory not measured"; "$@" > /dev/null 2>&1 || true; return; fi
  /usr/bin/time -f "%M" -o rss.txt "$@" > /dev/null 2>&1 || true
  [ "$(tail -1 rss.txt)" -lt $((mb * 1024)) ] || fail "$* took $(tail -1 rss.txt) kB, more than $mb MB"
}

calibration() {  # calibration BUILD ARGS...: fjcalibrate on a 300-sphere periodic cell (0.6 s per simulation)
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  local b=$1; shift
  [ -e cell.data ] || "$b/fj_pack" cell.data --count 300 --phi 0.63 --periodic xyz --seed 11 > /dev/null
  "$b/fjcalibrate" --work cal --cell cell.data "$@"
}

case $case in
fjpost_full_disk)
  big_dump > bonds.dump
  full_disk "fjpost: o/cracks.vtp: cannot write \(File too large\); nothing of it is left" 20 "$build/fjpost" bonds.dump --out o
  grep -q "written whole before the error: o/failures_over_time.csv" out.txt || fail "the whole files are not listed"
  absent o/cracks.vtp o/bonds.vtp ;;
fjpost_full_disk_png)
  { echo "# tension step gauge_strain stress_Pa"; awk 'BEGIN { for (i = 0; i <= 400; i++) print i, i * 1e-6, (i < 200 ? i : 400 - i) * 5e4 }'; } > t.txt
  full_disk "fjpost: o/stress_strain.png: cannot write \(.*\); nothing of it is left" 16 "$build/fjpost" t.txt --out o
  absent o/stress_strain.png ;;
fj_bonds_full_disk)
  big_dump > bonds.dump
  full_disk "fj_bonds: b.vtp: cannot write \(File too large\); nothing of it is left" 20 "$build/fj_bonds" bonds.dump --vtk b.vtp
  absent b.vtp
  full_disk "fj_bonds: h.csv: cannot write \(File too large\)" 1 "$build/fj_bonds" bonds.dump --histogram h.csv --bins 100
  absent h.csv ;;
fj_bonds_one_file_twice)
  big_dump > bonds.dump
  expect 1 "fj_bonds: --vtk same.out and --histogram ./same.out name one file: give two names" \
    "$build/fj_bonds" bonds.dump --vtk same.out --histogram ./same.out
  absent same.out ;;
fj_plot_full_disk)
  awk 'BEGIN { for (i = 0; i < 2000; i++) print i, sin(i / 50) }' > c.txt
  full_disk "fj_plot: c.png: cannot write \(.*\); nothing of it is left" 8 "$build/fj_plot" c.txt c.png
  absent c.png ;;
fj_pack_full_disk)
  full_disk "fj_pack: p.data: cannot write \(File too large\); nothing of it is left" 20 "$build/fj_pack" p.data --count 400
  absent p.data ;;
fjpost_nan_in_whole_last_row)
  { header 100 2; two_rows; header 200 2; echo "1 2 0 0 0.01 16 0 2 40 6e6 1e-3"; echo "1 3 0 0 0.012 4 0 1 50 nan 1e-3"; } > nan.dump
  expect 1 "fjpost: nan.dump:22: column 10 \(c_fjl\[15\]\): 'nan' is not a finite number \(the last line, but whole" \
    "$build/fjpost" nan.dump --out o
  absent o/bonds.vtp o/cracks.vtp ;;
fjpost_only_snapshot_cut)
  { header 100 2; echo "1 2 0 0 0.01 16 0 2 40 6e6 1e-3"; printf "1 3 0 0"; } > cut.dump
  expect 1 "fjpost: cut.dump: a bond \(local\) dump whose only snapshot is truncated: cut.dump:11: row 2 has no newline: cut short" \
    "$build/fjpost" cut.dump --out o
  absent o/bonds.vtp ;;
fjpost_exit_status_2)
  expect 2 "fjpost: inputs: File does not exist: nofile" "$build/fjpost" nofile --out o
  big_dump > bonds.dump
  expect 2 "fjpost: The following argument was not expected: --bogus" "$build/fjpost" bonds.dump --bogus
  expect 2 "fjpost: --window-lo: nan: allowed \[0, 1\] \(a finite number\)" "$build/fjpost" bonds.dump --window-lo nan
  expect 2 "fjpost: --E: inf: allowed \(0, 1e\+15\] Pa" "$build/fjpost" bonds.dump --E inf
  absent o ;;
long_line)  # 64 MB without a line break: refused at 1 MiB by the shared reader, in little memory
  head -c 67108864 /dev/zero | tr '\0' 7 > long.txt
  for tool in "fjpost long.txt --out o" "fj_bonds long.txt --vtk l.vtp" "fj_plot long.txt l.png"; do
    expect 1 "long.txt:1: line longer than 1048576 bytes \(1 MiB, the longest a line may be\)" $build/$tool
    rss_below 64 $build/$tool
  done
  absent l.vtp l.png ;;
fj_bonds_shared_reader)  # a truncated last snapshot is skipped as in fjpost; a bad step names file:line
  { header 0 2; two_rows; header 10 3; two_rows; } > cut.dump
  expect 0 "fj_bonds: warning: cut.dump:12: last snapshot truncated \(it has 2 entries, its header says 3\); skipped" \
    "$build/fj_bonds" cut.dump --histogram h.csv
  grep -q "fj_bonds: step 0, 2 bonds" out.txt || fail "not the complete snapshot: $(cat out.txt)"
  { printf "ITEM: TIMESTEP\n12x\n"; header 0 2 | tail -n +3; two_rows; } > step.dump
  expect 1 "fj_bonds: step.dump:2: time step: expected one integer" "$build/fj_bonds" step.dump --histogram s.csv
  absent s.csv ;;
fj_plot_constant_column)  # PLplot aborted on an empty range (exit 0, a blank PNG): now a padded range
  printf "1 0\n1 1\n1 2\n" > flat.txt
  expect 0 "fj_plot: 3 points -> flat.png" "$build/fj_plot" flat.txt flat.png
  ! grep -q "PLPLOT" out.txt || fail "PLplot complained: $(cat out.txt)"
  png_whole flat.png
  printf "1 0\n1.0000000000000002 1\n" > tiny.txt   # a span below PLplot's tick resolution (it looped)
  expect 0 "fj_plot: 2 points -> tiny.png" timeout 10 "$build/fj_plot" tiny.txt tiny.png
  png_whole tiny.png ;;
fj_plot_bad_numbers)
  printf "0 0\n1 1\n" > t.txt
  expect 2 "fj_plot: --yscale: nan: allowed \[-1e\+30, 1e\+30\] \(a finite number\)" "$build/fj_plot" t.txt t.png --yscale nan
  printf "0 0\n1 1e300\n" > big.txt
  expect 1 "fj_plot: big.txt:2: a value times --xscale / --yscale is not a finite number" "$build/fj_plot" big.txt t.png --yscale 1e30
  printf "0 0\n1 inf\n" > inf.txt
  expect 1 "fj_plot: inf.txt:2: column 2: 'inf' is not a finite number" "$build/fj_plot" inf.txt t.png
  printf "0 -1.7e308\n1 1.7e308\n" > wide.txt
  expect 1 "fj_plot: t.png: y values span .* too wide to draw" "$build/fj_plot" wide.txt t.png
  printf "0 0 -1\n1 1 0\n" > err.txt   # error bars: a negative half-width, a missing column, a bad legend place
  expect 1 "fj_plot: err.txt:1: the --yerr value times --yscale is not a finite number >= 0" "$build/fj_plot" err.txt t.png --yerr 3
  expect 1 "fj_plot: err.txt:1: fewer than 4 numbers" "$build/fj_plot" err.txt t.png --yerr 4
  expect 2 "fj_plot: --legend: middle not in {top-right,top-left,bottom-right}" "$build/fj_plot" err.txt t.png --legend middle
  expect 2 "fj_plot: --headroom: Value 6 not in range 0.000000 to 5.000000" "$build/fj_plot" err.txt t.png --headroom 6
  absent t.png ;;
fj_bounds_infinite_modulus)
  expect 2 "fj_bounds: E1: inf: allowed \(0, 1e\+15\] Pa \(a finite number\)" "$build/fj_bounds" inf 0.2 1e9 0.2
  expect 2 "fj_bounds: E2: nan: allowed \[0, 1e\+15\] Pa" "$build/fj_bounds" 1e9 0.2 nan 0.2
  expect 2 "fj_bounds: --to: inf: allowed \[0, 1\]" "$build/fj_bounds" 1e9 0.2 1e9 0.2 --to inf ;;
fj_pack_radii)
  expect 2 "fj_pack: --rmax: inf: allowed \[1e-09, 10\] m \(a finite number\)" "$build/fj_pack" p.data --rmax inf
  expect 2 "fj_pack: --rmin: 1e300: allowed \[1e-09, 10\] m" "$build/fj_pack" p.data --rmin 1e300 --rmax 1e300
  expect 2 "fj_pack: --aspect: nan: allowed \(0, 1000\]" "$build/fj_pack" p.data --aspect 1 nan 1
  expect 2 "fj_pack: --density: inf: allowed \(0, 100000\] kg/m\^3" "$build/fj_pack" p.data --density inf
  absent p.data ;;
fjcalibrate_full_disk)  # all answered by the log: only calibration.md is written, on a full disk
  calibration "$build" --E 5e10 > first.txt 2>&1 || fail "first calibration: $(tail -5 first.txt)"
  full_disk "fjcalibrate: .*/cal/calibration.md: cannot write \(File too large\); nothing of it is left" 0 \
    "$build/fjcalibrate" --work cal --cell cell.data --E 5e10
  absent cal/calibration.md ;;
fjcalibrate_log_line_without_values)  # such a line is not resumed from: its simulation runs again
  calibration "$build" --E 5e9 --max-simulations 1 > first.txt 2>&1 || [ $? -eq 3 ] || fail "first run: $(tail -5 first.txt)"
  key=$(grep " | " cal/calibration.log | cut -d'|' -f1)
  sed -i 's/ | E .* end$/ | end/' cal/calibration.log
  expect 3 "fjcalibrate: warning: .*/cal/calibration.log:2: no value of E; this line is not used: its simulation runs again" \
    "$build/fjcalibrate" --work cal --cell cell.data --E 5e9 --max-simulations 1
  grep -q "fjcalibrate: run ${key% }" out.txt || fail "the simulation of the bad line did not run again: $(cat out.txt)"
  grep -q "^fjcalibrate: 0 simulations in the log" out.txt || fail "the bad line was counted: $(cat out.txt)" ;;
stdout_full_disk)  # a table printed to a redirection on a full disk: exit 1, not a silent cut
  for run in limited ignored; do
    st=0
    said=$($run 20 "$build/fj_bounds" 78e9 0.2 340e9 0.24 --steps 2000 2>&1 > table.txt) || st=$?
    [ "$st" -eq 1 ] && [[ $said == *"fj_bounds: standard output: cannot write (File too large)"* ]] ||
      fail "$run fj_bounds: status $st: $said"
  done ;;
docs_in_repository)  # the docs of the post tools derive their formulas in docs/, not in a file users lack
  docs=$(cd "$(dirname "${BASH_SOURCE[0]}")/../docs" && pwd)
  [ -s "$docs/formulas.md" ] || fail "no docs/formulas.md"
  for f in fjpost.md wst.md fj_pack.md fjcalibrate.md formulas.md; do
    ! grep -n "shared/reference\|\.\./shared" "$docs/$f" || fail "docs/$f cites a file outside the repository"
  done
  for f in fjpost.md wst.md; do grep -q "formulas.md" "$docs/$f" || fail "docs/$f does not point to docs/formulas.md"; done ;;
*) fail "unknown case" ;;
esac
echo "PASS: $case"
