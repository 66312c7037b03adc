#!/usr/bin/env bash
# Resolution ladder of the wedge splitting test (examples/wst/README.md "Resolution ladder"): the
# WST of run.sh at several sphere counts (each size calibrated again: fjcalibrate on a tension
# specimen of the same sphere size, examples/calibration/run.sh with 1.5 x the WST count), several
# packings per size; per size and material the mean and spread of F_H,max, G_f, sigma_NT and B (also
# with the G_f cut-off 0.3 beside the 0.15 used), the change per doubling, the linear extrapolation
# to zero sphere size, the size at which G_f moves less than 5 % per doubling, plots with error bars
# and the cost in core-hours.
# usage: examples/wst/ladder.sh [ranks per simulation]      (after scripts/setup.sh)
#   FJ_SIZES     sphere counts of the WST prism (before the cuts)             ["1665 3330 6660 13320"]
#   FJ_SEEDS     packing seeds, run in rounds: every size with the first seed, then every size
#                with the second, ... (a size whose calibration is still running lets the
#                next rounds of the other sizes start)                               ["7 11 13"]
#   FJ_CASES     materials: inf (MgO-like, uniform t) and / or 3 (MH15-like, Weibull m = 3)  ["inf 3"]
#   FJ_RANKS     SIZE=RANKS words for sizes that run on other ranks than the argument, e.g.
#                "13320=2" (calibration and WST of that size)                             [""]
#   FJ_CORES     cores the ladder keeps busy at once (the sum of the running ranks)   [nproc]
#   FJ_RATE      load-line opening rate [m/s]                                            [0.005]
#   FJ_PROGRESS  seconds between the ladder's progress lines (0: none)                       [60]
#   FJ_CHECKPOINT  passed to run.sh and to the calibrations: steps between checkpoints of each WST
#                and calibration bar, so a stopped ladder continues the simulation it stopped in from
#                its last checkpoint (docs/wst.md, docs/fjcalibrate.md)                     [0: none]
#   FJ_MH15_STRENGTH  MH15-like target apparent strength [Pa]                          [6.5e6]
#   FJ_START     SIZE=T/SIGMA0 words: where the calibrations of a size start [Pa] (a start within
#                the 2 % tolerance is accepted as it is, saving a simulation); other sizes start
#                from 13.5e6/19e6, near what the ladder found (examples/wst/ladder_results);
#                FJ_START="" for none
#                                          ["1665=14.0e6/19.8e6 13320=13.2e6/18.7e6"]
#   FJ_GI        > 0: the ladder on softening elements of this mode I fracture energy [J/m^2]
#                (G_II = 5 G_I), the same at every size: a material property written in the
#                opening (docs/cohesion_flatjoint.md); each size's local strength calibrated again
#                with them (examples/calibration/run.sh FJ_GI)                          [0: brittle]
#   FJ_MAXOPEN   the WST's opening limit [m] (examples/wst/run.sh)                     [1e-4]
#   FJ_TENSION_STOP  the calibrations' tension tests stop at this fraction of the peak    [0.3]
#   FJ_BUILD     build directory                                                        [build]
#   FJ_OUT       output directory, kept between runs: rerunning the same command resumes (a
#                finished calibration or WST is not run again)               [examples/wst/ladder_out]
# On a cluster, inside one allocation (mpirun takes its hosts from it), e.g. 64 cores:
#   FJ_CORES=64 FJ_SIZES="3330 6660 13320 26640 53280" FJ_SEEDS="7 11 13 17 19" \
#     FJ_RANKS="26640=8 53280=16" bash examples/wst/ladder.sh 2
main() {
set -eEuo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/checks.sh" ladder   # every input checked before any work: exit 2
bad() { refuse "$@"; }
[ $# -le 1 ] || bad "$# arguments: allowed at most one (ranks per simulation)"
build=$(need_build "${FJ_BUILD:-$here/../../build}" liggghts-fj fjpost fjcalibrate fj_pack fj_plot) || exit 2
np=${1:-1} sizes=${FJ_SIZES:-1665 3330 6660 13320} seeds=${FJ_SEEDS:-7 11 13} cases=${FJ_CASES:-inf 3}
cores=${FJ_CORES:-$(nproc)} rate=${FJ_RATE:-0.005} every=${FJ_PROGRESS:-60}
out=$(realpath -m "${FJ_OUT:-$here/ladder_out}")
need_out FJ_OUT "$out"
need_int FJ_CHECKPOINT "${FJ_CHECKPOINT:-0}" 0 1000000000 "steps between checkpoints (0: none)"
[[ $np =~ ^[1-9][0-9]*$ ]] || bad "ranks per simulation '$np': allowed an integer >= 1"
[[ $cores =~ ^[1-9][0-9]*$ ]] || bad "FJ_CORES '$cores': allowed an integer >= 1"
[[ $every =~ ^[0-9]+$ ]] || bad "FJ_PROGRESS '$every': allowed an integer >= 0 (seconds)"
for n in $sizes; do [[ $n =~ ^[1-9][0-9]*$ ]] && [ "$n" -ge 500 ] || bad "FJ_SIZES: '$n': allowed integers >= 500"; done
for s in $seeds; do [[ $s =~ ^(0|[1-9][0-9]{0,8})$ ]] || bad "FJ_SEEDS: '$s': allowed integers in 0..999999999 without leading zeros"; done
for m in $cases; do [ "$m" = inf ] || [ "$m" = 3 ] || bad "FJ_CASES: '$m': allowed inf and 3 (the calibrated materials)"; done
[ -n "$sizes" ] && [ -n "$seeds" ] && [ -n "$cases" ] || bad "FJ_SIZES, FJ_SEEDS and FJ_CASES need one word at least"
for v in "FJ_SIZES $sizes" "FJ_SEEDS $seeds" "FJ_CASES $cases"; do
  set -- $v
  w=$(printf '%s\n' "${@:2}" | sort | uniq -d | head -n 1)
  [ -z "$w" ] || bad "$1: '$w' given twice (each would run into the same directory)"
done
declare -gA ranks
for n in $sizes; do ranks[$n]=$np; done
for w in ${FJ_RANKS:-}; do
  [[ $w =~ ^([0-9]+)=([1-9][0-9]*)$ ]] || bad "FJ_RANKS: '$w': allowed SIZE=RANKS words"
  [ -n "${ranks[${BASH_REMATCH[1]}]:-}" ] || bad "FJ_RANKS: '$w': size ${BASH_REMATCH[1]} is not in FJ_SIZES ($sizes)"
  ranks[${BASH_REMATCH[1]}]=${BASH_REMATCH[2]}
done
declare -gA cal_start
for n in $sizes; do cal_start[$n]=13.5e6/19e6; done
for w in ${FJ_START-1665=14.0e6/19.8e6 13320=13.2e6/18.7e6}; do
  start_words="allowed SIZE=T/SIGMA0 words, T and SIGMA0 numbers in (0, 1e12) Pa (e.g. 3330=13.5e6/19e6)"
  [[ $w =~ ^([0-9]+)=([^/]+)/([^/]+)$ ]] || bad "FJ_START: '$w': $start_words"
  n=${BASH_REMATCH[1]} t=${BASH_REMATCH[2]} s0=${BASH_REMATCH[3]}
  is_number "$t" && in_range "$t" 0 1e12 "()" && is_number "$s0" && in_range "$s0" 0 1e12 "()" || bad "FJ_START: '$w': $start_words"
  [ -z "${cal_start[$n]:-}" ] || cal_start[$n]=$t/$s0   # sizes not run: ignored
done
for n in $sizes; do [ "${ranks[$n]}" -le "$cores" ] || bad "size $n on ${ranks[$n]} ranks: more than FJ_CORES $cores"; done
need_number FJ_RATE "$rate" 0 1 m/s "(]"
mh15=${FJ_MH15_STRENGTH:-6.5e6}
need_number FJ_MH15_STRENGTH "$mh15" 0 1e12 Pa
gI=${FJ_GI:-0} maxopen=${FJ_MAXOPEN:-1e-4} tstop=${FJ_TENSION_STOP:-0.3}
need_number FJ_GI "$gI" 0 1e7 J/m^2 "[)"
need_number FJ_MAXOPEN "$maxopen" 0 0.01 m "(]"
need_number FJ_TENSION_STOP "$tstop" 0 1
# the settings every result depends on: a directory of another ladder is refused, not mixed in
conf="rate $rate mh15_strength $mh15 mgo_strength 6.5e6 box 24x24x12mm"
[ "$gI" = 0 ] || conf+=" gI $gI gII $(awk -v g="$gI" 'BEGIN { print 5 * g }')"
[ "$maxopen" = 1e-4 ] || conf+=" maxopen $maxopen"
[ "$tstop" = 0.3 ] || conf+=" tension_stop $tstop"
if [ -e "$out/ladder.conf" ] && [ "$(cat "$out/ladder.conf")" != "$conf" ]; then
  bad "$out holds a ladder of other settings ($(cat "$out/ladder.conf")) than these ($conf): give another FJ_OUT"
fi
# FJ_CHECK_ONLY=1: the checks alone (passed on, it would make every task's driver check and stop,
# and the ladder take their empty results for finished ones)
[ "${FJ_CHECK_ONLY:-0}" = 0 ] || exit 0
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 FJ_MH15_STRENGTH=$mh15
mkdir -p "$out/logs"
[ -e "$out/ladder.conf" ] || echo "$conf" > "$out/ladder.conf"
trap 'echo "ladder: stopped; finished simulations are kept in $out (rerun the same command to resume)" >&2' ERR
plan_tasks
local failed=0
run_tasks || failed=$?
summarise
[ "$failed" -eq 0 ] || { echo "ladder: $failed task(s) failed or were skipped: the summary covers the others (rerun to retry)" >&2; exit 1; }
}

# The prism is 24 x 24 x 12 mm (make_wst_specimen.sh); the tension specimen 16 x 16 x 40 mm at the
# same solid fraction 0.63 (examples/common/make_specimen.sh: 5,000 spheres at the radii of 3,330 here).
tension_count() { awk -v n="$1" 'BEGIN { a = 0.5; b = 0.83; v = 4 / 3 * 3.14159265358979 * (b^4 - a^4) / (4 * (b - a)) / 0.63
  printf "%d\n", 5000 * n * v / 6912 + 0.5 }'; }
weibull_seed() { case $1 in 7) echo 15485863 ;; 11) echo 2718281 ;; 13) echo 3141593 ;; *) echo $(( $1 * 7919 + 1 )) ;; esac; }
material() { [ "$1" = inf ] && echo mgo || echo mh15; }

# tasks: name, cores, the task it waits for, command (a function and its words)
t_name=() t_cores=() t_dep=() t_cmd=()
add_task() { t_name+=("$1") t_cores+=("$2") t_dep+=("$3"); shift 3; t_cmd+=("$*"); }
plan_tasks() {
  local n s m mats
  for n in $(printf '%s\n' $sizes | sort -rn); do
    mats=$(for m in $cases; do material "$m"; done | tr '\n' ' ')
    add_task "cal_$n" "${ranks[$n]}" - calibrate "$n" $mats
  done
  for s in $seeds; do   # rounds: every size with one packing, largest first, the slower m = 3 first
    for n in $(printf '%s\n' $sizes | sort -rn); do
      for m in $(printf '%s\n' $cases | sort); do add_task "wst_${n}_s${s}_m$m" "${ranks[$n]}" "cal_$n" wst "$n" "$s" "$m"; done
    done
  done
}

is_done() {  # task name: its result is there
  case $1 in
    cal_*) local m; for m in $cases; do awk -v m="$m" '$1 == m { f = 1 } END { exit !f }' "$out/$1/materials.txt" 2> /dev/null || return 1; done ;;
    wst_*) local r=${1#wst_} n s m; n=${r%%_*} r=${r#*_s} s=${r%%_m*} m=${r#*_m}
           [ -s "$out/wst_$n/seed_${s}_m$m/m_$m/fjpost_cut03.txt" ] ;;
  esac
}

calibrate() {  # N MATERIAL...: calibrations on the tension specimen of N's sphere size -> cal_N/materials.txt
  local n=$1 c; shift
  FJ_COUNT=$(tension_count "$n") FJ_OUT="$out/cal_$n" FJ_NP=${ranks[$n]} FJ_JOBS=1 FJ_BUILD=$build FJ_GI=$gI FJ_TENSION_STOP=$tstop \
    FJ_MGO_START=${cal_start[$n]%/*} FJ_MH15_START=${cal_start[$n]#*/} bash "$here/../calibration/run.sh" "$@"
  echo "${ranks[$n]}" > "$out/cal_$n/ranks.txt"   # for the cost in core-hours
  for c in "$@"; do bash "$here/ladder_material.sh" "$out/cal_$n/$c" || return 1; done > "$out/cal_$n/materials.txt.part"
  mv "$out/cal_$n/materials.txt.part" "$out/cal_$n/materials.txt"
}

wst() {  # N SEED M: run.sh on the calibrated material of size N -> wst_N/seed_S_mM/
  local n=$1 s=$2 m=$3 s0 e ft dir
  read -r _ s0 e ft < <(awk -v m="$m" '$1 == m' "$out/cal_$n/materials.txt")
  dir=$out/wst_$n/seed_${s}_m$m
  # run.sh writes its directory whole at the end: a stop before the lines below reruns fjpost only
  [ -s "$dir/m_$m/fjpost.txt" ] && [ -s "$dir/m_$m/wall.txt" ] ||
  FJ_COUNT=$n FJ_SEED=$s FJ_WSEED=$(weibull_seed "$s") FJ_CASES=$m FJ_SIGMA0=$s0 FJ_E=$e FJ_FT=$ft FJ_RATE=$rate \
    FJ_JOBS=1 FJ_BUILD=$build FJ_OUT=$dir FJ_PROGRESS=$every FJ_GI=$gI FJ_MAXOPEN=$maxopen bash "$here/run.sh" "${ranks[$n]}"
  # the G_f cut-off 0.3 F_H,max beside the 0.15 of the run (fjpost --cutoff; docs/fjpost.md)
  local law=()
  [ "$m" = inf ] || law=(--weibull-m "$m" --weibull-sigma0 "$s0")
  "$build/fjpost" "$dir/m_$m/wst.dump" --out "$dir/m_$m/fjpost_cut03" --cutoff 0.3 "${law[@]}" > "$dir/m_$m/fjpost_cut03.txt.part"
  echo "${ranks[$n]} $(cat "$dir/m_$m/wall.txt") $s0 $e $ft" > "$dir/m_$m/ladder.txt"
  mv "$dir/m_$m/fjpost_cut03.txt.part" "$dir/m_$m/fjpost_cut03.txt"
}

run_tasks() {  # in order: a task starts when the one it waits for is done and its cores are free
  local n=${#t_name[@]} state=() pid=() used=0 k start=$SECONDS last=$SECONDS todo=0 busy dep alive
  set -m   # each task in its own process group: stopping the ladder stops its simulations too
  for ((k = 0; k < n; ++k)); do
    if is_done "${t_name[k]}"; then state[k]=done; else state[k]=pending; todo=$((todo + 1)); fi
  done
  echo "ladder: $n tasks, $todo to run (sizes $sizes; seeds $seeds; cases $cases; $cores cores; results in $out)"
  trap 'for p in "${pid[@]}"; do [ -n "$p" ] && kill -- -"$p" 2> /dev/null; done; wait' EXIT
  trap 'exit 130' INT TERM HUP
  while :; do
    busy=0 alive=" $(jobs -pr | tr '\n' ' ') "   # this shell's running children (not kill -0: a finished task's pid may be reused)
    for ((k = 0; k < n; ++k)); do   # collect finished tasks
      [ "${state[k]}" = running ] || continue
      if [[ $alive == *" ${pid[k]} "* ]]; then busy=1; continue; fi
      if wait "${pid[k]}"; then state[k]=done; echo "ladder: done ${t_name[k]} ($(( SECONDS - start )) s into the run)"
      else state[k]=failed; echo "ladder: ${t_name[k]} FAILED: see $out/logs/${t_name[k]}.txt" >&2; fi
      pid[k]="" used=$((used - t_cores[k]))
    done
    for ((k = 0; k < n; ++k)); do   # start what may start, in order (no task passes one that waits for cores)
      [ "${state[k]}" = pending ] || continue
      if is_done "${t_name[k]}"; then state[k]=done; continue; fi   # done meanwhile by another ladder on OUT
      dep=done
      [ "${t_dep[k]}" = - ] || dep=${state[$(dep_index "${t_dep[k]}")]}
      case $dep in
        done) ;;
        failed|skipped) state[k]=skipped; echo "ladder: ${t_name[k]} skipped: ${t_dep[k]} failed" >&2; continue ;;
        *) continue ;;
      esac
      [ $((used + t_cores[k])) -le "$cores" ] || break
      ( trap - ERR; ${t_cmd[k]} ) > "$out/logs/${t_name[k]}.txt" 2>&1 & pid[k]=$!
      state[k]=running used=$((used + t_cores[k])) busy=1
      echo "ladder: start ${t_name[k]} on ${t_cores[k]} rank(s)"
    done
    [ "$busy" -eq 1 ] || break
    if [ "$every" -gt 0 ] && [ $((SECONDS - last)) -ge "$every" ]; then
      last=$SECONDS
      for ((k = 0; k < n; ++k)); do
        [ "${state[k]}" = running ] && echo "ladder: ${t_name[k]}: $(grep -a "progress\|% of" "$out/logs/${t_name[k]}.txt" | tail -n 1 | cut -c1-150)"
      done
    fi
    sleep 1
  done
  trap - EXIT INT TERM HUP
  set +m
  local failed=0
  for ((k = 0; k < n; ++k)); do [ "${state[k]}" = done ] || failed=$((failed + 1)); done
  return $(( failed > 255 ? 255 : failed ))
}
dep_index() { local k; for ((k = 0; k < ${#t_name[@]}; ++k)); do [ "${t_name[k]}" = "$1" ] && { echo "$k"; return; }; done; echo "ladder: no task $1" >&2; exit 3; }

summarise() { bash "$here/ladder_summary.sh" "$out" "$build" || echo "ladder: the summary failed (above); the runs are kept in $out" >&2; }

main "$@"; exit $?
