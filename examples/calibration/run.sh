#!/usr/bin/env bash
# Calibration of local flat-joint parameters with fjcalibrate (seed section 2.2, Fig. 4, and 4.2):
#   mgo      MgO-like: uniform local tensile strength t for an apparent tensile strength of
#            6.5 MPa (seed: t^loc near 6 MPa) on the 5,000-sphere tension specimen;
#   mh15     MH15-like (magnesia-hercynite, seed section 5): Weibull m = 3 kept, sigma_0 searched for
#            an apparent strength of FJ_MH15_STRENGTH (default 6.5 MPa, the MgO target: the seed
#            gives no MH15 strength; README.md "MH15 target") on the same specimen;
#   spinel   Alumina-Spinel-like: E_ap 10.37 GPa, E_s / E_ap 0.624 (seed Fig. 13) and an apparent
#            strength of FJ_AS_STRENGTH (default 1.5 MPa) on the same specimen: E*, then the
#            Weibull modulus m, then the scale sigma_0 (seed 4.2.3);
#   glass, alumina  E and nu of seed Table 2 in a periodic cell: see examples/homogenisation
#            (its run.sh calibrates both phases with the same tool).
# The cases run one after the other, each with its simulations side by side on the cores.
# usage: examples/calibration/run.sh [case...]      (after scripts/setup.sh; default: mgo spinel)
#   FJ_COUNT        spheres in the tension specimen                  [5000]
#   FJ_AS_STRENGTH  Alumina-Spinel target strength [Pa]              [1.5e6]
#   FJ_MH15_STRENGTH  MH15-like target strength [Pa]                 [6.5e6]
#   FJ_MGO_START    local strength t the mgo search starts from [Pa]     [6e6]
#   FJ_MH15_START   sigma_0 the mh15 search starts from [Pa]             [6e6]
#   FJ_GI           > 0: softening elements (docs/cohesion_flatjoint.md) of this mode I fracture
#                   energy [J/m^2] in the mgo and mh15 cases: kept (fjcalibrate --start-gI), or the
#                   start of the G_I search with FJ_GF                                  [0: brittle]
#   FJ_GF           mgo, mh15: also a G_f target [J/m^2] of the wedge splitting test (fjcalibrate --gf)
#                   on the WST prism of the tension specimen's sphere size (examples/wst/
#                   make_wst_specimen.sh, 2/3 of FJ_COUNT spheres, packing seed 7)         [none]
#   FJ_WST_COUNT    spheres of that WST prism (examples/wst/ladder.sh pairs 3330 with 5000) [2/3 FJ_COUNT]
#   FJ_WST_SEEDS    packing seeds of the WST prisms: with several, G_f is met on the mean of their
#                   WSTs (one packing's G_f scatters ~15 %), run side by side; another set of
#                   seeds is another calibration (its log is refused): give a new FJ_OUT   ["7"]
#   FJ_TENSION_STOP the tension test stops at this fraction of its peak (fjcalibrate --tension-stop)  [0.3]
#   FJ_WST_RATE, FJ_MAXOPEN  the WST's opening rate [m/s] and opening limit [m] with FJ_GF  [0.005, 1e-4]
#   FJ_NP           MPI ranks per simulation (fjcalibrate --np)          [1]
#   FJ_JOBS         simulations side by side (fjcalibrate --jobs)   [cores / FJ_NP]
#   FJ_CHECKPOINT   steps between checkpoints of the tension and WST simulations (fjcalibrate
#                   --checkpoint): a stopped calibration, run again, continues its simulation
#                   from the last checkpoint; another value is another setup (its log is refused)  [0: none]
#   FJ_OUT          output directory (kept between runs: a rerun resumes from the simulation logs)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/checks.sh" calibration   # every input checked before any work: exit 2
build=$(need_build "${FJ_BUILD:-$here/../../build}" fjcalibrate fj_pack liggghts-fj) || exit 2
count=${FJ_COUNT:-5000} as_strength=${FJ_AS_STRENGTH:-1.5e6} mh15_strength=${FJ_MH15_STRENGTH:-6.5e6}
mgo_start=${FJ_MGO_START:-6e6} mh15_start=${FJ_MH15_START:-6e6}
# refused before the specimen is made (fjcalibrate would refuse them only after it)
for v in "FJ_MGO_START $mgo_start" "FJ_MH15_START $mh15_start" "FJ_MH15_STRENGTH $mh15_strength" "FJ_AS_STRENGTH $as_strength"; do
  need_number "${v%% *}" "${v#* }" 0 1e12 Pa
done
gI=${FJ_GI:-0} gf=${FJ_GF:-} tstop=${FJ_TENSION_STOP:-0.3} wrate=${FJ_WST_RATE:-0.005} maxopen=${FJ_MAXOPEN:-1e-4}
need_number FJ_GI "$gI" 0 1e7 J/m^2 "[)"
[ -z "$gf" ] || need_number FJ_GF "$gf" 0 1e7 J/m^2
need_number FJ_TENSION_STOP "$tstop" 0 1
need_number FJ_WST_RATE "$wrate" 0 1 m/s "(]"
need_number FJ_MAXOPEN "$maxopen" 0 0.01 m "(]"
need_int FJ_NP "${FJ_NP:-1}" 1 999999 "MPI ranks"
[ -z "${FJ_JOBS:-}" ] || need_int FJ_JOBS "$FJ_JOBS" 1 999999 "simulations side by side"
need_int FJ_COUNT "$count" 100 5000000 spheres
nw=${FJ_WST_COUNT:-$(( (count * 2 + 1) / 3 ))}
[ -z "$gf" ] || need_int FJ_WST_COUNT "$nw" 1330 5000000 "spheres in the WST prism (its notch needs 1,330)"
wseeds=${FJ_WST_SEEDS:-7}
for w in $wseeds; do [[ $w =~ ^(0|[1-9][0-9]{0,8})$ ]] || refuse "FJ_WST_SEEDS: '$w': allowed integers in 0..999999999 without leading zeros"; done
[ -n "${wseeds// /}" ] || refuse "FJ_WST_SEEDS: empty: give one seed at least"
w=$(printf '%s\n' $wseeds | sort | uniq -d | head -n 1)
[ -z "$w" ] || refuse "FJ_WST_SEEDS: '$w' given twice (the same prism counted twice in the mean)"
need_int FJ_CHECKPOINT "${FJ_CHECKPOINT:-0}" 0 1000000000 "steps between checkpoints (0: none)"
jobs=(--np "${FJ_NP:-1}")
[ -z "${FJ_JOBS:-}" ] || jobs+=(--jobs "$FJ_JOBS")
[ "${FJ_CHECKPOINT:-0}" = 0 ] || jobs+=(--checkpoint "$FJ_CHECKPOINT")
out=$(realpath -m "${FJ_OUT:-$here/out}")
need_out FJ_OUT "$out"
cases=${*:-mgo spinel}
need_words "case" "$cases" mgo mh15 spinel
[ "${FJ_CHECK_ONLY:-0}" = 0 ] || exit 0   # FJ_CHECK_ONLY=1: the checks alone (ladders check every entry first)
mkdir -p "$out" && cd "$out"
# the specimen is kept between runs (the simulation logs refer to it) unless its count changed
if [ "$(cat specimen.count 2> /dev/null)" != "$count" ]; then
  read -r _ _ gap < <(bash "$here/../common/make_specimen.sh" "$build" "$count" 7 specimen.data)
  echo "$count" > specimen.count
fi
gap=${gap:-$(awk -v n="$count" 'BEGIN { printf "%.6g", 1e-4 * (5000 / n) ^ (1 / 3) }')}
soft=()   # softening elements and the G_f target of the mgo and mh15 cases
[ "$gI" = 0 ] || soft+=(--start-gI "$gI")
[ "$tstop" = 0.3 ] || soft+=(--tension-stop "$tstop")
if [ -n "$gf" ]; then
  # the WST prisms of this sphere size: 24 x 24 x 12 mm holds 2/3 of the 16 x 16 x 40 mm bar's
  # spheres; seed 7's is wst.data (as before several seeds were allowed), another seed S's wst_S.data
  prisms=()
  for w in $wseeds; do
    f=wst.data && [ "$w" = 7 ] || f=wst_$w.data
    if [ "$(cat "${f%.data}.count" 2> /dev/null)" != "$nw" ]; then
      bash "$here/../wst/make_wst_specimen.sh" "$build" "$nw" "$w" "$f" > /dev/null 2> "${f%.data}_pack.txt"
      echo "$nw" > "${f%.data}.count"
    fi
    prisms+=("$f")
  done
  soft+=(--gf "$gf" --wst-specimen "${prisms[@]}" --wst-rate "$wrate" --wst-maxopen "$maxopen")
fi
for c in $cases; do
  case $c in
    mgo) args=(--specimen specimen.data --strength 6.5e6 --start-sigma0 "$mgo_start" "${soft[@]}") ;;
    mh15) args=(--specimen specimen.data --strength "$mh15_strength" --start-m 3 --start-sigma0 "$mh15_start" "${soft[@]}") ;;  # m stays 3: no --es-ratio
    spinel) args=(--specimen specimen.data --E 10.37e9 --es-ratio 0.624 --strength "$as_strength" --start-E 14e9 --start-sigma0 2e6) ;;
  esac
  echo "calibration: $c"
  "$build/fjcalibrate" --work "$c" --gap "$gap" --decks "$here/../.." "${jobs[@]}" "${args[@]}" > "$c.txt" 2>&1 & fjc=$!
  # its run / done / progress lines (every 30 s) on stderr while it runs; tail ends with it
  tail --pid="$fjc" -n +1 -F "$c.txt" 2> /dev/null | grep --line-buffered "^fjcalibrate: \(run\|done\|progress\)" |
    sed -u "s/^fjcalibrate: /calibration $c: /" >&2 & shown=$!
  wait "$fjc" || {
    st=$?; wait "$shown" || true; tail -n 30 "$c.txt"; [ "$st" -eq 1 ] && grep -q "NOT all targets" "$c.txt" || exit "$st"; }
  wait "$shown" || true
  sed -n '/^| target/,$p' "$c.txt"
done
echo "calibration: results in $out (<case>.txt, <case>/calibration.md, <case>/calibration.log, <case>/sims/)"
