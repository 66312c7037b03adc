#!/usr/bin/env bash
# Size effect of the wedge splitting test (issue 29; Bazant's size-effect law): geometrically
# similar prisms W x W x W/2 (groove, notch and ligament scaling with W) of one calibrated
# material at one sphere size, several packings per size; per size sigma_NT, G_f and B, and the fit
# of sigma_N = B' f_t / sqrt(1 + D / D_0) (D = W) with D_0 beside l_ch = E G_f / f_t^2
# (size_effect_summary.sh). Each WST is examples/wst/run.sh with FJ_BOX; a finished one is kept,
# so rerunning the same command resumes.
# usage: examples/wst/size_effect.sh [ranks per simulation]      (after scripts/setup.sh)
#   FJ_WIDTHS   specimen widths W [mm]                                               ["24 48 72"]
#   FJ_COUNT24  spheres of the 24 mm prism; every width keeps its sphere size
#               (count = FJ_COUNT24 (W / 24)^3; the notch needs 1,330 at least)        [1665]
#   FJ_SEEDS    packings                                                               ["7 11 13"]
#   FJ_GI       > 0: softening elements of this G_I [J/m^2] (G_II = 5 G_I); 0: brittle    [20]
#   FJ_SIGMA0   the local tensile strength t at that sphere size [Pa] (examples/wst/ladder.sh's
#               cal_N/materials.txt for N = FJ_COUNT24, or examples/calibration)       [required]
#   FJ_E, FJ_FT its apparent E and tensile strength [Pa] (for B, l_ch)                [required]
#   FJ_RATE     load-line opening rate [m/s]                                           [0.02]
#   FJ_MAXOPEN24  opening limit of the 24 mm prism [m]; W scales it                   [1.5e-4]
#   FJ_OUT      output directory, kept between runs          [examples/wst/size_effect_out]
#   FJ_CHECKPOINT  passed to run.sh: steps between checkpoints of each WST, so a stopped study
#               continues the WST it stopped in from its last checkpoint (docs/wst.md)   [0: none]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/checks.sh" size_effect   # every input checked before any work: exit 2
[ $# -le 1 ] || refuse "$# arguments: allowed at most one (ranks per simulation)"
np=${1:-1}
need_ranks "$np"
build=$(need_build "${FJ_BUILD:-$here/../../build}" liggghts-fj fj_pack fjpost fj_plot) || exit 2
widths=${FJ_WIDTHS:-24 48 72} n24=${FJ_COUNT24:-1665} seeds=${FJ_SEEDS:-7 11 13} gI=${FJ_GI:-20}
rate=${FJ_RATE:-0.02} maxopen=${FJ_MAXOPEN24:-1.5e-4} out=$(realpath -m "${FJ_OUT:-$here/size_effect_out}")
need_numbers FJ_WIDTHS "$widths" 0 1000 mm "(]"
need_int FJ_COUNT24 "$n24" 200 5000000 "spheres in the 24 mm prism"
need_ints FJ_SEEDS "$seeds" 0
need_number FJ_GI "$gI" 0 1e7 J/m^2 "[)"
for v in FJ_SIGMA0 FJ_E FJ_FT; do [ -n "${!v:-}" ] || refuse "$v: required (the calibrated material at this sphere size, [Pa])"; need_number "$v" "${!v}" 0 1e13 Pa; done
need_number FJ_RATE "$rate" 0 1 m/s "(]"
need_number FJ_MAXOPEN24 "$maxopen" 0 0.01 m "(]"
need_out FJ_OUT "$out"
need_int FJ_CHECKPOINT "${FJ_CHECKPOINT:-0}" 0 1000000000 "steps between checkpoints (0: none)"
for w in $widths; do
  n=$(awk -v n="$n24" -v w="$w" 'BEGIN { printf "%d", n * (w / 24) ^ 3 + 0.5 }')
  [ "$n" -ge 1330 ] || refuse "FJ_WIDTHS: W $w mm holds $n spheres at this sphere size: the notch needs 1,330 (raise FJ_COUNT24 or W)"
done
conf="count24 $n24 gI $gI sigma0 $FJ_SIGMA0 E $FJ_E ft $FJ_FT rate $rate maxopen24 $maxopen"
if [ -e "$out/size_effect.conf" ] && [ "$(cat "$out/size_effect.conf")" != "$conf" ]; then
  refuse "$out holds a study of other settings ($(cat "$out/size_effect.conf")) than these ($conf): give another FJ_OUT"
fi
[ "${FJ_CHECK_ONLY:-0}" = 0 ] || exit 0
mkdir -p "$out"
[ -e "$out/size_effect.conf" ] || echo "$conf" > "$out/size_effect.conf"
trap 'echo "size_effect: stopped; finished WSTs are kept in $out (rerun the same command to resume)" >&2' ERR
for s in $seeds; do   # rounds: every width with one packing, then the next packing
  for w in $widths; do
    dir=$out/w${w}_s$s
    [ -s "$dir/m_inf/fjpost.txt" ] && continue
    n=$(awk -v n="$n24" -v w="$w" 'BEGIN { printf "%d", n * (w / 24) ^ 3 + 0.5 }')
    mo=$(awk -v m="$maxopen" -v w="$w" 'BEGIN { printf "%.6g", m * w / 24 }')
    echo "size_effect: W $w mm, $n spheres, packing $s"
    FJ_BOX="$w $w $(awk -v w="$w" 'BEGIN { print w / 2 }')" FJ_COUNT=$n FJ_SEED=$s FJ_CASES=inf FJ_SIGMA0=$FJ_SIGMA0 FJ_E=$FJ_E \
      FJ_FT=$FJ_FT FJ_GI=$gI FJ_RATE=$rate FJ_MAXOPEN=$mo FJ_JOBS=1 FJ_BUILD=$build FJ_OUT=$dir FJ_PROGRESS=${FJ_PROGRESS:-0} \
      bash "$here/run.sh" "$np" > "$out/w${w}_s$s.txt" 2>&1 || { tail -n 5 "$out/w${w}_s$s.txt" >&2; exit 1; }
    echo "$np" > "$dir/ranks.txt"
  done
done
bash "$here/size_effect_summary.sh" "$out" "$build"
