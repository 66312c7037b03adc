#!/usr/bin/env bash
# Critical temperature difference of the water quench by the ASTM C1525 definition (issue 29): the
# bars of run.sh (16 x 16 x 40 mm, quenched on every face, then pulled in tension) at several
# sphere counts, several packings per count; at each dT the MEAN strength of the packings against
# their mean at dT = 0 (C1525: the critical interval is where the mean strength has fallen by at
# least 30 %). Per size the dTs are searched: dT = 0, then the coarse grid until the mean retained
# fraction falls below 1 - FJ_DROP, then that bracket is narrowed until it is FJ_BRACKET wide (by
# safeguarded linear interpolation of the mean fraction, or by bisection: FJ_SEARCH).
# Reports per size the bracket (dT_lo, dT_hi], its midpoint, each packing's own crossing (linear
# between the dTs run) with their spread and standard error, the change per doubling of the sphere
# count, Hasselman's R and its plate (Biot) estimate from the undamaged bars, the cost, and
# retained.png (mean retained fraction against dT with standard errors, the 70 % line and
# Hasselman's estimate dashed). Runs resume: a finished bar is not run again, and rerunning the same
# command continues the search where it stopped (examples/thermal_shock/README.md "C1525 ladder").
# usage: examples/thermal_shock/c1525.sh        (after scripts/setup.sh)
#   FJ_SIZES     sphere counts of the bar                                   ["1000 2000 4000"]
#   FJ_SEEDS     packing seeds, the same at every size                            ["7 8 9"]
#   FJ_GI        softening elements' G_I [J/m^2] (G_II = 5 G_I); 0: brittle elements    [20]
#   FJ_SIGMA0    SIZE=T words: the local strength t of each size [Pa], e.g. "1000=5.5e6 2000=5.3e6";
#                a size without one is calibrated first for the 6.5 MPa apparent strength
#                (examples/calibration/run.sh mgo on the bar of that size, FJ_GI, in OUT/cal_N)   [""]
#   FJ_GRID      coarse dTs after 0 [K], rising                                      ["20 40 80 160"]
#   FJ_BRACKET   the search stops when dT_hi - dT_lo is at most this, in [0.1, 1000] K        [2]
#   FJ_SEARCH    interpolate: the next dT where the straight line between the bracket's ends
#                crosses 1 - FJ_DROP, kept FJ_BRACKET from either end, bisection after two steps
#                that did not halve the bracket; bisect: the midpoint       [interpolate]
#   FJ_GUESS     SIZE=DT words: an expected dT_c of that size [K] (e.g. the next coarser size's
#                midpoint); its search starts at DT (1 - FJ_SPAN) instead of the grid and walks in
#                steps of 2 FJ_SPAN DT, doubled after each, until the mean crosses 1 - FJ_DROP;
#                DT in (0, 2000) K, DT (1 - FJ_SPAN) and 2 FJ_SPAN DT at least 0.1 K  [""]
#   FJ_SPAN      half the first bracket about a guess, as a fraction of it, in (0, 1)    [0.1]
#   Every packing's own crossing is wanted for the uncertainty: after the bracket, dTs 25 % above
#   the highest one run are added until every packing has fallen below 1 - FJ_DROP (below 2000 K).
#   FJ_DROP      the strength fraction lost at dT_c (C1525: 0.3)                           [0.3]
#   FJ_TENSION_STOP  the tension after the quench stops at this fraction of its peak        [0.8]
#   FJ_CORES     bars at a time (each on one core)                                      [nproc]
#   FJ_OUT       output directory, kept between runs               [examples/thermal_shock/out_c1525]
#   FJ_BAR       (tests) a command run as `FJ_BAR COUNT SEED DT T DIR` that writes DIR/result.txt
#                ("strength_Pa E_ap_Pa wall_s R_K dTc_hasselman_K") instead of run.sh's quench
#   the other FJ_ variables of run.sh (FJ_H, FJ_TQ, FJ_RELAX, FJ_DTQ) pass through to every bar
main() {
set -eEuo pipefail
shopt -s inherit_errexit   # the bars run inside $(...): a failure there stops the search, not a wrong mean
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/checks.sh" c1525   # every input checked before any work: exit 2
[ $# -eq 0 ] || refuse "$# arguments: allowed none (settings are FJ_ variables)"
sizes=${FJ_SIZES:-1000 2000 4000} seeds=${FJ_SEEDS:-7 8 9} gI=${FJ_GI:-20} grid=${FJ_GRID:-20 40 80 160}
bracket=${FJ_BRACKET:-2} drop=${FJ_DROP:-0.3} tstop=${FJ_TENSION_STOP:-0.8} cores=${FJ_CORES:-$(nproc)}
search=${FJ_SEARCH:-interpolate} span=${FJ_SPAN:-0.1}
fake=${FJ_BAR:-}
for n in $sizes; do need_int FJ_SIZES "$n" 100 5000000 spheres; done
for s in $seeds; do need_int FJ_SEEDS "$s" 0 999999999 "packing seed"; done
[ -n "${sizes// /}" ] && [ -n "${seeds// /}" ] || refuse "FJ_SIZES and FJ_SEEDS need one word at least"
for v in "FJ_SIZES $sizes" "FJ_SEEDS $seeds"; do
  set -- $v
  w=$(printf '%s\n' "${@:2}" | sort | uniq -d | head -n 1)
  [ -z "$w" ] || refuse "$1: '$w' given twice (each would run into the same directory)"
done
need_number FJ_GI "$gI" 0 1e7 J/m^2 "[)"
need_numbers FJ_GRID "$grid" 0 2000 K "()"
printf '%s\n' $grid | sort -g -c -u 2> /dev/null ||
  refuse "FJ_GRID '$grid': allowed rising dTs (each once)"
need_number FJ_BRACKET "$bracket" 0.1 1000 K "[]"   # dT names resolve 0.01 K up to 2000 K; interpolation rounds to 0.1
[ "$search" = interpolate ] || [ "$search" = bisect ] || refuse "FJ_SEARCH '$search': allowed interpolate or bisect"
need_number FJ_SPAN "$span" 0 1 "(of the guess)" "()"
# SIZE=VALUE words of a variable (FJ_SIGMA0, FJ_GUESS), VALUE in (0, HI), into an array by size
size_words() {  # VARIABLE NAME HI UNIT ARRAY
  local -n into=$5
  local w wn wt
  for w in ${!1:-}; do
    [[ $w =~ ^([0-9]+)=(.+)$ ]] || refuse "$1: '$w': allowed SIZE=$2 words, $2 a number in (0, $3) $4"
    wn=${BASH_REMATCH[1]} wt=${BASH_REMATCH[2]}
    is_number "$wt" && in_range "$wt" 0 "$3" "()" || refuse "$1: '$w': allowed SIZE=$2 words, $2 a number in (0, $3) $4"
    [[ " $sizes " == *" $wn "* ]] || refuse "$1: '$w': size $wn is not in FJ_SIZES ($sizes)"
    into[$wn]=$wt
  done
}
declare -gA guess tloc
size_words FJ_GUESS DT 2000 K guess
for wn in "${!guess[@]}"; do
  # the walk's first dT and its step resolved at the 0.1 K of the dT names (a smaller one would repeat a dT)
  awk -v g="${guess[$wn]}" -v s="$span" 'BEGIN { exit !(g * (1 - s) >= 0.1 && 2 * s * g >= 0.1) }' ||
    refuse "FJ_GUESS: '$wn=${guess[$wn]}' with FJ_SPAN $span: the first dT DT (1 - FJ_SPAN) and the step 2 FJ_SPAN DT must be at least 0.1 K"
done
need_number FJ_DROP "$drop" 0 1 "(of the strength)" "()"
need_number FJ_TENSION_STOP "$tstop" 0 1
need_int FJ_CORES "$cores" 1 999999 "bars at a time"
size_words FJ_SIGMA0 T 1e13 Pa tloc
if [ -n "$fake" ]; then
  [ -x "$fake" ] || refuse "FJ_BAR '$fake': not an executable file"
  for n in $sizes; do [ -n "${tloc[$n]:-}" ] || refuse "FJ_BAR: size $n needs its t in FJ_SIGMA0 (no calibration with a stand-in bar)"; done
else
  build=$(need_build "${FJ_BUILD:-$here/../../build}" liggghts-fj fj_pack fjpost fj_plot fjcalibrate) || exit 2
  for n in $sizes; do   # every bar's settings as run.sh checks them (FJ_CHECK_ONLY: nothing written)
    FJ_CHECK_ONLY=1 FJ_COUNT=$n FJ_DTS=0 FJ_CASES=inf FJ_GI=$gI FJ_TENSION_STOP=$tstop FJ_SIGMA0=${tloc[$n]:-6e6} \
      FJ_OUT=/nonexistent/c1525_check bash "$here/run.sh" 1 2>&1 | sed "s/^thermal_shock: /c1525: /" >&2 || exit 2
  done
fi
out=$(realpath -m "${FJ_OUT:-$here/out_c1525}")
need_out FJ_OUT "$out"
# the settings every result depends on: a directory of another study is refused, not mixed in
conf="gI $gI drop $drop tension_stop $tstop h ${FJ_H:-1e4} tq ${FJ_TQ:-0.3} relax ${FJ_RELAX:-800} dtq ${FJ_DTQ:-0.5} nu ${FJ_NU:-0.12}"
[ -z "$fake" ] || conf+=" bar $fake"
if [ -e "$out/c1525.conf" ] && [ "$(cat "$out/c1525.conf")" != "$conf" ]; then
  refuse "$out holds a study of other settings ($(cat "$out/c1525.conf")) than these ($conf): give another FJ_OUT"
fi
# FJ_CHECK_ONLY=1: the checks alone (passed on, it would make every bar's driver check and stop)
[ "${FJ_CHECK_ONLY:-0}" = 0 ] || exit 0
mkdir -p "$out"
exec {study_lock}> "$out/.study"   # one study per directory: two would run the same bars
flock -n "$study_lock" || refuse "another c1525.sh is running on $out: wait for it or give another FJ_OUT"
[ -e "$out/c1525.conf" ] || echo "$conf" > "$out/c1525.conf"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
trap '[ "$BASHPID" != "$$" ] || echo "c1525: stopped; finished bars are kept in $out (rerun the same command to resume)" >&2' ERR
local n pids=() failed=0
for n in $sizes; do search_size "$n" > "$out/n$n.log" 2>&1 & pids+=($!); done
for p in "${pids[@]}"; do wait "$p" || failed=$((failed + 1)); done
summarise
[ "$failed" -eq 0 ] || { echo "c1525: $failed size(s) stopped (see $out/nN.log): the summary covers what finished; rerun to resume" >&2; exit 1; }
}

# A core for one bar: the first free slot lock of FJ_CORES, held while the calling subshell lives.
take_core() {
  local i fd
  while :; do
    for ((i = 1; i <= cores; ++i)); do
      exec {fd}> "$out/.core$i"
      if flock -n "$fd"; then return 0; fi
      exec {fd}>&-
    done
    sleep 0.3
  done
}

# t of size N: FJ_SIGMA0's, else the calibration in OUT/cal_N (run once; a rerun reads it)
local_strength() {
  local n=$1
  if [ -n "${tloc[$n]:-}" ]; then echo "${tloc[$n]}"; return; fi
  local dir=$out/cal_$n
  if [ ! -s "$dir/t.txt" ]; then
    ( take_core
      FJ_COUNT=$n FJ_GI=$gI FJ_TENSION_STOP=$tstop FJ_JOBS=1 FJ_OUT=$dir FJ_BUILD=$build bash "$here/../calibration/run.sh" mgo ) >&2
    sed -n 's/^fix fj3 all property\/global flatjointTensileStrength peratomtypepair 1 \([^ ]*\)$/\1/p' "$dir/mgo/calibration.md" > "$dir/t.txt.part"
    grep -qx "all targets reached" "$dir/mgo/calibration.md" && [ -s "$dir/t.txt.part" ] ||
      { echo "c1525: the calibration of size $n did not reach its target ($dir/mgo/calibration.md)" >&2; return 1; }
    mv "$dir/t.txt.part" "$dir/t.txt"
  fi
  cat "$dir/t.txt"
}

# A bar's result line "strength E_ap wall R dTc_H" is whole: five fields, a positive strength, R
# and dTc_H numbers at dT = 0 and "-" elsewhere.
result_ok() {  # FILE DT
  awk -v d="$2" 'NF != 5 || !($1 > 0) || !($3 >= 0) { bad = 1 } d == 0 && !($4 > 0 && $5 > 0) { bad = 1 }
    d != 0 && ($4 != "-" || $5 != "-") { bad = 1 } END { exit bad || NR != 1 }' "$1"
}

# One bar, N SEED DT T -> OUT/nN/sS/dT_DT/result.txt (whole or absent)
bar() {
  local n=$1 s=$2 dT=$3 t=$4 dir=$out/n$1/s$2/dT_$3
  [ -s "$dir/result.txt" ] && return 0
  take_core
  mkdir -p "$dir"
  if [ -n "$fake" ]; then
    rm -rf "$dir/stage" && mkdir "$dir/stage"
    "$fake" "$n" "$s" "$dT" "$t" "$dir/stage" >&2 && result_ok "$dir/stage/result.txt" "$dT" ||
      { echo "c1525: the stand-in bar gave no whole result for n $n seed $s dT $dT" >&2; return 1; }
    mv "$dir/stage/result.txt" "$dir/result.txt" && rm -rf "$dir/stage"
    return
  fi
  rm -rf "$dir/run"
  FJ_COUNT=$n FJ_SEED=$s FJ_DTS=$dT FJ_CASES=inf FJ_SIGMA0=$t FJ_GI=$gI FJ_TENSION_STOP=$tstop FJ_JOBS=1 FJ_PROGRESS=0 \
    FJ_OUT=$dir/run FJ_BUILD=$build bash "$here/run.sh" 1 > "$dir/run.txt" 2>&1 ||
    { tail -5 "$dir/run.txt" >&2; echo "c1525: bar n $n seed $s dT $dT stopped ($dir/run.txt)" >&2; return 1; }
  local hs="- -" w
  [ "$dT" != 0 ] || hs=$(sed -n 's/.*Hasselman R = .* = \([0-9.e+-]*\) K (sigma_t.* dT_c = R (.*) = \([0-9.e+-]*\) K$/\1 \2/p' "$dir/run/hasselman.txt")
  w=$(cat "$dir/run/m_inf_dT_$dT/wall.txt")
  awk -v w="$w" -v hs="${hs:-none}" '{ v[$1] = $2 } END { printf "%s %s %s %s\n", v["strength_Pa"], v["E_ap_Pa"], w, hs }' \
    "$dir/run/m_inf_dT_$dT/fjpost.txt" > "$dir/result.txt.part"
  result_ok "$dir/result.txt.part" "$dT" ||
    { echo "c1525: bar n $n seed $s dT $dT: no whole result in $dir/run ($(cat "$dir/result.txt.part"))" >&2; return 1; }
  mv "$dir/result.txt.part" "$dir/result.txt"
}

# The packings' bars at one dT side by side; prints the mean retained fraction (1 at dT = 0).
mean_ratio() {
  local n=$1 dT=$2 t=$3 s pids=() bad=0
  for s in $seeds; do bar "$n" "$s" "$dT" "$t" & pids+=($!); done
  for p in "${pids[@]}"; do wait "$p" || bad=1; done
  [ "$bad" = 0 ] || return 1
  for s in $seeds; do result_ok "$out/n$n/s$s/dT_$dT/result.txt" "$dT" && result_ok "$out/n$n/s$s/dT_0/result.txt" 0 ||
    { echo "c1525: size $n seed $s: no whole result at dT $dT or 0" >&2; return 1; }; done
  for s in $seeds; do echo "$(cut -d' ' -f1 "$out/n$n/s$s/dT_0/result.txt") $(cut -d' ' -f1 "$out/n$n/s$s/dT_$dT/result.txt")"; done |
    awk -v k="$(echo $seeds | wc -w)" '{ ref += $1; sum += $2 } END { if (NR != k) exit 1; printf "%.9g\n", sum / ref }'
}

# The next dT inside the bracket (LO, HI] of mean fractions RLO >= 1 - drop > RHI: bisection, or
# (FJ_SEARCH interpolate, STALLED 0) where the straight line between the ends crosses 1 - drop, kept
# FJ_BRACKET from either end (a crossing that close closes the bracket in one step); 0.1 K steps.
next_dT() {  # LO RLO HI RHI STALLED METHOD
  awk -v a="$1" -v ra="$2" -v b="$3" -v rb="$4" -v stalled="$5" -v w="$bracket" -v target="$(awk -v d="$drop" 'BEGIN { print 1 - d }')" \
      -v how="$6" 'BEGIN {
    x = (a + b) / 2
    if (how == "interpolate" && !stalled && b - a > 2 * w && ra > rb) {
      x = a + (b - a) * (ra - target) / (ra - rb)
      if (x < a + w) x = a + w
      if (x > b - w) x = b - w
      r = int(x * 10 + 0.5) / 10
      if (r > a && r < b) x = r
    }
    printf "%.6g\n", x }'
}

# The highest dT run for size N if some packing's own fraction (its strength there / at dT = 0) is
# at 1 - drop or above at every dT run; nothing when each has fallen below somewhere.
uncrossed_top() {  # N
  local s d f top=0 miss=0 crossed
  for s in $seeds; do
    crossed=0
    for f in "$out/n$1/s$s"/dT_*/result.txt; do
      [ -s "$f" ] || continue
      d=${f%/result.txt} d=${d##*/dT_}
      awk -v d="$d" -v t="$top" 'BEGIN { exit !(d > t) }' && top=$d
      awk -v a="$(cut -d' ' -f1 "$f")" -v b="$(cut -d' ' -f1 "$out/n$1/s$s/dT_0/result.txt")" -v k="$drop" \
        'BEGIN { exit !(a / b < 1 - k) }' && crossed=1
    done
    [ "$crossed" = 1 ] || miss=1
  done
  [ "$miss" = 0 ] || echo "$top"
}

# The C1525 search of one size: dT = 0, the grid up to the first mean fraction below 1 - drop,
# then the bracket narrowed to FJ_BRACKET (next_dT); writes OUT/nN/bracket.txt "lo hi" (hi "-":
# none in the grid).
search_size() {
  local n=$1 t lo=0 hi=- r g mid rlo=1 rhi= slow=0 width how now
  rm -f "$out/n$n/bracket.txt"   # a search that stops leaves no bracket of an earlier one
  t=$(local_strength "$n")
  echo "c1525: size $n: t $t Pa"
  # the bars of a size were run with one t: another (FJ_SIGMA0 changed) is refused, not mixed in
  mkdir -p "$out/n$n"
  if [ -s "$out/n$n/t.txt" ] && [ "$(cat "$out/n$n/t.txt")" != "$t" ]; then
    echo "c1525: size $n: its bars were run with t $(cat "$out/n$n/t.txt") Pa, now $t Pa: give another FJ_OUT" >&2; return 1
  fi
  [ -s "$out/n$n/t.txt" ] || echo "$t" > "$out/n$n/t.txt"
  # a size keeps the search it started with, "METHOD [guess DT span S]" (a rerun with another
  # FJ_SEARCH or FJ_GUESS would run other dTs); a size searched before FJ_SEARCH existed, with bars
  # beyond dT = 0, was a bisection from the grid
  now=$search
  [ -z "${guess[$n]:-}" ] || now+=" guess ${guess[$n]} span $span"
  if [ ! -s "$out/n$n/search.txt" ]; then
    how=$now
    for d in "$out/n$n"/s*/dT_*; do [ ! -e "$d" ] || [ "${d##*/}" = dT_0 ] || how=bisect; done
    echo "$how" > "$out/n$n/search.txt"
  fi
  how=$(cat "$out/n$n/search.txt")
  [ "$how" = "$now" ] || echo "c1525: size $n: its search started as '$how': kept (FJ_SEARCH, FJ_GUESS apply to sizes not started)"
  mean_ratio "$n" 0 "$t" > /dev/null
  if [[ $how == *" guess "* ]]; then   # from the guess: DT (1 - span), then steps of 2 span DT
    local gs step
    read -r _ _ g _ gs <<< "$how"
    step=$(awk -v g="$g" -v s="$gs" 'BEGIN { print 2 * s * g }')
    g=$(awk -v g="$g" -v s="$gs" 'BEGIN { printf "%.6g", int(g * (1 - s) * 10 + 0.5) / 10 }')
    # the walk: the step doubles after each dT (a guess far off costs a few dTs, not many)
    r=$(mean_ratio "$n" "$g" "$t")
    echo "c1525: size $n: dT $g K: mean retained $r"
    if awk -v r="$r" -v d="$drop" 'BEGIN { exit !(r < 1 - d) }'; then   # below already: walk down to a dT above
      hi=$g rhi=$r
      while g=$(awk -v g="$g" -v s="$step" 'BEGIN { printf "%.6g", int((g - s) * 10 + 0.5) / 10 }') && awk -v g="$g" 'BEGIN { exit !(g > 0) }'; do
        step=$(awk -v s="$step" 'BEGIN { print 2 * s }')
        r=$(mean_ratio "$n" "$g" "$t")
        echo "c1525: size $n: dT $g K: mean retained $r"
        if awk -v r="$r" -v d="$drop" 'BEGIN { exit !(r < 1 - d) }'; then hi=$g rhi=$r; else lo=$g rlo=$r; break; fi
      done
    else   # above: walk up to a dT below (none by 2000 K: no bracket)
      lo=$g rlo=$r
      while g=$(awk -v g="$g" -v s="$step" 'BEGIN { printf "%.6g", int((g + s) * 10 + 0.5) / 10 }') && awk -v g="$g" 'BEGIN { exit !(g < 2000) }'; do
        step=$(awk -v s="$step" 'BEGIN { print 2 * s }')
        r=$(mean_ratio "$n" "$g" "$t")
        echo "c1525: size $n: dT $g K: mean retained $r"
        if awk -v r="$r" -v d="$drop" 'BEGIN { exit !(r < 1 - d) }'; then hi=$g rhi=$r; break; fi
        lo=$g rlo=$r
      done
    fi
  else
    for g in $grid; do
      r=$(mean_ratio "$n" "$g" "$t")
      echo "c1525: size $n: dT $g K: mean retained $r"
      if awk -v r="$r" -v d="$drop" 'BEGIN { exit !(r < 1 - d) }'; then hi=$g rhi=$r; break; fi
      lo=$g rlo=$r
    done
  fi
  while [ "$hi" != - ] && awk -v a="$lo" -v b="$hi" -v w="$bracket" 'BEGIN { exit !(b - a > w * (1 + 1e-9)) }'; do
    width=$(awk -v a="$lo" -v b="$hi" 'BEGIN { print b - a }')
    mid=$(next_dT "$lo" "$rlo" "$hi" "$rhi" "$((slow >= 2))" "${how%% *}")
    [ "$mid" != "$lo" ] && [ "$mid" != "$hi" ] || { echo "c1525: size $n: no dT between $lo and $hi at the names' resolution: stopped there"; break; }
    r=$(mean_ratio "$n" "$mid" "$t")
    echo "c1525: size $n: dT $mid K: mean retained $r"
    if awk -v r="$r" -v d="$drop" 'BEGIN { exit !(r < 1 - d) }'; then hi=$mid rhi=$r; else lo=$mid rlo=$r; fi
    # two steps in a row that did not halve the bracket: the next is a bisection (then again interpolation)
    if awk -v a="$lo" -v b="$hi" -v w="$width" 'BEGIN { exit !(b - a > w / 2) }'; then slow=$((slow >= 2 ? 1 : slow + 1)); else slow=0; fi
  done
  # every packing's own crossing: dTs 25 % above the highest one run until each has fallen below 1 - drop
  local top
  while [ "$hi" != - ] && top=$(uncrossed_top "$n") && [ -n "$top" ]; do
    g=$(awk -v g="$top" 'BEGIN { printf "%.6g", int(1.25 * g * 10 + 0.5) / 10 }')
    awk -v g="$g" 'BEGIN { exit !(g < 2000) }' || break
    r=$(mean_ratio "$n" "$g" "$t")
    echo "c1525: size $n: dT $g K: mean retained $r (a packing had not crossed)"
  done
  echo "$lo $hi" > "$out/n$n/bracket.txt.part" && mv "$out/n$n/bracket.txt.part" "$out/n$n/bracket.txt"
  echo "c1525: size $n: dT_c in ($lo, $hi] K"
}

# The study's tables and plot from the finished bars (sizes still searching are left out).
summarise() {
  local n rows=$out/c1525_rows.txt
  : > "$rows.part"
  for n in $(printf '%s\n' $sizes | sort -n); do   # rising sizes: the doublings in order
    [ -s "$out/n$n/bracket.txt" ] || continue
    for s in $seeds; do
      for f in "$out/n$n/s$s"/dT_*/result.txt; do
        [ -s "$f" ] || continue
        d=${f%/result.txt} d=${d##*/dT_}
        echo "$n $s $d $(cat "$f")"
      done
    done | sort -k1,1n -k3,3g -k2,2n >> "$rows.part"
  done
  mv "$rows.part" "$rows"
  awk -v drop="$drop" -v sizes="$sizes" -v out="$out" -v seeds="$seeds" -f "$here/c1525_summary.awk" "$rows" > "$out/c1525.md.part"
  mv "$out/c1525.md.part" "$out/c1525.md"
  cat "$out/c1525.md"
  [ -n "$fake" ] || plot
}

plot() {  # retained.png: the mean fraction of each size with its standard error; 1 - drop and Hasselman dashed
  local tables=() labels=() dashed=() n
  for n in $(printf '%s\n' $sizes | sort -n); do
    [ -s "$out/n$n/curve.txt" ] || continue
    tables+=("$out/n$n/curve.txt") labels+=(--label "$n spheres")
  done
  [ ${#tables[@]} -gt 0 ] || return 0
  local xmax
  xmax=$(cat "$out"/n*/curve.txt | awk '!/^#/ && $1 > m { m = $1 } END { print m }')
  printf '0 %s\n%s %s\n' "$(awk -v d="$drop" 'BEGIN { print 1 - d }')" "$xmax" "$(awk -v d="$drop" 'BEGIN { print 1 - d }')" > "$out/line70.txt"
  dashed+=(--dashed "$out/line70.txt") labels+=(--label "C1525: mean strength down $(awk -v d="$drop" 'BEGIN { print 100 * d }') %")
  if [ -s "$out/hasselman_line.txt" ]; then dashed+=(--dashed "$out/hasselman_line.txt") labels+=(--label "Hasselman, plate (Biot)"); fi
  local also=()
  for t in "${tables[@]:1}"; do also+=(--also "$t"); done
  "$build/fj_plot" "${tables[0]}" "$out/retained.png.part.png" --x 1 --y 2 --yerr 3 "${also[@]}" "${dashed[@]}" "${labels[@]}" \
    --xlabel "quench temperature difference dT [K]" --ylabel "mean retained strength / undamaged" --legend top-right --headroom 0.5 \
    --title "water quench, softening G_I $gI J/m^2, $(echo $seeds | wc -w) packings" > /dev/null
  mv "$out/retained.png.part.png" "$out/retained.png"
}

main "$@"
