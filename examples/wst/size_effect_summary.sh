#!/usr/bin/env bash
# Summary of a WST size-effect study (size_effect.sh): per width W the mean and standard deviation
# over the packings of sigma_NT, G_f and B; the least-squares fit of Bazant's size-effect law
# sigma_N = B' f_t / sqrt(1 + D / D_0) over every run, D = W, written as the straight line
# 1 / sigma_N^2 = a + c D (a = 1 / (B' f_t)^2, c = a / D_0): B' f_t = a^(-1/2), D_0 = a / c, each with
# its standard error (first-order propagation of the line's); the one-sided 95 % lower bound of D_0
# (Fieller's interval of the ratio c / a with t_0.95(n - 2): its upper end), which is what runs all
# below D_0 can tell; D_0 beside l_ch = E G_f / f_t^2
# (G_f the mean over every run, E and f_t of the study's material) and the drop of sigma_N from the
# smallest to the largest W that the law predicts for D_0 = l_ch (can the widths run show it). A second study (OTHER, e.g.
# the brittle one) is fitted and plotted beside. Writes OUT/size_effect.md, OUT/size_effect_runs.txt,
# OUT/sigma_size.png (sigma_NT against D, error bars one standard deviation, the fitted laws dashed).
# usage: size_effect_summary.sh OUT BUILD_DIR [OTHER_OUT]
set -euo pipefail
[ $# -eq 2 ] || [ $# -eq 3 ] || { echo "usage: size_effect_summary.sh OUT BUILD_DIR [OTHER_OUT]" >&2; exit 2; }
build=$2
[ -x "$build/fj_plot" ] || { echo "size_effect_summary: BUILD_DIR '$build': no fj_plot in it" >&2; exit 2; }
value() { awk -v k="$2" '$1 == k { v = $2; exit } END { print v == "" ? "nan" : v }' "$1"; }
runs() {  # OUT: "W seed sigma_NT G_f B wall" per finished WST
  local f d w s
  for f in "$1"/w*_s*/m_inf/fjpost.txt; do
    [ -e "$f" ] || continue
    d=${f%/m_inf/fjpost.txt} w=${d##*/w} s=${w#*_s} w=${w%_s*}
    echo "$w $s $(value "$f" sigma_NT_Pa) $(value "$f" G_f_J_per_m2) $(value "$f" brittleness_B) $(cat "${f%/fjpost.txt}/wall.txt" 2> /dev/null || echo nan)"
  done | sort -n -k1,1 -k2,2
}
fit() {  # RUNS_FILE CONF_FILE NAME: the table rows and OUT/NAME_fit.txt (the law from D = 0 to 1.2 max D)
  awk -v name="$3" -v conf="$(cat "$2")" -v fitfile="$4" '
    BEGIN { k = split(conf, c, " "); for (i = 1; i < k; i += 2) p[c[i]] = c[i + 1] }
    $3 == "nan" { next }
    { n++; x[n] = $1; y[n] = 1 / ($3 * $3); G += $4; if ($1 > dmax) dmax = $1; if (n == 1 || $1 < dmin) dmin = $1 }
    function t95(df) {  # one-sided 95 % quantile of Student t (the table value at or below df: conservative)
      if (df >= 30) return 1.697; if (df >= 20) return 1.725; if (df >= 15) return 1.753; if (df >= 12) return 1.782
      if (df >= 10) return 1.812; split("6.314 2.920 2.353 2.132 2.015 1.943 1.895 1.860 1.833", q, " "); return q[df] + 0 }
    END {
      if (n < 3) { printf "| %s | %d runs: no fit (three at least) | | | | | | |\n", name, n; exit }
      for (i = 1; i <= n; ++i) { sx += x[i]; sy += y[i] }
      mx = sx / n; my = sy / n
      for (i = 1; i <= n; ++i) { sxx += (x[i] - mx) ^ 2; sxy += (x[i] - mx) * (y[i] - my) }
      cc = sxy / sxx; a = my - cc * mx
      for (i = 1; i <= n; ++i) rss += (y[i] - a - cc * x[i]) ^ 2
      s2 = n > 2 ? rss / (n - 2) : 0
      vc = s2 / sxx; va = s2 * (1 / n + mx * mx / sxx); cov = -mx * s2 / sxx
      Gf = G / n; E = p["E"]; ft = p["ft"]; lch = E * Gf / (ft * ft) * 1e3
      drop = 100 * (1 - sqrt((1 + dmin / lch) / (1 + dmax / lch)))
      if (a <= 0) { printf "| %s | %d | 1 / sigma_N^2 line meets D = 0 at %.3g: Bazant'"'"'s law does not fit | | | | %.1f | | %.1f %% |\n", name, n, a, lch, drop; exit }
      bft = 1 / sqrt(a); sbft = 0.5 * a ^ -1.5 * sqrt(va)
      if (cc <= 0) D0 = "inf (no size effect)"
      else { d0 = a / cc; sd0 = d0 * sqrt(va / (a * a) + vc / (cc * cc) - 2 * cov / (a * cc)); D0 = sprintf("%.3g +- %.2g", d0, sd0) }
      # Fieller: q = c / a with (c - q a)^2 <= t^2 (vc - 2 q cov + q^2 va); its upper end q_up, D_0 >= 1 / q_up
      t2 = t95(n - 2) ^ 2; qa = a * a - t2 * va; qb = a * cc - t2 * cov; qc = cc * cc - t2 * vc; disc = qb * qb - qa * qc
      if (qa > 0 && disc >= 0) { qup = (qb + sqrt(disc)) / qa; low = qup > 0 ? sprintf("%.3g", 1 / qup) : "inf" }
      else low = "0 (a not resolved)"
      printf "| %s | %d | %.3f +- %.3f | %.3f | %s | %s | %.1f | %s | %.1f %% |\n", name, n, bft / 1e6, sbft / 1e6, bft / ft, D0, low, lch,
             (cc > 0 ? sprintf("%.2f", d0 / lch) : "-"), drop
      if (fitfile != "") for (i = 0; i <= 40; ++i) { D = 1.2 * dmax * (0.05 + 0.95 * i / 40); printf "%.6g %.6g 0\n", D, (cc > 0 ? bft / sqrt(1 + D / d0) : bft) / 1e6 > fitfile }
    }' "$1"
}
per_width() {  # RUNS_FILE NAME -> rows; OUT/NAME_w.txt: W mean sd (MPa)
  awk -v name="$2" -v tab="$3" '$3 != "nan" { n[$1]++; s[$1] += $3; ss[$1] += $3 * $3; g[$1] += $4; b[$1] += $5; t[$1] += $6 }
    END { for (w in n) { m = s[w] / n[w]; v = n[w] > 1 ? (ss[w] - s[w] * s[w] / n[w]) / (n[w] - 1) : 0; sd = sqrt(v > 0 ? v : 0)
            printf "%s %.6g %.6g %d %.6g %.6g %.1f\n", w, m / 1e6, sd / 1e6, n[w], g[w] / n[w], b[w] / n[w], t[w] / n[w] } }' "$1" |
    sort -n > "$3"
  awk -v name="$2" '{ printf "| %s | %s | %d | %.3f +- %.3f | %.2f | %.3f | %.0f |\n", name, $1, $4, $2, $3, $5, $6, $7 }' "$3"
}
studies=("$1")
[ $# -eq 3 ] && studies+=("$3")
{
  echo "| study | W [mm] | packings | sigma_NT [MPa] (mean +- sd) | G_f [J/m^2] | B | WST wall [s] (mean) |"
  echo "| --- | --- | --- | --- | --- | --- | --- |"
  for o in "${studies[@]}"; do
    runs "$o" > "$1/$(basename "$o")_runs.txt.part" && mv "$1/$(basename "$o")_runs.txt.part" "$1/$(basename "$o")_runs.txt"
    per_width "$1/$(basename "$o")_runs.txt" "$(basename "$o")" "$1/$(basename "$o")_w.txt"
  done
  echo
  echo "Bazant's size-effect law sigma_N = B' f_t / sqrt(1 + D / D_0), D = W, fitted as 1 / sigma_N^2 = a + c D over every run (+- one standard error):"
  echo
  echo "| study | runs | B' f_t [MPa] | B' | D_0 [mm] | D_0, 95 % lower bound [mm] | l_ch = E G_f / f_t^2 [mm] | D_0 / l_ch | drop of sigma_N over the widths if D_0 = l_ch |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  for o in "${studies[@]}"; do
    rm -f "$1/$(basename "$o")_fit.txt"
    fit "$1/$(basename "$o")_runs.txt" "$o/size_effect.conf" "$(basename "$o")" "$1/$(basename "$o")_fit.txt"
  done
} > "$1/size_effect.md.part"
mv "$1/size_effect.md.part" "$1/size_effect.md"
cat "$1/size_effect.md"
tables=() labels=() dashed=()
for o in "${studies[@]}"; do
  b=$(basename "$o")
  [ -s "$1/${b}_w.txt" ] && tables+=("$1/${b}_w.txt") labels+=(--label "$b")
done
for o in "${studies[@]}"; do
  b=$(basename "$o")
  [ -s "$1/${b}_fit.txt" ] && dashed+=(--dashed "$1/${b}_fit.txt") labels+=(--label "Bazant fit, $b")
done
if [ ${#tables[@]} -gt 0 ]; then
  also=()
  for t in "${tables[@]:1}"; do also+=(--also "$t"); done
  [ ${#dashed[@]} -eq $((2 * ${#tables[@]})) ] || { dashed=(); labels=(); for t in "${tables[@]}"; do labels+=(--label "$(basename "${t%_w.txt}")"); done; }
  "$build/fj_plot" "${tables[0]}" "$1/sigma_size.png" --x 1 --y 2 --yerr 3 "${also[@]}" "${dashed[@]}" "${labels[@]}" \
    --xlabel "specimen width W = D [mm]" --ylabel "sigma_NT [MPa]" --title "WST size effect (mean +- sd over packings)" \
    --legend top-right --headroom 0.3 > /dev/null
  echo "size_effect_summary: wrote $1/size_effect.md, sigma_size.png"
fi
