#!/usr/bin/env bash
# Wedge splitting test of an MgO-like bonded random packing (seed section 5, Fig. 15-16) on the
# calibrated materials of examples/calibration (the 5,000-sphere tension specimen: the same spheres,
# sphere size, gap and bonds): MgO-like, a uniform local tensile strength (m = inf) of 11.852 MPa
# (apparent 6.47 MPa), and MH15-like, Weibull m = 3 with sigma_0 16.922 MPa (apparent
# 6.44 MPa), side by side on the free cores. Runs fjpost on each case and prints the table
# F_H,max, G_f, sigma_NT, l_ch, B, crack spread, quasi-static indicators and run time; writes the
# F_H-opening plot of both cases (fh_opening.png) and, per case, fjpost's fh_opening.png and cracks.vtp.
# usage: examples/wst/run.sh [ranks per case]      (after scripts/setup.sh)
#   FJ_COUNT   spheres in the 24 x 24 x 12 mm prism before the groove and notch are cut  [3330]
#   FJ_BOX     "W H T": another prism [mm] (the groove, notch and ligament scale with it; the
#              size-effect study, size_effect.sh)                                     ["24 24 12"]
#   FJ_RATE    load-line opening rate [m/s]                                           [0.005]
#   FJ_CASES   Weibull moduli to run                                                  ["inf 3"]
#   FJ_SIGMA0  Weibull scale sigma_0 (m = inf: the uniform strength) [Pa]: one number for every
#              case, or CASE=VALUE words for some cases, the others keeping their default
#              (e.g. FJ_SIGMA0=6e6: the figures before the calibration; FJ_SIGMA0="inf=6e6")
#                                                    ["inf=11.852e6 3=16.922e6"]
#   FJ_E       Young's modulus for l_ch and B [Pa] (E_ap of the calibrated tension specimen), the
#              same forms                            ["inf=57.04e9 3=56.05e9"]
#   FJ_FT      apparent tensile strength f_t of the tension specimen [Pa] for Hillerborg's
#              l_ch,t = E G_f / f_t^2 (a column beside fjpost's l_ch = E G_f / sigma_NT^2), the
#              same forms                            ["inf=6.472e6 3=6.437e6"]
#   FJ_GI      > 0: softening elements of this mode I fracture energy [J/m^2] (docs/cohesion_flatjoint.md,
#              Softening)                                                             [0: brittle]
#   FJ_GII     their mode II fracture energy [J/m^2]                                   [5 FJ_GI]
#   FJ_SHAPE   their law: 1 linear, 2 exponential                                     [1]
#   FJ_MAXOPEN the opening at which a WST stops if F_H has not fallen to 0.15 of its peak (G_f then
#              a lower bound, fjpost says so) [m]                                      [1e-4]
#   FJ_SEED    packing seed                                                           [7]
#   FJ_WSEED   Weibull seed                                                           [15485863]
#   FJ_CHECKPOINT  steps between checkpoints of each case (in.wst -var checkpoint; 0: none). With
#              checkpoints the run is resumable: it works in OUT.resume, and the same command run
#              again after a stop continues every unfinished case from its last checkpoint, the
#              same bits as a run that never stopped (docs/wst.md "Checkpoints")            [0]
#   FJ_JOBS    cases run at the same time                 [cores / ranks per case, at least 1]
#   FJ_BUILD   build directory                                                        [build]
#   FJ_OUT     output directory (replaced whole at the end of the run)                [examples/wst/out]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/checks.sh" wst   # every input checked before any work: exit 2
[ $# -le 1 ] || refuse "$# arguments: allowed at most one (ranks per case)"
np=${1:-1}
need_ranks "$np"
build=$(need_build "${FJ_BUILD:-$here/../../build}" liggghts-fj fj_pack fjpost fj_plot) || exit 2
box=${FJ_BOX:-24 24 12} count=${FJ_COUNT:-3330} rate=${FJ_RATE:-0.005} cases=${FJ_CASES:-inf 3} seed=${FJ_SEED:-7}
wseed=${FJ_WSEED:-15485863}
gI=${FJ_GI:-0} shape=${FJ_SHAPE:-1} maxopen=${FJ_MAXOPEN:-1e-4}
# the calibrated materials (examples/calibration/README.md): sigma_0, E_ap and apparent strength of
# the 5,000-sphere tension specimen per case; FJ_SIGMA0, FJ_E, FJ_FT override them
sigma0_def="inf=11.852e6 3=16.922e6" e_def="inf=57.04e9 3=56.05e9" ft_def="inf=6.472e6 3=6.437e6"
jobs=${FJ_JOBS:-$(( $(nproc) / np > 0 ? $(nproc) / np : 1 ))}
out=${FJ_OUT:-$here/out} name=wst
per_case() {  # NAME SPEC DEFAULTS M: the value for case M from SPEC (one number: every case; CASE=VALUE words), else DEFAULTS
  local w
  if [ -n "$2" ] && [[ $2 != *=* ]]; then echo "$2"; return; fi
  for w in $2 $3; do [ "${w%%=*}" = "$4" ] && { echo "${w#*=}"; return; }; done
  refuse "$1: no value for m = $4 (calibrated: inf and 3): give $1=\"$4=VALUE\" or one number for every case"
}
need_jobs FJ_JOBS "$jobs"
need_int FJ_COUNT "$count" 200 5000000 "spheres in the prism"
need_numbers FJ_BOX "$box" 0 1000 mm "(]"
[ "$(echo $box | wc -w)" -eq 3 ] || refuse "FJ_BOX '$box': allowed three numbers W H T [mm]"
need_int FJ_SEED "$seed" 0
need_moduli FJ_CASES "$cases"
need_number FJ_RATE "$rate" 0 1 m/s "(]"
declare -A s0 emod ft
for m in $cases; do
  s0[$m]=$(per_case FJ_SIGMA0 "${FJ_SIGMA0:-}" "$sigma0_def" "$m") || exit 2
  emod[$m]=$(per_case FJ_E "${FJ_E:-}" "$e_def" "$m") || exit 2
  ft[$m]=$(per_case FJ_FT "${FJ_FT:-}" "$ft_def" "$m") || exit 2
  for v in "FJ_SIGMA0 ${s0[$m]}" "FJ_E ${emod[$m]}" "FJ_FT ${ft[$m]}"; do
    is_number "${v#* }" && in_range "${v#* }" 0 1e13 "()" || refuse "${v% *} ${v#* } (m = $m): allowed (0, 1e13) Pa"
  done
done
need_int FJ_WSEED "$wseed" 1
need_number FJ_GI "$gI" 0 1e6 J/m^2 "[]"
gII=${FJ_GII:-$(awk -v g="$gI" 'BEGIN { print 5 * g }')}
is_number "$gII" && awk -v x="$gII" -v g="$gI" 'BEGIN { exit !(g > 0 ? x > 0 && x <= 1e7 : x == 0) }' ||
  refuse "FJ_GII $gII: allowed (0, 1e7] J/m^2 with FJ_GI > 0, else 0"
need_word FJ_SHAPE "$shape" 1 2
need_number FJ_MAXOPEN "$maxopen" 0 0.01 m "(]"
need_progress
need_out FJ_OUT "$out"
ckpt=${FJ_CHECKPOINT:-0}
need_int FJ_CHECKPOINT "$ckpt" 0 1000000000 "steps between checkpoints (0: none)"
[ "${FJ_CHECK_ONLY:-0}" = 0 ] || exit 0   # FJ_CHECK_ONLY=1: the checks alone (ladders check every entry first)
# with checkpoints: one work directory per output, OUT.resume, holding the settings it was started
# with; another run of the same settings continues it, one of other settings is refused
resume_work=
if [ "$ckpt" -gt 0 ]; then
  resume_work=$(realpath -m "${out%/}").resume
  # (the ranks and the build too: the springs and the rigid pieces sum over atoms, so another rank
  # count or another binary would continue with other bits; f_t only enters the printed l_ch,t)
  settings="box $box count $count seed $seed wseed $wseed rate $rate gI $gI gII $gII shape $shape maxopen $maxopen checkpoint $ckpt ranks $np"
  for m in $cases; do settings+=" | m $m sigma0 ${s0[$m]} E ${emod[$m]}"; done
  settings+=" | deck $(cat "$here/in.wst" "$here/../common/materials_mgo.in" | sha256sum | cut -c1-16)"
  settings+=" build $(sha256sum < "$build/liggghts-fj" | cut -c1-16)"
  if [ -e "$resume_work/settings.txt" ] && [ "$(cat "$resume_work/settings.txt")" != "$settings" ]; then
    refuse "FJ_CHECKPOINT: $resume_work holds a run of other settings ($(cat "$resume_work/settings.txt")) than these ($settings): remove it or give another FJ_OUT"
  fi
fi
source "$here/../common/workdir.sh"   # work directory (results replace $out at the end), Open MPI settings
if [ -n "$resume_work" ]; then
  exec {lock}> .lock
  flock -n "$lock" || refuse "FJ_CHECKPOINT: another run.sh is running in $work: wait for it"
  [ -e settings.txt ] || echo "$settings" > settings.txt
fi
if [ -s gap.txt ] && [ -s specimen.data ]; then   # a resumed run: the specimen it was started on
  gap=$(cat gap.txt)
else
  read -r _ _ gap < <(bash "$here/make_wst_specimen.sh" "$build" "$count" "$seed" specimen.data $box 2> pack.txt)
  [ -z "$resume_work" ] || echo "$gap" > gap.txt
fi
source "$here/../common/progress.sh" # progress lines on stderr while a case runs (FJ_PROGRESS seconds)
one_case() {  # m: runs in m_$m, leaves summary.txt, wall.txt
  mkdir -p "m_$1" && cd "m_$1"
  if [ -s wall.txt ]; then   # finished in an earlier run of this resumable work directory
    rm -f wst_*.restart wst_*.state checkpoint.in checkpoint_new.in; return 0
  fi
  local start end k=1 resume=0 screen=screen.wst log=log.wst ck
  while [ -e "$screen" ]; do k=$((k + 1)) screen=screen.wst.$k log=log.wst.$k; done   # segment k of a resumed run
  if [ -s checkpoint.in ]; then
    ck=$(awk '$1 == "variable" && $2 == "ck" && $3 == "equal" { print $4 }' checkpoint.in)
    [ -n "$ck" ] && [ -s "wst_$ck.restart" ] && [ -s "wst_$ck.state" ] || {
      echo "wst: $work/m_$1/checkpoint.in names a checkpoint (step '${ck:-?}') whose wst_STEP.restart or .state is missing: remove checkpoint.in to start this case again, or $work to start the run again" >&2
      return 1; }
    resume=1
  fi
  # segments.txt: "start K T" and "end K T"; a segment that was stopped ended at the last write
  # into this directory (the series gets a row every `every` steps)
  [ "$k" -eq 1 ] || grep -q "^end $((k - 1)) " segments.txt ||
    echo "end $((k - 1)) $(find . -maxdepth 1 -type f ! -name segments.txt -printf '%T@\n' | sort -g | tail -n 1)" >> segments.txt
  start=$(date +%s.%N)
  echo "start $k $start" >> segments.txt
  # the opening grows linearly to at most maxopen; the run stops after the peak
  progress_start "wst m = $1" "wst_series*.txt" opening "$maxopen" fh 1 N "it stops after the peak, at 0.15 of it" 0.15
  mpirun -np "$np" "$build/liggghts-fj" -log "$log" -echo none -var data ../specimen.data -var m "$1" -var seed "$wseed" \
    -var gap "$gap" -var rate "$rate" -var sigma0 "${s0[$1]}" -var E "${emod[$1]}" -var gI "$gI" -var gII "$gII" \
    -var maxopen "$maxopen" -var shape "$shape" -var checkpoint "$ckpt" -var resume "$resume" -var common "$here/../common" \
    -in "$here/in.wst" > "$screen" 2>&1 || {
    tail -n 15 "$screen" >&2; echo "wst: LIGGGHTS stopped (m = $1); see $work/m_$1/$log" >&2; return 1; }
  end=$(date +%s.%N)
  progress_stop
  # a signal ends LIGGGHTS with status 0 (after writing restart_forced_*): the test must have ended
  grep -aqx "WST: done" "$screen" ||
    { tail -n 5 "$screen" >&2; echo "wst: LIGGGHTS ended before the test did (m = $1); see $work/m_$1/$screen" >&2; return 1; }
  rm -f restart_forced_liggghts_*.data
  if [ "$ckpt" -gt 0 ]; then
    bash "$here/join_series.sh" . || { echo "wst: joining the series of m = $1 failed ($work/m_$1): rerun to try again" >&2; return 1; }
  fi
  # the summary from the last segment that started the test (SPECIMEN:) on: a segment that stopped
  # before its first checkpoint was run again from the start
  local first=1 f
  for ((i = 1; i <= k; i++)); do f=screen.wst; [ "$i" = 1 ] || f=screen.wst.$i; ! grep -aq "^SPECIMEN:" "$f" || first=$i; done
  for ((i = first; i <= k; i++)); do f=screen.wst; [ "$i" = 1 ] || f=screen.wst.$i; grep -a "^WST:\|^SPECIMEN:" "$f" || true; done > summary.txt
  echo "end $k $end" >> segments.txt
  # the wall time: the sum over the segments
  awk '$1 == "start" { s[$2] = $3 } $1 == "end" { e[$2] = $3 } END { for (i in s) if (i in e) t += e[i] - s[i]; printf "%.1f\n", t }' \
    segments.txt > wall.txt.part
  mv wall.txt.part wall.txt
  rm -f wst_*.restart wst_*.state checkpoint.in checkpoint_new.in   # last: a stop before leaves the case resumable
}
run_cases one_case $cases   # side by side, $jobs at a time (examples/common/workdir.sh)
sed 's/^/  /' "m_${cases%% *}/summary.txt" | grep "SPECIMEN\|WST: W\|WST: lig\|WST: load\|WST: time\|WST: wave"
printf "| case | F_H,max [N] | opening at peak [um] | G_f [J/m^2] | sigma_NT [MPa] | l_ch [mm] | B | l_ch,t [mm] | crack spread [mm] | spread / R_b | imbalance to peak | KE / U max | steps | run [s] |\n"
printf "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n"
plots=() labels=()
for m in $cases; do
  # fjpost: F_H-opening, G_f, sigma_NT, l_ch, B from the series; crack plane and spread from the bonds (docs/fjpost.md)
  # (wst.dump brings its wst_series.txt; the series names the crack axis; quasi-static indicators up to the peak)
  # (the series carries the groove and notch: crack_map.png outlines them; strengths.png against the deck's Weibull law)
  law=()
  [ "$m" = inf ] || law=(--weibull-m "$m" --weibull-sigma0 "${s0[$m]}")
  "$build/fjpost" "m_$m/wst.dump" --out "m_$m/fjpost" "${law[@]}" > "m_$m/fjpost.txt"
  steps=$(awk '/^WST: stopped at step/ { print $5 }' "m_$m/summary.txt" | tr -d ,)
  awk -v m="$m" -v t="$(cat "m_$m/wall.txt")" -v n="$steps" -v E="${emod[$m]}" -v ft="${ft[$m]}" '{ v[$1] = $2 } END {
      printf "| m = %s | %.2f | %.2f | %.3g | %.3f | %.1f | %.3f | %.1f | %.2f | %.2f | %s | %s | %s | %s |\n", m, v["F_H_max_N"], v["opening_at_F_H_max_m"] * 1e6,
             v["G_f_J_per_m2"], v["sigma_NT_Pa"] / 1e6, v["l_ch_m"] * 1e3, v["brittleness_B"], E * v["G_f_J_per_m2"] / ft^2 * 1e3, v["crack_spread_m"] * 1e3,
             v["crack_spread_over_bond_radius"], sprintf("%.3f", v["left_right_imbalance"]),
             sprintf("%.3g", v["ke_over_strain_max_to_peak"]), n, t }' "m_$m/fjpost.txt"
  plots+=("m_$m/wst_series.txt") labels+=(--label "m = $m")
done
also=()
for p in "${plots[@]:1}"; do also+=(--also "$p"); done
"$build/fj_plot" "${plots[0]}" fh_opening.png --x 3 --y 4 --xscale 1e6 --xlabel "load-line opening [um]" --ylabel "F_H [N]" \
  --title "wedge splitting test, $count spheres, opening rate $rate m/s" "${also[@]}" "${labels[@]}" > /dev/null
finish_run
for m in $cases; do echo "wst: m = $m: sigma_0 ${s0[$m]} Pa, E ${emod[$m]} Pa, f_t ${ft[$m]} Pa"; done
echo "wst: G_f up to F_H = 0.15 F_H,max after the peak; l_ch = G_f E / sigma_NT^2, B = h / l_ch = sigma_NT^2 h / (G_f E); l_ch,t = G_f E / f_t^2; imbalance = |F_left - F_right| / mean, mean over F_H > 0.1 peak before the peak (fjpost, docs/wst.md)"
echo "wst: results in $out (fh_opening.png, m_*/wst_series.txt, m_*/wst.dump, m_*/fjpost/: fh_opening.png, crack_map.png, strengths.png, CSV, cracks.vtp, bonds.vtp)"
