#!/usr/bin/env bash
# The WST size-effect driver and summary (examples/wst/size_effect.sh, size_effect_summary.sh) on a
# stored synthetic study (no simulation):
#  (1) bad input stops before any work: a missing material, a width whose prism would hold fewer
#      spheres than the notch needs; exit 2, the variable named, no output directory;
#  (2) runs that follow Bazant's law exactly, sigma_N = 8 MPa / sqrt(1 + W / 60 mm) at W = 24, 48,
#      96 mm, two packings each, give back B' f_t = 8 MPa and D_0 = 60 mm (to 4 digits), B' = 8 / 6.5,
#      l_ch = E G_f / f_t^2 = 57e9 x 60 / 6.5e6^2 = 80.9 mm; a study without a size effect (sigma_N
#      the same at every W) is reported as such; the 95 % lower bound of D_0 is D_0 itself on exact
#      runs, inf without a size effect, below the true 60 mm and above 0 with the packings 2 % apart;
#      the drop the law predicts over 24-96 mm for D_0 = l_ch is 23.0 %; (3) the plot is a whole PNG;
#  (4) ladder_beside.sh on the stored brittle ladder (examples/wst/ladder_results) gives the change
#      per doubling of G_f that ladder_summary.sh gave it (-30.9 % +- 5.7 %, -8.5 % +- 5.1 %,
#      -7.7 % +- 4.6 % for m = inf), and whole plots, the same with other *_mM.txt files in OUT.
# usage: size_effect.sh BUILD_DIR WORK_DIR
set -uo pipefail
build=$(cd "$1" && pwd) work=$2
here=$(cd "$(dirname "$0")" && pwd)
ex=$here/../examples/wst
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
check() { if [ "$1" -eq 0 ]; then echo "PASS: $2"; else echo "FAIL: $2"; fail=1; fi; }
env FJ_OUT="$work/bad" FJ_BUILD="$build" bash "$ex/size_effect.sh" > bad.txt 2>&1
[ $? -eq 2 ] && grep -qF "size_effect: FJ_SIGMA0: required" bad.txt && [ ! -e "$work/bad" ]
check $? "no material: exit 2, FJ_SIGMA0 named, nothing made ($(head -c 150 bad.txt))"
env FJ_SIGMA0=5e6 FJ_E=57e9 FJ_FT=6.5e6 FJ_WIDTHS="12 24" FJ_OUT="$work/bad" FJ_BUILD="$build" bash "$ex/size_effect.sh" > bad.txt 2>&1
[ $? -eq 2 ] && grep -qF "FJ_WIDTHS: W 12 mm holds 208 spheres at this sphere size: the notch needs 1,330" bad.txt && [ ! -e "$work/bad" ]
check $? "a prism too small for the notch refused before any work ($(head -c 150 bad.txt))"
study() {  # DIR D0_MM (0: no size effect) [SCATTER: packing 7 this fraction above the law, 11 below]
  mkdir -p "$1"
  echo "count24 1665 gI 20 sigma0 5e6 E 57e9 ft 6.5e6 rate 0.02 maxopen24 1.5e-4" > "$1/size_effect.conf"
  for w in 24 48 96; do for s in 7 11; do
    mkdir -p "$1/w${w}_s$s/m_inf"
    sig=$(awk -v w="$w" -v d="$2" -v e="${3:-0}" -v s="$s" 'BEGIN { printf "%.17g", (d > 0 ? 8e6 / sqrt(1 + w / d) : 5e6) * (1 + (s == 7 ? e : -e)) }')
    printf "  sigma_NT_Pa %s\n  G_f_J_per_m2 60\n  brittleness_B 0.3\n" "$sig" > "$1/w${w}_s$s/m_inf/fjpost.txt"
    echo 100 > "$1/w${w}_s$s/m_inf/wall.txt"
  done; done
}
study soft 60
study flat 0
study noisy 60 0.02
bash "$ex/size_effect_summary.sh" soft "$build" flat > summary.txt 2>&1
bash "$ex/size_effect_summary.sh" noisy "$build" > noisy.txt 2>&1
row=$(grep "^| soft | 6 |" summary.txt)
echo "$row"
echo "$row" | awk -F'|' '{ split($4, b, " "); split($6, d, " ")
  exit !((b[1] - 8) ^ 2 < 1e-6 && (d[1] - 60) ^ 2 < 1e-4 && ($5 - 8 / 6.5) ^ 2 < 1e-6 && ($7 - 60) ^ 2 < 1e-4 && ($8 - 80.9) ^ 2 < 0.01 &&
    $10 + 0 == 23.0) }'
check $? "Bazant's law recovered: B' f_t 8 MPa, D_0 60 mm (its 95 % lower bound 60), B' 8 / 6.5, l_ch 80.9 mm, the drop 23.0 % if D_0 = l_ch"
row=$(grep "^| noisy | 6 |" noisy.txt)
echo "$row" | awk -F'|' '{ exit !($7 + 0 > 0 && $7 + 0 < 60) }'
check $? "packings 2 % apart: the lower bound of D_0 below the true 60 mm, above 0 ($row)"
grep -q "^| flat | 6 | 5.000 +- 0.000 | .* | inf (no size effect) | inf |" summary.txt
check $? "no size effect reported as such ($(grep '^| flat | 6' summary.txt))"
grep -q "^| soft | 48 | 2 | " summary.txt && grep -q "^| flat | 96 | 2 | 5.000 +- 0.000 |" summary.txt
check $? "per-width rows of both studies"
python3 "$here/lib/png_pixel.py" soft/sigma_size.png 0 0 > /dev/null
check $? "sigma_size.png is a whole PNG"
bash "$ex/ladder_beside.sh" beside "$build" brittle "$ex/ladder_results/ladder_runs.txt" again "$ex/ladder_results/ladder_runs.txt" > beside.txt 2>&1
grep -q "^| brittle | m = inf | 3330 | 1.330 | 5 | 4.69 +- 0.51 | -30.9 % +- 5.7 % |" beside.txt &&
  grep -q "^| brittle | m = inf | 6660 | .* | -8.5 % +- 5.1 % |" beside.txt && grep -q "^| again | m = inf | 13320 | .* | -7.7 % +- 4.6 % |" beside.txt &&
  python3 "$here/lib/png_pixel.py" beside/gf_beside.png 0 0 > /dev/null && python3 "$here/lib/png_pixel.py" beside/b_beside.png 0 0 > /dev/null
check $? "ladder_beside: the brittle ladder's changes per doubling as ladder_summary.sh, whole plots"
# an OUT that holds other *_mM.txt files (a ladder's ladder_runs_m3.txt beside): the same plots
mkdir -p beside2 && printf '# size D seed m\n1665 1.6757 7 3\n' > beside2/ladder_runs_m3.txt
bash "$ex/ladder_beside.sh" beside2 "$build" brittle "$ex/ladder_results/ladder_runs.txt" again "$ex/ladder_results/ladder_runs.txt" > /dev/null 2>&1
cmp -s beside/gf_beside.png beside2/gf_beside.png && cmp -s beside/b_beside.png beside2/b_beside.png
check $? "ladder_beside: other *_mM.txt files in OUT stay out of the plots"
[ "$fail" -eq 0 ] && echo "size effect: all checks passed" || echo "size effect: FAILED"
exit $fail
