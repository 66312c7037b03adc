#!/usr/bin/env bash
# Bad input to every example driver (examples/*/*.sh; the checks in examples/common/checks.sh) is
# refused before any work: exit 2, a message naming the variable or argument, its value and the
# allowed range, and no output directory made (FJ_OUT; examples/thermal/study.sh writes into its
# fixed out_study/: that folder is unchanged). One case per check.
# usage: example_drivers.sh BUILD_DIR WORK_DIR
set -uo pipefail
build=$(cd "$1" && pwd) work=$2
ex=$(cd "$(dirname "$0")/../examples" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0 n=0
# SCRIPT | VAR=VALUE assignments, '&' between them | the message (after "WHO: ") | arguments (@B@: BUILD_DIR, @W@: WORK_DIR)
cases=(
  "tension/run.sh|FJ_SIGMA0=-1|tension: FJ_SIGMA0 -1: allowed (0, 1e12) Pa|"
  "tension/run.sh|FJ_CASES=inf|tension: ranks 'x': allowed an integer in 1..999999|x"
  "tension/run.sh||tension: 2 arguments: allowed at most one (ranks per case)|1 2"
  "tension/run.sh|FJ_BUILD=/nonexistent|tension: FJ_BUILD '/nonexistent': no such directory|"
  "tension/run.sh|FJ_COUNT=5k|tension: FJ_COUNT '5k': allowed an integer in 100..5000000 (spheres)|"
  "tension/run.sh|FJ_ERATE=0|tension: FJ_ERATE 0: allowed (0, 1000] 1/s|"
  "tension/run.sh|FJ_CASES=inf 0|tension: FJ_CASES: '0': allowed inf or a number in (0, 1000] (Weibull moduli)|"
  "tension/run.sh|FJ_CASES=3 3|tension: FJ_CASES: '3' given twice|"
  "tension/run.sh|FJ_SEED=-1|tension: FJ_SEED '-1': allowed an integer >= 0|"
  "tension/run.sh|FJ_JOBS=0|tension: FJ_JOBS '0': allowed an integer in 1..999999 (cases at the same time)|"
  "tension/run.sh|FJ_PROGRESS=-5|tension: FJ_PROGRESS -5: allowed [0, 86400] s|"
  "weibull/run.sh|FJ_SIGMA0=abc|weibull: FJ_SIGMA0 abc: allowed (0, 1e12) Pa|"
  "weibull/run.sh||weibull: ranks '0': allowed an integer in 1..999999|0"
  "weibull/run.sh|FJ_BUILD=@W@|weibull: FJ_BUILD '@W@': no liggghts-fj in it|"
  "calibration/run.sh|FJ_MGO_START=0|calibration: FJ_MGO_START 0: allowed (0, 1e12) Pa|mgo"
  "calibration/run.sh|FJ_MH15_START=1e13|calibration: FJ_MH15_START 1e13: allowed (0, 1e12) Pa|mh15"
  "calibration/run.sh|FJ_MH15_STRENGTH=6.5 MPa|calibration: FJ_MH15_STRENGTH 6.5 MPa: allowed (0, 1e12) Pa|mh15"
  "calibration/run.sh|FJ_AS_STRENGTH=-1|calibration: FJ_AS_STRENGTH -1: allowed (0, 1e12) Pa|spinel"
  "calibration/run.sh|FJ_NP=0|calibration: FJ_NP '0': allowed an integer in 1..999999 (MPI ranks)|mgo"
  "calibration/run.sh|FJ_JOBS=two|calibration: FJ_JOBS 'two': allowed an integer in 1..999999 (simulations side by side)|mgo"
  "calibration/run.sh|FJ_COUNT=5k|calibration: FJ_COUNT '5k': allowed an integer in 100..5000000 (spheres)|mgo"
  "calibration/run.sh|FJ_GF=-60|calibration: FJ_GF -60: allowed (0, 1e7) J/m^2|mgo"
  "calibration/run.sh|FJ_GI=x|calibration: FJ_GI x: allowed [0, 1e7) J/m^2|mgo"
  "calibration/run.sh|FJ_TENSION_STOP=1|calibration: FJ_TENSION_STOP 1: allowed (0, 1)|mgo"
  "calibration/run.sh|FJ_CHECKPOINT=-5|calibration: FJ_CHECKPOINT '-5': allowed an integer in 0..1000000000 (steps between checkpoints (0: none))|mgo"
  "calibration/run.sh|FJ_WST_SEEDS=7 11 7|calibration: FJ_WST_SEEDS: '7' given twice (the same prism counted twice in the mean)|mgo"
  "calibration/run.sh|FJ_WST_SEEDS=07|calibration: FJ_WST_SEEDS: '07': allowed integers in 0..999999999 without leading zeros|mgo"
  "calibration/run.sh||calibration: case: 'glass': allowed mgo, mh15, spinel|mgo glass"
  "calibration/run.sh||calibration: case: 'mgo' given twice|mgo mgo"
  "cyclic/run.sh|FJ_MATERIAL=glass|cyclic: FJ_MATERIAL 'glass': allowed spinel, m2|"
  "cyclic/run.sh|FJ_E=0|cyclic: FJ_E 0: allowed (0, 1e13) Pa|"
  "cyclic/run.sh|FJ_M=inf|cyclic: FJ_M inf: allowed (0, 1000]|"
  "cyclic/run.sh|FJ_SIGMA0=-6e6|cyclic: FJ_SIGMA0 -6e6: allowed (0, 1e12) Pa|"
  "cyclic/run.sh|FJ_EREF=0.1|cyclic: FJ_EREF 0.1: allowed (0, 0.01]|"
  "cyclic/run.sh|FJ_MONOTONIC=yes|cyclic: FJ_MONOTONIC 'yes': allowed 0, 1|"
  "cyclic/run.sh|FJ_COUNT=10|cyclic: FJ_COUNT '10': allowed an integer in 100..5000000 (spheres)|"
  "cyclic/run.sh|FJ_ERATE=fast|cyclic: FJ_ERATE fast: allowed (0, 1000] 1/s|"
  "cyclic/run.sh|FJ_SEED=7.5|cyclic: FJ_SEED '7.5': allowed an integer >= 0|"
  "cyclic/run.sh||cyclic: ranks '-1': allowed an integer in 1..999999|-1"
  "homogenisation/run.sh||homogenisation: ranks '0': allowed an integer in 1..999999|0"
  "homogenisation/run.sh|FJ_COUNT=2e4|homogenisation: FJ_COUNT '2e4': allowed an integer in 100..5000000 (spheres)|"
  "homogenisation/run.sh|FJ_SEED=x|homogenisation: FJ_SEED 'x': allowed an integer >= 0|"
  "homogenisation/run.sh|FJ_FRACTIONS=0.1 0.8|homogenisation: FJ_FRACTIONS: '0.8': allowed numbers (0, 0.74048) (FCC inclusions)|"
  "homogenisation/run.sh|FJ_PORES=0.5|homogenisation: FJ_PORES: '0.5': allowed numbers (0, 0.5) (solid volume removed)|"
  "thermal/run.sh||thermal: ranks 'two': allowed an integer in 1..999999|two"
  "thermal/run.sh|FJ_COUNT=abc|thermal: FJ_COUNT 'abc': allowed an integer in 100..5000000 (spheres)|"
  "thermal/run.sh|FJ_SEED=-3|thermal: FJ_SEED '-3': allowed an integer >= 0|"
  "thermal/run.sh|FJ_FRACTION=0|thermal: FJ_FRACTION 0: allowed (0, 0.74048) (FCC inclusions)|"
  "thermal/run.sh|FJ_CASES=A C|thermal: FJ_CASES: 'C': allowed A, B, U, U5, U3|"
  "thermal/run.sh|FJ_TREF=-1|thermal: FJ_TREF -1: allowed (0, 1e4] K|"
  "thermal/run.sh|FJ_TLOW=2000|thermal: FJ_TLOW 2000: allowed (0, 1500) K (below FJ_TREF)|"
  "thermal/run.sh|FJ_DTSTEP=1300|thermal: FJ_DTSTEP 1300: allowed (0, 1200] K (at most FJ_TREF - FJ_TLOW)|"
  "thermal/run.sh|FJ_RAMP=0|thermal: FJ_RAMP '0': allowed an integer in 1..100000000 (time steps)|"
  "thermal/run.sh|FJ_CYCLE=yes|thermal: FJ_CYCLE 'yes': allowed 0, 1|"
  "thermal/run.sh|FJ_TENSION=2|thermal: FJ_TENSION '2': allowed 0, 1|"
  "thermal/run.sh|FJ_VARS=-var ten1|thermal: FJ_VARS '-var ten1': allowed '-var NAME VALUE' triples|"
  "thermal/run.sh|FJ_PROGRESS=x|thermal: FJ_PROGRESS x: allowed [0, 86400] s|"
  "thermal/tension.sh|FJ_COUNT=abc|thermal: FJ_COUNT 'abc': allowed an integer in 100..5000000 (spheres)|"
  "thermal/study.sh|FJ_STEPS=100 0|study: FJ_STEPS: '0': allowed numbers (0, 1200] K|"
  "thermal/study.sh|FJ_COUNTS=1500 10|study: FJ_COUNTS: '10': allowed integers in 100..5000000 (spheres)|"
  "thermal/study.sh|FJ_CASE=U|study: FJ_CASE 'U': allowed A, B|"
  "thermal/study.sh|FJ_TREF=-1|study: FJ_TREF -1: allowed (0, 1e4] K|"
  "thermal_shock/run.sh||thermal_shock: ranks '0': allowed an integer in 1..999999|0"
  "thermal_shock/run.sh|FJ_H=-1|thermal_shock: FJ_H -1: allowed (0, 1e8] W/(m^2 K)|"
  "thermal_shock/run.sh|FJ_COUNT=0|thermal_shock: FJ_COUNT '0': allowed an integer in 100..5000000 (spheres)|"
  "thermal_shock/run.sh|FJ_DTS=0 -5|thermal_shock: FJ_DTS: '-5': allowed numbers [0, 2000) K|"
  "thermal_shock/run.sh|FJ_DTS=0 5 5|thermal_shock: FJ_DTS: '5' given twice|"
  "thermal_shock/run.sh|FJ_CASES=inf m3|thermal_shock: FJ_CASES: 'm3': allowed inf or a number in (0, 1000] (Weibull moduli)|"
  "thermal_shock/run.sh|FJ_SEED=s|thermal_shock: FJ_SEED 's': allowed an integer >= 0|"
  "thermal_shock/run.sh|FJ_TQ=0|thermal_shock: FJ_TQ 0: allowed (0, 1e4] s|"
  "thermal_shock/run.sh|FJ_RELAX=0|thermal_shock: FJ_RELAX '0': allowed an integer in 1..100000000 (mechanical steps per thermal increment)|"
  "thermal_shock/run.sh|FJ_DTQ=2|thermal_shock: FJ_DTQ 2: allowed (0, 1] (of the stable increment)|"
  "thermal_shock/run.sh|FJ_NU=0.6|thermal_shock: FJ_NU 0.6: allowed (-1, 0.5) (Poisson's ratio)|"
  "thermal_shock/run.sh|FJ_JOBS=0|thermal_shock: FJ_JOBS '0': allowed an integer in 1..999999 (cases at the same time)|"
  "thermal_shock/ladder.sh||ladder: ranks '0': allowed an integer in 1..999999|0"
  "thermal_shock/ladder.sh|FJ_LADDER=1000 7|ladder: FJ_LADDER: '1000 7': allowed 'COUNT SEED DT,DT,...' entries separated by ';'|"
  "thermal_shock/ladder.sh|FJ_LADDER=1000 7 0,10; 1000 7 0,20|ladder: FJ_LADDER: '1000 7' given twice|"
  "thermal_shock/ladder.sh|FJ_LADDER=1000 7 0,10; 5k 8 0,10|ladder: FJ_LADDER ' 5k 8 0,10': FJ_COUNT '5k': allowed an integer in 100..5000000 (spheres)|"
  "thermal_shock/ladder.sh|FJ_LADDER=1000 7 0,x|ladder: FJ_LADDER '1000 7 0,x': FJ_DTS: 'x': allowed numbers [0, 2000) K|"
  "thermal_shock/ladder.sh|FJ_H=-1|ladder: FJ_LADDER '1000 7 0,15,20,25,30,40': FJ_H -1: allowed (0, 1e8] W/(m^2 K)|"
  "thermal_shock/study.sh|FJ_DT=-1|study: FJ_DT -1: allowed [0, 2000) K|"
  "thermal_shock/study.sh|FJ_TQ=x|study: FJ_TQ x: allowed (0, 1e4] s|"
  "thermal_shock/study.sh||study: 1 arguments: allowed none|2"
  "thermal_shock/run.sh|FJ_TENSION_STOP=1.5|thermal_shock: FJ_TENSION_STOP 1.5: allowed (0, 1)|"
  "thermal_shock/c1525.sh|FJ_SIZES=1000 1000|c1525: FJ_SIZES: '1000' given twice (each would run into the same directory)|"
  "thermal_shock/c1525.sh|FJ_DROP=1|c1525: FJ_DROP 1: allowed (0, 1) (of the strength)|"
  "thermal_shock/c1525.sh|FJ_SIGMA0=500=5e6|c1525: FJ_SIGMA0: '500=5e6': size 500 is not in FJ_SIZES (1000 2000 4000)|"
  "thermal_shock/c1525.sh|FJ_SIGMA0=1000=-5e6|c1525: FJ_SIGMA0: '1000=-5e6': allowed SIZE=T words, T a number in (0, 1e13) Pa|"
  "thermal_shock/c1525.sh|FJ_BRACKET=0|c1525: FJ_BRACKET 0: allowed [0.1, 1000] K|"
  "thermal_shock/c1525.sh|FJ_GI=20&FJ_DTQ=2|c1525: FJ_DTQ 2: allowed (0, 1] (of the stable increment)|"
  "wst/run.sh||wst: ranks '0': allowed an integer in 1..999999|0"
  "wst/run.sh|FJ_COUNT=100|wst: FJ_COUNT '100': allowed an integer in 200..5000000 (spheres in the prism)|"
  "wst/run.sh|FJ_SEED=x|wst: FJ_SEED 'x': allowed an integer >= 0|"
  "wst/run.sh|FJ_RATE=2|wst: FJ_RATE 2: allowed (0, 1] m/s|"
  "wst/run.sh|FJ_CASES=inf 5|wst: FJ_SIGMA0: no value for m = 5 (calibrated: inf and 3)|"
  "wst/run.sh|FJ_SIGMA0=-1|wst: FJ_SIGMA0 -1 (m = inf): allowed (0, 1e13) Pa|"
  "wst/run.sh|FJ_E=3=0|wst: FJ_E 0 (m = 3): allowed (0, 1e13) Pa|"
  "wst/run.sh|FJ_WSEED=0|wst: FJ_WSEED '0': allowed an integer >= 1|"
  "wst/run.sh|FJ_GI=-1|wst: FJ_GI -1: allowed [0, 1e6] J/m^2|"
  "wst/run.sh|FJ_GI=20&FJ_GII=0|wst: FJ_GII 0: allowed (0, 1e7] J/m^2 with FJ_GI > 0, else 0|"
  "wst/run.sh|FJ_SHAPE=3|wst: FJ_SHAPE '3': allowed 1, 2|"
  "wst/run.sh|FJ_CHECKPOINT=-5|wst: FJ_CHECKPOINT '-5': allowed an integer in 0..1000000000 (steps between checkpoints (0: none))|"
  "wst/ladder.sh|FJ_CHECKPOINT=1e5|ladder: FJ_CHECKPOINT '1e5': allowed an integer in 0..1000000000 (steps between checkpoints (0: none))|"
  "wst/size_effect.sh|FJ_CHECKPOINT=x&FJ_SIGMA0=5e6&FJ_E=5e10&FJ_FT=6e6|size_effect: FJ_CHECKPOINT 'x': allowed an integer in 0..1000000000 (steps between checkpoints (0: none))|"
  "wst/join_series.sh||join_series: usage: join_series.sh DIR (a WST run's directory)|@W@/out_@N@"
  "wst/run.sh|FJ_JOBS=x|wst: FJ_JOBS 'x': allowed an integer in 1..999999 (cases at the same time)|"
  "wst/ladder.sh|FJ_START=1665=.e6/19e6|ladder: FJ_START: '1665=.e6/19e6': allowed SIZE=T/SIGMA0 words, T and SIGMA0 numbers in (0, 1e12) Pa|"
  "wst/ladder.sh|FJ_START=3330=13.5e6/0|ladder: FJ_START: '3330=13.5e6/0': allowed SIZE=T/SIGMA0 words|"
  "wst/ladder.sh||ladder: 2 arguments: allowed at most one (ranks per simulation)|1 2"
  "wst/ladder.sh|FJ_BUILD=/nonexistent|ladder: FJ_BUILD '/nonexistent': no such directory|"
  "common/make_specimen.sh||make_specimen.sh: COUNT '5k': allowed an integer in 100..5000000 (spheres)|@B@ 5k 7 @W@/out_@N@/s.data"
  "common/make_specimen.sh||make_specimen.sh: 3 arguments: usage make_specimen.sh BUILD_DIR COUNT SEED OUT.data [fj_pack options]|@B@ 5000 7"
  "wst/make_wst_specimen.sh||make_wst_specimen.sh: COUNT 100: allowed an integer in 200..5000000|@B@ 100 7 @W@/out_@N@/s.data"
  "wst/ladder_summary.sh||ladder_summary: OUT '@W@/out_@N@': no such directory|@W@/out_@N@ @B@"
  "wst/ladder_material.sh||usage: ladder_material.sh CALIBRATION_DIR|"
  "mh15/study.sh|FJ_FRACTIONS=0 0.5|mh15: FJ_FRACTIONS: '0.5': allowed numbers [0, 0.45)|"
  "mh15/study.sh|FJ_GRADING=4e-3 0.5 2e-3|mh15: FJ_GRADING '4e-3 0.5 2e-3': allowed pairs of a diameter [m] and a weight|"
  "mh15/study.sh|FJ_GI=-1|mh15: FJ_GI -1: allowed [0, 1e6] J/m^2|"
  "mh15/study.sh|FJ_TFIRE=200|mh15: FJ_TFIRE 200: allowed (293, 3000] K|"
  "mh15/study.sh|FJ_SEEDS=7 x|mh15: FJ_SEEDS: 'x': allowed integers >= 0|"
  "mh15/study.sh|FJ_RATE=2|mh15: FJ_RATE 2: allowed (0, 1] m/s|"
  "mh15/study.sh||mh15: case 'wst_0.15': allowed cell_F, wst_F_sSEED, proxy_sSEED, tension_F, tension_proxy|wst_0.15"
  "mh15/summary.sh||mh15-summary: FJ_OUT @W@/out_@N@: no such folder (run examples/mh15/study.sh first)|"
)
study_before=$(find "$ex/thermal/out_study" 2> /dev/null | sort | md5sum)
for c in "${cases[@]}"; do
  n=$((n + 1))
  IFS='|' read -r script sets msg args <<< "$c"
  args=${args//@B@/$build} args=${args//@W@/$work} args=${args//@N@/$n} msg=${msg//@W@/$work} msg=${msg//@N@/$n}
  assign=()
  IFS='&' read -ra parts <<< "$sets"
  for a in "${parts[@]}"; do [ -n "$a" ] && assign+=("${a//@W@/$work}"); done
  # shellcheck disable=SC2086
  env FJ_OUT="$work/out_$n" FJ_BUILD="$build" "${assign[@]}" bash "$ex/$script" $args > got.txt 2>&1; st=$?
  if [ "$st" -eq 2 ] && grep -qF -- "$msg" got.txt && [ ! -e "$work/out_$n" ]; then echo "PASS: $script $sets $args: '$msg'"
  else echo "FAIL: $script $sets $args: exit $st, '$(head -c 300 got.txt)'"; fail=1; fi
done
[ "$(find "$ex/thermal/out_study" 2> /dev/null | sort | md5sum)" = "$study_before" ] && echo "PASS: thermal/study.sh's out_study unchanged" ||
  { echo "FAIL: a refused thermal/study.sh changed $ex/thermal/out_study"; fail=1; }
# FJ_OUT a file: refused, the file kept as it was
echo keep > outfile
for script in tension/run.sh weibull/run.sh calibration/run.sh cyclic/run.sh homogenisation/run.sh thermal/run.sh \
              thermal_shock/run.sh wst/run.sh wst/ladder.sh thermal_shock/ladder.sh mh15/study.sh; do
  env FJ_OUT="$work/outfile" FJ_BUILD="$build" bash "$ex/$script" > got.txt 2>&1; st=$?
  if [ "$st" -eq 2 ] && grep -qF "FJ_OUT '$work/outfile': $work/outfile is a file, not a directory" got.txt && [ "$(cat outfile)" = keep ]; then
    echo "PASS: $script FJ_OUT a file: refused, the file kept"
  else echo "FAIL: $script FJ_OUT a file: exit $st, '$(head -c 300 got.txt)'"; fail=1; fi
done
# FJ_CHECK_ONLY=1 on good settings: the checks alone, exit 0, nothing written (a study passing it on
# to its tasks would take their empty results for finished ones)
for c in "wst/ladder.sh|FJ_SIZES=1665 3330" "thermal_shock/c1525.sh|FJ_SIZES=1000" "wst/size_effect.sh|FJ_SIGMA0=5e6&FJ_E=5e10&FJ_FT=6e6"; do
  IFS='|' read -r script sets <<< "$c"
  IFS='&' read -ra assign <<< "$sets"
  env FJ_CHECK_ONLY=1 FJ_OUT="$work/check_only" FJ_BUILD="$build" "${assign[@]}" bash "$ex/$script" > got.txt 2>&1; st=$?
  if [ "$st" -eq 0 ] && [ ! -e "$work/check_only" ]; then echo "PASS: $script FJ_CHECK_ONLY=1: the checks alone, nothing written"
  else echo "FAIL: $script FJ_CHECK_ONLY=1: exit $st, $(ls "$work/check_only" 2> /dev/null | head -3 | tr '\n' ' ')'$(head -c 300 got.txt)'"; fail=1; fi
  rm -rf "$work/check_only"
done
echo "$n + 11 refusals checked"
[ "$fail" -eq 0 ] && echo "ALL PASS"
