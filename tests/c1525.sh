#!/usr/bin/env bash
# examples/thermal_shock/c1525.sh on a stand-in bar (FJ_BAR) whose strength after a quench of dT is
# a closed form: sigma_s (1 - 0.6 / (1 + exp(-(dT - Tc_s) / 3))), Tc_s = 30, 34, 38 K for the three
# packings at 1,000 spheres (and 2 K lower at 2,000), sigma_s = 6.0, 6.3, 5.7 MPa:
#  (1) the C1525 bracket of each size is at most FJ_BRACKET (2 K) wide and holds the exact dT where
#      the MEAN strength has fallen by 30 % (solved here by bisection to 1e-9 K);
#  (2) each packing's crossing is its own to 1.5 K (linear between the dTs run, which the search
#      places about the mean's crossing: 27.2 K for the exact 28 K of a packing 4 K from it);
#  (3) the change per doubling is the midpoints';
#  (4) a rerun runs no bar and writes the same summary; a lost bar is run again, alone;
#  (5) sizes given falling are summarised rising; another t for a size whose bars ran is refused; a
#      bar without a whole result stops the search (no mean of the others, no bracket);
#  (6) the search on a broad curve: interpolation, bisection and guesses above and below all hold the
#      exact crossing, and every packing crosses (to 8 K of its own: linear between sparse dTs); interpolation in fewer dTs than
#      bisection; a size keeps the search it started with, a size of before FJ_SEARCH is a bisection;
#  (7) refusals before any work: a falling FJ_GRID, FJ_BAR without t, another study in FJ_OUT, FJ_SEARCH,
#      FJ_GUESS.
# usage: c1525.sh WORK_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
work=$1
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cat > bar.sh <<'BAR'
#!/usr/bin/env bash
# COUNT SEED DT T DIR
n=$1 s=$2 dT=$3 dir=$5
echo "$n $s $dT" >> "$(dirname "$0")/calls.txt"
awk -v n="$n" -v s="$s" -v d="$dT" 'BEGIN {
  tc = (s == 7 ? 30 : s == 8 ? 34 : 38) - (n == 2000 ? 2 : 0); s0 = (s == 7 ? 6.0e6 : s == 8 ? 6.3e6 : 5.7e6)
  printf "%.12g 5.5e10 10 %s\n", s0 * (1 - 0.6 / (1 + exp(-(d - tc) / 3))), d == 0 ? "3.9 12.3" : "- -" }' > "$dir/result.txt"
BAR
chmod +x bar.sh
env=(FJ_BAR="$work/bar.sh" FJ_SIZES="1000 2000" FJ_SEEDS="7 8 9" FJ_SIGMA0="1000=5.5e6 2000=5.3e6" FJ_CORES=2 FJ_OUT="$work/out")
env "${env[@]}" bash "$here/../examples/thermal_shock/c1525.sh" > first.txt 2> first.err || { cat first.err; echo "FAIL: the study stopped"; exit 1; }
cat out/c1525.md
for n in 1000 2000; do
  # the exact crossing of the mean: bisection on the closed form
  exact=$(awk -v n="$n" 'function f(d,   s, m, r) { m = 0; r = 0
      for (s = 7; s <= 9; ++s) { tc = (s == 7 ? 30 : s == 8 ? 34 : 38) - (n == 2000 ? 2 : 0); s0 = (s == 7 ? 6.0e6 : s == 8 ? 6.3e6 : 5.7e6)
        m += s0 * (1 - 0.6 / (1 + exp(-(d - tc) / 3))); r += s0 }
      return m / r - 0.7 }
    BEGIN { a = 0; b = 100; while (b - a > 1e-9) { c = (a + b) / 2; if (f(c) < 0) b = c; else a = c }; printf "%.9f", a }')
  read -r lo hi < "out/n$n/bracket.txt"
  awk -v lo="$lo" -v hi="$hi" -v x="$exact" -v n="$n" 'BEGIN { printf "size %s: bracket (%s, %s], exact crossing of the mean %.4f K\n", n, lo, hi, x
    if (!(hi - lo <= 2 + 1e-9 && lo < x && x <= hi)) { print "FAIL: the bracket does not hold the exact crossing or is wider than 2 K"; exit 1 } }'
  row=$(grep "^| $n |" out/c1525.md)
  crossings=$(echo "$row" | awk -F'|' '{ print $7 }')
  echo "$crossings" | tr ',' '\n' | awk -v n="$n" '{ x[NR] = $1 + 0 } END { for (i = 1; i <= 3; ++i) {
      tc = (i == 1 ? 30 : i == 2 ? 34 : 38) - (n == 2000 ? 2 : 0)
      # the packing alone falls by 30 % where 0.6 / (1 + exp(-(d - tc) / 3)) = 0.3: at d = tc
      printf "  packing %d: crossing %.2f K, exact %d K\n", i, x[i], tc
      if ((x[i] - tc) ^ 2 > 2.25) { print "FAIL: a packing crossing is off by more than 1.5 K"; exit 1 } } }'
done
m1=$(awk -F'|' 'NF > 10 && $2 == " 1000 " { print $6 + 0 }' out/c1525.md) m2=$(awk -F'|' 'NF > 10 && $2 == " 2000 " { print $6 + 0 }' out/c1525.md)
grep "^| 1000 | 2000 |" out/c1525.md | awk -F'|' -v a="$m1" -v b="$m2" '{ c = $4 + 0; e = 100 * (b / a - 1)
  printf "change per doubling %s (from the midpoints %s, %s: %.1f %%)\n", $4, a, b, e
  if ((c - e) ^ 2 > 0.01) { print "FAIL: the change per doubling is not that of the midpoints"; exit 1 } }'
[ -n "$(grep '^| 1000 | 2000 |' out/c1525.md)" ] || { echo "FAIL: no change per doubling"; exit 1; }
calls=$(wc -l < calls.txt)
echo "first run: $calls bars"
env "${env[@]}" bash "$here/../examples/thermal_shock/c1525.sh" > second.txt 2>&1
[ "$(wc -l < calls.txt)" -eq "$calls" ] || { echo "FAIL: the rerun ran bars again"; exit 1; }
cmp -s first.txt second.txt || { diff first.txt second.txt; echo "FAIL: the rerun's summary differs"; exit 1; }
victim=$(ls -d out/n2000/s8/dT_* | sed -n 3p)
rm "$victim/result.txt"
env "${env[@]}" bash "$here/../examples/thermal_shock/c1525.sh" > third.txt 2>&1
[ "$(wc -l < calls.txt)" -eq $((calls + 1)) ] && [ "$(tail -n 1 calls.txt)" = "2000 8 ${victim##*dT_}" ] ||
  { tail -3 calls.txt; echo "FAIL: the lost bar ($victim) was not run again alone"; exit 1; }
cmp -s first.txt third.txt || { echo "FAIL: the resumed summary differs"; exit 1; }
echo "a rerun ran no bar; the lost bar ${victim#out/} ran again alone; the same summary"
# sizes given falling: the summary still in rising order (the doubling from 1,000 to 2,000)
env "${env[@]}" FJ_SIZES="2000 1000" bash "$here/../examples/thermal_shock/c1525.sh" > falling.txt 2>&1
grep -q "^| 1000 | 2000 |" out/c1525.md || { cat out/c1525.md; echo "FAIL: sizes given falling: no doubling 1000 -> 2000"; exit 1; }
echo "sizes given falling: the summary in rising order"
# another t for a size whose bars ran: refused, nothing mixed in
set +e; env "${env[@]}" FJ_SIGMA0="1000=5.6e6 2000=5.3e6" bash "$here/../examples/thermal_shock/c1525.sh" > t.txt 2>&1; st=$?; set -e
[ "$st" -eq 1 ] && grep -q "size 1000: its bars were run with t 5.5e6 Pa, now 5.6e6 Pa: give another FJ_OUT" out/n1000.log ||
  { cat t.txt out/n1000.log; echo "FAIL: another t was not refused (status $st)"; exit 1; }
echo "another t for size 1000: refused ($(tail -n 1 out/n1000.log))"
# a bar that gives no whole result: the search stops and names it (no wrong mean, no bracket)
cat > badbar.sh <<'BAR'
#!/usr/bin/env bash
n=$1 s=$2 dT=$3 dir=$5
if [ "$s" = 8 ] && [ "$dT" = 40 ]; then echo "5.5e10 10 - -" > "$dir/result.txt"; exit 0; fi   # no strength
awk -v d="$dT" 'BEGIN { printf "%.12g 5.5e10 10 %s\n", 6e6 * (1 - 0.6 / (1 + exp(-(d - 30) / 3))), d == 0 ? "3.9 12.3" : "- -" }' > "$dir/result.txt"
BAR
chmod +x badbar.sh
set +e; env "${env[@]}" FJ_BAR="$work/badbar.sh" FJ_SIZES=1000 FJ_SIGMA0=1000=5.5e6 FJ_OUT="$work/bad" bash "$here/../examples/thermal_shock/c1525.sh" > bad.txt 2>&1; st=$?; set -e
[ "$st" -eq 1 ] && grep -q "the stand-in bar gave no whole result for n 1000 seed 8 dT 40" bad/n1000.log && [ ! -e bad/n1000/bracket.txt ] &&
  [ ! -e bad/n1000/s8/dT_40/result.txt ] || { cat bad.txt bad/n1000.log; echo "FAIL: a bar without a strength did not stop the search (status $st)"; exit 1; }
echo "a bar without a strength stopped the search: $(grep "no whole result" bad/n1000.log)"
# the search: on a broad closed-form curve (packings crossing at 210, 240, 265 K, logistic width 30 K;
# the grid brackets it in (160, 320]) both FJ_SEARCH methods end with a bracket of at most 2 K about
# the mean's exact crossing; interpolation in fewer dTs (measured: 2 after the grid against bisection's 7)
cat > broad.sh <<'BAR'
#!/usr/bin/env bash
s=$2 dT=$3 dir=$5
awk -v s="$s" -v d="$dT" 'BEGIN { tc = (s == 7 ? 210 : s == 8 ? 240 : 265); s0 = (s == 7 ? 6.5e6 : s == 8 ? 6.6e6 : 6.3e6)
  printf "%.12g 5.5e10 10 %s\n", s0 * (1 - 0.6 / (1 + exp(-(d - tc) / 30))), d == 0 ? "3.9 12.3" : "- -" }' > "$dir/result.txt"
BAR
chmod +x broad.sh
exact=$(awk 'function f(d,   s, m, r) { m = 0; r = 0   # against the mean at dT = 0, as the study
    for (s = 7; s <= 9; ++s) { tc = (s == 7 ? 210 : s == 8 ? 240 : 265); s0 = (s == 7 ? 6.5e6 : s == 8 ? 6.6e6 : 6.3e6)
      m += s0 * (1 - 0.6 / (1 + exp(-(d - tc) / 30))); r += s0 * (1 - 0.6 / (1 + exp(tc / 30))) }
    return m / r - 0.7 }
  BEGIN { a = 0; b = 1000; while (b - a > 1e-9) { c = (a + b) / 2; if (f(c) < 0) b = c; else a = c }; printf "%.9f", a }')
packings_cross() {  # DIR: every packing's own crossing (the summary's, linear between the dTs run) within 8 K of 210, 240, 265 K
  grep "^| 1000 |" "$1/c1525.md" | awk -F'|' '{ print $7 }' | tr ',' '\n' | awk -v d="$1" '{ x[NR] = $1 + 0; w[NR] = $1 }
    END { printf "  %s: packings cross at %s, %s, %s K\n", d, w[1], w[2], w[3]
      for (i = 1; i <= 3; ++i) { tc = (i == 1 ? 210 : i == 2 ? 240 : 265)
        if (NR != 3 || w[i] ~ /none/ || (x[i] - tc) ^ 2 > 64) { print "FAIL: a packing did not cross, or 8 K off its own"; exit 1 } } }'
}
for how in bisect interpolate; do
  env FJ_BAR="$work/broad.sh" FJ_SIZES=1000 FJ_SEEDS="7 8 9" FJ_SIGMA0=1000=5e6 FJ_GRID="20 40 80 160 320" FJ_CORES=2 \
    FJ_SEARCH=$how FJ_OUT="$work/broad_$how" bash "$here/../examples/thermal_shock/c1525.sh" > "broad_$how.txt" 2>&1 ||
    { cat "broad_$how.txt"; echo "FAIL: the $how search stopped"; exit 1; }
  read -r lo hi < "broad_$how/n1000/bracket.txt"
  packings_cross "broad_$how"
  steps=$(grep -c "mean retained" "broad_$how/n1000.log")
  eval "steps_$how=$steps"
  awk -v lo="$lo" -v hi="$hi" -v x="$exact" -v how="$how" -v k="$steps" 'BEGIN {
    printf "%s: bracket (%s, %s] in %d dTs after 0, exact crossing of the mean %.4f K\n", how, lo, hi, k, x
    if (!(hi - lo <= 2 + 1e-9 && lo < x && x <= hi)) { print "FAIL: the bracket does not hold the exact crossing or is wider than 2 K"; exit 1 } }'
done
# from a guess (FJ_GUESS) instead of the grid: one above the crossing walks down, one below walks up
for g in 300 150; do
  env FJ_BAR="$work/broad.sh" FJ_SIZES=1000 FJ_SEEDS="7 8 9" FJ_SIGMA0=1000=5e6 FJ_CORES=2 FJ_GUESS=1000=$g \
    FJ_OUT="$work/broad_guess$g" bash "$here/../examples/thermal_shock/c1525.sh" > "broad_guess$g.txt" 2>&1 ||
    { cat "broad_guess$g.txt"; echo "FAIL: the search from guess $g stopped"; exit 1; }
  read -r lo hi < "broad_guess$g/n1000/bracket.txt"
  packings_cross "broad_guess$g"
  awk -v lo="$lo" -v hi="$hi" -v x="$exact" -v g="$g" -v k="$(grep -c "mean retained" "broad_guess$g/n1000.log")" 'BEGIN {
    printf "guess %s K: bracket (%s, %s] in %d dTs after 0\n", g, lo, hi, k
    if (!(hi - lo <= 2 + 1e-9 && lo < x && x <= hi)) { print "FAIL: the bracket does not hold the exact crossing or is wider than 2 K"; exit 1 } }'
done
[ "$steps_interpolate" -lt "$steps_bisect" ] || { echo "FAIL: interpolation ran $steps_interpolate dTs, bisection $steps_bisect"; exit 1; }
# a size keeps the search it started with: the bisected study rerun with FJ_SEARCH interpolate runs no bar
before=$(find broad_bisect -name result.txt | wc -l)
env FJ_BAR="$work/broad.sh" FJ_SIZES=1000 FJ_SEEDS="7 8 9" FJ_SIGMA0=1000=5e6 FJ_GRID="20 40 80 160 320" FJ_CORES=2 \
  FJ_SEARCH=interpolate FJ_OUT="$work/broad_bisect" bash "$here/../examples/thermal_shock/c1525.sh" > broad_again.txt 2>&1
[ "$(find broad_bisect -name result.txt | wc -l)" -eq "$before" ] && grep -q "its search started as 'bisect': kept" broad_bisect/n1000.log ||
  { cat broad_bisect/n1000.log; echo "FAIL: a bisected size was searched again by interpolation"; exit 1; }
echo "a size searched by bisection keeps it under FJ_SEARCH interpolate: no bar run"
rm broad_bisect/n1000/search.txt   # a size searched before FJ_SEARCH existed
env FJ_BAR="$work/broad.sh" FJ_SIZES=1000 FJ_SEEDS="7 8 9" FJ_SIGMA0=1000=5e6 FJ_GRID="20 40 80 160 320" FJ_CORES=2 \
  FJ_OUT="$work/broad_bisect" bash "$here/../examples/thermal_shock/c1525.sh" > broad_old.txt 2>&1
[ "$(find broad_bisect -name result.txt | wc -l)" -eq "$before" ] && [ "$(cat broad_bisect/n1000/search.txt)" = bisect ] ||
  { cat broad_bisect/n1000.log; echo "FAIL: a size of before FJ_SEARCH was not taken as a bisection"; exit 1; }
echo "a size without search.txt and with bars beyond dT = 0: taken as a bisection, no bar run"
refused() {  # EXPECTED, then env words
  local want=$1; shift
  set +e; env "$@" bash "$here/../examples/thermal_shock/c1525.sh" > r.txt 2>&1; local st=$?; set -e
  [ "$st" -eq 2 ] && grep -qF "$want" r.txt || { cat r.txt; echo "FAIL: not refused with '$want' (status $st)"; exit 1; }
  echo "refused: $(head -n 1 r.txt)"
}
refused "c1525: FJ_GRID '40 20': allowed rising dTs (each once)" "${env[@]}" FJ_GRID="40 20" FJ_OUT="$work/r1"
refused "FJ_BAR: size 2000 needs its t in FJ_SIGMA0" "${env[@]}" FJ_SIGMA0="1000=5e6" FJ_OUT="$work/r2"
refused "holds a study of other settings" "${env[@]}" FJ_DROP=0.5
refused "c1525: FJ_SEARCH 'newton': allowed interpolate or bisect" "${env[@]}" FJ_SEARCH=newton FJ_OUT="$work/r3"
refused "c1525: FJ_GUESS: '1000=-5': allowed SIZE=DT words, DT a number in (0, 2000) K" "${env[@]}" FJ_GUESS=1000=-5 FJ_OUT="$work/r3"
refused "c1525: FJ_GUESS: '4000=200': size 4000 is not in FJ_SIZES (1000 2000)" "${env[@]}" FJ_GUESS=4000=200 FJ_OUT="$work/r3"
refused "c1525: FJ_GUESS: '1000=240' with FJ_SPAN 1e-6: the first dT DT (1 - FJ_SPAN) and the step 2 FJ_SPAN DT must be at least 0.1 K" \
  "${env[@]}" FJ_GUESS=1000=240 FJ_SPAN=1e-6 FJ_OUT="$work/r3"
refused "c1525: FJ_BRACKET 0.005: allowed" "${env[@]}" FJ_BRACKET=0.005 FJ_OUT="$work/r3"

[ ! -e r1 ] && [ ! -e r2 ] && [ ! -e r3 ] || { echo "FAIL: a refused run made its output directory"; exit 1; }
echo PASS
