#!/usr/bin/env bash
# Two WST resolution ladders side by side (examples/wst/README.md, "Softening ladder"): from each
# ladder's ladder_runs.txt (ladder_summary.sh), per material and size the mean and the standard
# deviation over the packings of G_f, B and sigma_NT, the standard error of the mean, and the change of
# the mean per doubling of the sphere count with its standard error (from the two means'
# standard errors); writes OUT/beside.md and the plots OUT/gf_beside.png, OUT/b_beside.png
# (G_f and B against the mean sphere diameter D, error bars one standard deviation).
# usage: ladder_beside.sh OUT BUILD_DIR NAME_A RUNS_A NAME_B RUNS_B
#   e.g. ladder_beside.sh out build brittle ladder_results/ladder_runs.txt softening ladder_out_soft/ladder_runs.txt
set -euo pipefail
[ $# -eq 6 ] || { echo "usage: ladder_beside.sh OUT BUILD_DIR NAME_A RUNS_A NAME_B RUNS_B" >&2; exit 2; }
out=$1 build=$2 name_a=$3 name_b=$5
[ -x "$build/fj_plot" ] || { echo "ladder_beside: BUILD_DIR '$build': no fj_plot in it" >&2; exit 2; }
for f in "$4" "$6"; do [ -s "$f" ] || { echo "ladder_beside: '$f': no such ladder_runs.txt" >&2; exit 2; }; done
mkdir -p "$out"
trap 'rm -f "$out"/beside.md.part' EXIT
# per ladder and material: size D n G_f sd_G B sd_B sigma_NT sd_s (ladder_runs.txt: size D seed m ... G_f $9 sigma_NT $10 B $11)
stats() {  # NAME RUNS: one table per material, NAME_mM.txt
  awk -v name="$1" -v out="$out" '!/^#/ { k = $4 SUBSEP $1; n[k]++; D[k] = $2; m[$4] = 1; s[$1] = 1
      g[k] += $9; gg[k] += $9 * $9; b[k] += $11; bb[k] += $11 * $11; t[k] += $10; tt[k] += $10 * $10 }
    function sd(x, xx, c) { return c > 1 ? sqrt((xx - x * x / c) / (c - 1) > 0 ? (xx - x * x / c) / (c - 1) : 0) : 0 }
    END { for (mm in m) { f = out "/" name "_m" mm ".txt"; printf "" > f
            for (z in s) { k = mm SUBSEP z; if (!n[k]) continue
              printf "%s %.6g %d %.6g %.6g %.6g %.6g %.6g %.6g\n", z, D[k], n[k], g[k] / n[k], sd(g[k], gg[k], n[k]),
                     b[k] / n[k], sd(b[k], bb[k], n[k]), t[k] / n[k] / 1e6, sd(t[k], tt[k], n[k]) / 1e6 | "sort -n > \"" f "\"" }
            close("sort -n > \"" f "\"") } }' "$2"
}
stats "$3" "$4"
stats "$5" "$6"
{
  echo "| ladder | material | spheres | D [mm] | packings | G_f [J/m^2] (mean +- sd) | G_f change per doubling (+- s.e.) | B (mean +- sd) | B change per doubling (+- s.e.) | sigma_NT [MPa] (mean +- sd) |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  for name in "$3" "$5"; do
    for f in "$out/${name}"_m*.txt; do
      [ -s "$f" ] || continue
      m=${f##*_m} m=${m%.txt}
      awk -v name="$name" -v m="$m" '{ # change per doubling r = Q2 / Q1 - 1; its s.e. from the means'"'"' s.e. (sd / sqrt n)
          g = $4; sg = $5 / sqrt($3); b = $6; sb = $7 / sqrt($3)
          cg = cb = ""
          if (NR > 1 && $1 == 2 * pn) {   # a standard error needs two packings on both sides
            known = $3 > 1 && pc > 1
            r = g / pg; cg = sprintf("%+.1f %%", 100 * (r - 1)) (known ? sprintf(" +- %.1f %%", 100 * r * sqrt((sg / g) ^ 2 + (psg / pg) ^ 2)) : " (one packing: no error)")
            r = b / pb; cb = sprintf("%+.1f %%", 100 * (r - 1)) (known ? sprintf(" +- %.1f %%", 100 * r * sqrt((sb / b) ^ 2 + (psb / pb) ^ 2)) : " (one packing: no error)") }
          sd = $3 > 1 ? " +- %.2f" : "%.0s (one)"
          printf "| %s | m = %s | %d | %.3f | %d | %.2f" sd " | %s | %.3f" ($3 > 1 ? " +- %.3f" : "%.0s (one)") " | %s | %.2f" sd " |\n", name, m, $1, $2, $3, g, $5, cg, b, $7, cb, $8, $9
          pn = $1; pc = $3; pg = g; psg = sg; pb = b; psb = sb }' "$f"
    done
  done
} > "$out/beside.md.part"
mv "$out/beside.md.part" "$out/beside.md"
cat "$out/beside.md"
plot() {  # OUT Y ERR YLABEL TITLE
  local tables=() labels=() f m
  for f in "$out/$name_a"_m*.txt "$out/$name_b"_m*.txt; do   # the two ladders' tables only (OUT may hold others)
    [ -e "$f" ] && [ "$(wc -l < "$f")" -ge 1 ] || continue
    m=${f##*_m} m=${m%.txt}
    tables+=("$f") labels+=(--label "$(basename "${f%_m*}"), m = $m")
  done
  local also=() p
  for p in "${tables[@]:1}"; do also+=(--also "$p"); done
  "$build/fj_plot" "${tables[0]}" "$out/$1" --x 2 --y "$2" --yerr "$3" "${also[@]}" "${labels[@]}" \
    --xlabel "mean sphere diameter D [mm]" --ylabel "$4" --title "$5" --legend top-left --headroom 0.45 > /dev/null
}
plot gf_beside.png 4 5 "G_f [J/m^2]" "WST fracture energy against sphere size (mean +- sd over packings)"
plot b_beside.png 6 7 "brittleness number B" "WST brittleness number against sphere size (mean +- sd over packings)"
echo "ladder_beside: wrote $out/beside.md, gf_beside.png, b_beside.png"
