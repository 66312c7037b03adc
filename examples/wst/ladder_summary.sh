#!/usr/bin/env bash
# Summary of a WST resolution ladder (ladder.sh): from every finished WST under OUT, per size and
# material the mean and standard deviation over the packings of F_H,max, G_f, sigma_NT and B (G_f
# up to the cut-off 0.15 F_H,max after the peak; G_f and B also with the cut-off 0.3), the change
# of the mean G_f per doubling of the sphere count, a straight-line fit of each quantity against
# the mean sphere diameter D over every run (Q = Q_0 + a D, the first-order discretisation error;
# Q_0 the extrapolation to D -> 0, with its standard error; over the finest sizes it fits: the
# coarsest dropped while a lack-of-fit F test against the packings' scatter gives p < 0.05), the cost in core-hours, and the plots
# of G_f and B against D with error bars (one standard deviation over the packings).
# Writes OUT/ladder_runs.txt, OUT/ladder_summary.md (also printed), OUT/gf_size.png, OUT/b_size.png.
# usage: ladder_summary.sh OUT BUILD_DIR
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: ladder_summary.sh OUT BUILD_DIR" >&2; exit 2; }
out=$1 build=$2
[ -d "$out" ] || { echo "ladder_summary: OUT '$out': no such directory" >&2; exit 2; }
[ -x "$build/fj_plot" ] || { echo "ladder_summary: BUILD_DIR '$build': no fj_plot in it" >&2; exit 2; }
cd "$out"
trap 'rm -f ladder_runs.txt.part ladder_summary.md.part' EXIT   # a stopped summary leaves no half-written file
value() { awk -v k="$2" '$1 == k { v = $2; exit } END { print v == "" ? "nan" : v }' "$1"; }   # nan: not there
# one row per finished run; D = 2 x the mean radius 0.665 mm x s, s = (3330 / N)^(1/3) (make_wst_specimen.sh)
{
  echo "# size D_mm seed m ranks wall_s steps F_H_max_N G_f_J_m2 sigma_NT_Pa B G_f_cut03 B_cut03 spread_over_Rb sigma0_Pa E_Pa f_t_Pa"
  for f in wst_*/seed_*_m*/m_*/fjpost_cut03.txt; do
    [ -e "$f" ] || continue
    d=${f%/fjpost_cut03.txt} n=${f%%/*} n=${n#wst_} r=${f#*/seed_} s=${r%%_m*} m=${d##*/m_}
    read -r ranks wall s0 e ft < "$d/ladder.txt"
    steps=$(awk '/^WST: stopped at step/ { gsub(/,/, "", $5); v = $5 } END { print v == "" ? "nan" : v }' "$d/summary.txt")
    echo "$n $(awk -v n="$n" 'BEGIN { printf "%.4f", 2 * 0.665 * (3330 / n) ^ (1 / 3) }') $s $m $ranks $wall $steps" \
      "$(value "$d/fjpost.txt" F_H_max_N) $(value "$d/fjpost.txt" G_f_J_per_m2) $(value "$d/fjpost.txt" sigma_NT_Pa)" \
      "$(value "$d/fjpost.txt" brittleness_B) $(value "$d/fjpost_cut03.txt" G_f_J_per_m2) $(value "$d/fjpost_cut03.txt" brittleness_B)" \
      "$(value "$d/fjpost.txt" crack_spread_over_bond_radius) $s0 $e $ft"
  done | sort -k4,4 -k1,1n -k3,3n
} > ladder_runs.txt.part && mv ladder_runs.txt.part ladder_runs.txt   # whole or absent
[ "$(grep -vc '^#' ladder_runs.txt)" -gt 0 ] || { echo "ladder_summary: no finished WST under $out" >&2; exit 1; }
# a run with a value missing is left out, with a warning (ladder_runs_incomplete.txt lists it)
awk '!/^#/ && (NF != 17 || /nan/)' ladder_runs.txt > ladder_runs_incomplete.txt
if [ -s ladder_runs_incomplete.txt ]; then
  awk '{ print "ladder_summary: left out (a value missing: " NF " of 17 fields, or nan): " $0 }' ladder_runs_incomplete.txt >&2
  awk '/^#/ || (NF == 17 && !/nan/)' ladder_runs.txt > ladder_runs.txt.part && mv ladder_runs.txt.part ladder_runs.txt
  [ "$(grep -vc '^#' ladder_runs.txt)" -gt 0 ] || { echo "ladder_summary: no whole WST under $out" >&2; exit 1; }
else rm -f ladder_runs_incomplete.txt; fi
# the runs of one size and material should share one calibrated material (a redone calibration mixes two)
awk '!/^#/ { k = $1 " m = " $4; if (k in s0 && s0[k] != $15) print "ladder_summary: warning: size " k ": runs with sigma_0 " s0[k] " and " $15 " (calibrated twice?)"; s0[k] = $15 }' ladder_runs.txt >&2

# calibration cost per size: the simulations' seconds in the logs times the ranks they ran on
# (cal_N/ranks.txt, written by ladder.sh; else the ranks of that size's first WST; else 1)
calib_core_h() {  # none yet (a calibration still making its specimen): 0
  local logs=(cal_"$1"/*/calibration.log)
  [ -e "${logs[0]}" ] || { printf "0.000"; return; }
  awk -v r="$2" '/ end$/ { for (i = 1; i < NF; ++i) if ($i == "seconds") t += $(i + 1) } END { printf "%.3f", t * r / 3600 }' "${logs[@]}"; }
calib_ranks() { cat "cal_$1/ranks.txt" 2> /dev/null || awk -v n="$1" '$1 == n { r = $5; exit } END { print r == "" ? 1 : r }' ladder_runs.txt; }
cal=""
for c in cal_*; do [ -d "$c" ] || continue; n=${c#cal_}; cal+="$n=$(calib_core_h "$n" "$(calib_ranks "$n")") "; done

rm -f size_m*.txt fit_m*.txt
awk -v cal="$cal" '
function add(k, q, x) { S[k, q] += x; SS[k, q] += x * x }
function mean(k, q) { return S[k, q] / N[k] }
function sd(k, q,   v) { v = (SS[k, q] - S[k, q]^2 / N[k]) / (N[k] - 1); return v > 0 ? sqrt(v) : 0 }   # N[k] >= 2
function pm(k, q, f, sc) { return N[k] < 2 ? sprintf(f " (one)", mean(k, q) * sc) : sprintf(f " +- " f, mean(k, q) * sc, sd(k, q) * sc) }
function fit_range(m, q, dmax,   i, n, nd, seen, sx, sy, sxx, sxy, xb, yb, a, b, sse, spe, r, ys, yn, d) {  # y = b + a x over the runs of m with D <= dmax
  n = nd = 0; sx = sy = sxx = sxy = sse = spe = 0
  for (i = 1; i <= R; ++i) if (rm[i] == m && rx[i] <= dmax) { n++; sx += rx[i]; sy += ry[i, q]; ys[rx[i]] += ry[i, q]; yn[rx[i]]++; if (!(rx[i] in seen)) { seen[rx[i]] = 1; nd++ } }
  FIT0 = "nan"; FITK = nd; FITN = n; FITP = "nan"
  if (nd < 3 || n < 4) return   # a trend needs three sizes and a residual at least
  xb = sx / n; yb = sy / n
  for (i = 1; i <= R; ++i) if (rm[i] == m && rx[i] <= dmax) { sxx += (rx[i] - xb)^2; sxy += (rx[i] - xb) * (ry[i, q] - yb) }
  a = sxy / sxx; b = yb - a * xb
  for (i = 1; i <= R; ++i) if (rm[i] == m && rx[i] <= dmax) { r = ry[i, q] - b - a * rx[i]; sse += r * r; d = ry[i, q] - ys[rx[i]] / yn[rx[i]]; spe += d * d }
  FIT0 = b; FITS = sqrt(sse / (n - 2) * (1 / n + xb^2 / sxx)); FITA = a; FITAS = sqrt(sse / (n - 2) / sxx)
  # lack of fit against the scatter of the packings (pure error): F = (SS_lof / (k - 2)) / (SS_pe / (n - k))
  if (n > nd && spe > 0) FITP = f_upper((sse - spe > 0 ? sse - spe : 0) / (nd - 2) / (spe / (n - nd)), nd - 2, n - nd)
  else if (n > nd) FITP = sse - spe > 1e-12 * (sse + 1e-300) ? 0 : 1
}
# the straight line over the finest sizes that it fits: the coarsest dropped while the lack of fit has p < 0.05
function fit(m, q,   j, nd, ds, i, t, seen) {
  nd = 0; for (i = 1; i <= R; ++i) if (rm[i] == m && !(rx[i] in seen)) { seen[rx[i]] = 1; ds[++nd] = rx[i] }
  for (i = 1; i <= nd; ++i) for (j = i + 1; j <= nd; ++j) if (ds[j] > ds[i]) { t = ds[i]; ds[i] = ds[j]; ds[j] = t }
  FITWHY = "fewer than 3 sizes or 4 runs"
  for (j = 1; j <= nd - 2; ++j) {
    fit_range(m, q, ds[j])
    if (FIT0 == "nan") return
    if (FITP == "nan" || FITP >= 0.05) { FITDMAX = ds[j]; return }
  }
  FIT0 = "nan"; FITWHY = "not straight in D over any 3 or more finest sizes (lack of fit p < 0.05)"
}
# upper tail of the F distribution, P(F > f) = I_x(d2 / 2, d1 / 2), x = d2 / (d2 + d1 f) (Numerical Recipes 6.4)
function f_upper(f, d1, d2) { return f <= 0 ? 1 : betai(d2 / 2, d1 / 2, d2 / (d2 + d1 * f)) }
function gammln(x,   t, ser, y, j, cof) {  # ln Gamma(x), Lanczos (Numerical Recipes 6.1)
  split("76.18009172947146 -86.50532032941677 24.01409824083091 -1.231739572450155 0.001208650973866179 -0.000005395239384953", cof, " ")
  y = x; t = x + 5.5; t -= (x + 0.5) * log(t); ser = 1.000000000190015
  for (j = 1; j <= 6; ++j) ser += cof[j] / ++y
  return -t + log(2.5066282746310005 * ser / x)
}
function betai(a, b, x,   bt) {  # regularised incomplete beta I_x(a, b)
  if (x <= 0) return 0; if (x >= 1) return 1
  bt = exp(gammln(a + b) - gammln(a) - gammln(b) + a * log(x) + b * log(1 - x))
  return x < (a + 1) / (a + b + 2) ? bt * betacf(a, b, x) / a : 1 - bt * betacf(b, a, 1 - x) / b
}
function betacf(a, b, x,   m, m2, aa, c, d, del, h) {  # its continued fraction (modified Lentz)
  c = 1; d = 1 - (a + b) * x / (a + 1); if (d * d < 1e-60) d = 1e-30; d = 1 / d; h = d
  for (m = 1; m <= 300; ++m) { m2 = 2 * m
    aa = m * (b - m) * x / ((a - 1 + m2) * (a + m2)); d = 1 + aa * d; if (d * d < 1e-60) d = 1e-30; c = 1 + aa / c; if (c * c < 1e-60) c = 1e-30; d = 1 / d; h *= d * c
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + 1 + m2)); d = 1 + aa * d; if (d * d < 1e-60) d = 1e-30; c = 1 + aa / c; if (c * c < 1e-60) c = 1e-30; d = 1 / d; del = d * c; h *= del
    if ((del - 1)^2 < 1e-24) break }
  return h
}
BEGIN { nq = split("F_H,max [N]|G_f [J/m^2]|sigma_NT [MPa]|B|G_f, cut-off 0.3 [J/m^2]|B, G_f cut-off 0.3", Q, "|"); split("8 9 10 11 12 13", col, " ")
  k = split(cal, w, " "); for (i = 1; i <= k; ++i) { split(w[i], p, "="); calh[p[1]] = p[2] } }
/^#/ { next }
{ key = $1 SUBSEP $4; if (!(key in N)) { N[key] = 0; sizes[$1] = $2; mats[$4] = 1 }
  N[key]++; for (q = 1; q <= nq; ++q) add(key, q, $(col[q]))
  coreh[key] += $6 * $5 / 3600; seeds[key] = seeds[key] (seeds[key] == "" ? "" : " ") $3
  R++; rx[R] = $2; rm[R] = $4; for (q = 1; q <= nq; ++q) ry[R, q] = $(col[q]) }
END {
  ns = 0; for (s in sizes) list[++ns] = s + 0
  for (i = 1; i <= ns; ++i) for (j = i + 1; j <= ns; ++j) if (list[j] < list[i]) { t = list[i]; list[i] = list[j]; list[j] = t }
  split("inf 3", order, " ")
  print "## Per size (mean +- standard deviation over the packings; D = mean sphere diameter)\n"
  print "| material | spheres | D [mm] | packings | F_H,max [N] | G_f [J/m^2] | sigma_NT [MPa] | B | G_f, cut-off 0.3 [J/m^2] | B, cut-off 0.3 | G_f change per doubling from the size before (+- standard error over the packings) | WST core-hours (mean per run) | calibration core-hours |"
  print "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  for (o = 1; o <= 2; ++o) { m = order[o]; if (!(m in mats)) continue
    prev = ""; nsm = 0
    for (i = 1; i <= ns; ++i) { key = list[i] SUBSEP m; if (!(key in N)) continue
      ch = ""
      if (prev != "") { from[m, nsm] = prevn; step[m, nsm] = "nan"; ch = "- (a mean G_f <= 0)" }
      if (prev != "" && prev > 0 && mean(key, 2) > 0) {  # per doubling: (ratio of the means)^(ln 2 / ln of the count ratio) - 1
        e = log(2) / log(list[i] / prevn)
        step[m, nsm] = (mean(key, 2) / prev) ^ e - 1
        ch = sprintf("%+.1f %%", 100 * step[m, nsm])
        # its standard error from the spread over the packings: (1 + change) e sqrt(se_i^2 / G_i^2 + se_p^2 / G_p^2), se = sd / sqrt(n)
        if (N[key] >= 2 && prevN >= 2)
          ch = ch sprintf(" +- %.1f %%", 100 * (1 + step[m, nsm]) * e * sqrt(sd(key, 2)^2 / N[key] / mean(key, 2)^2 + prevsd^2 / prevN / prev^2)) }
      prev = mean(key, 2); prevn = list[i]; prevN = N[key]; prevsd = N[key] >= 2 ? sd(key, 2) : 0; nsm++; nsizes[m] = nsm
      printf "| %s | %d | %.3f | %d (%s) | %s | %s | %s | %s | %s | %s | %s | %.3f (%.3f) | %s |\n",
        m == "inf" ? "m = inf (MgO-like)" : "m = 3 (MH15-like)", list[i], sizes[list[i]], N[key], seeds[key],
        pm(key, 1, "%.1f", 1), pm(key, 2, "%.2f", 1), pm(key, 3, "%.2f", 1e-6), pm(key, 4, "%.2f", 1), pm(key, 5, "%.2f", 1), pm(key, 6, "%.2f", 1),
        ch, coreh[key], coreh[key] / N[key], calh[list[i]] == "" ? "-" : calh[list[i]]
      # plot table: D, packings, G_f mean, sd, B mean, sd (sd 0 with one packing: no bar)
      printf "%s %s %.6g %.6g %.6g %.6g\n", sizes[list[i]], N[key], mean(key, 2), N[key] < 2 ? 0 : sd(key, 2), mean(key, 4), N[key] < 2 ? 0 : sd(key, 4) > ("size_m" m ".txt")
    }
  }
  print ""
  for (o = 1; o <= 2; ++o) { m = order[o]; if (!(m in mats)) continue
    if (nsizes[m] < 2) { printf "G_f, m = %s: one size only\n", m; continue }
    # the smallest size from which every further doubling moves G_f by less than 5 %
    at = ""; for (j = nsizes[m] - 1; j >= 1; --j) { if (step[m, j] == "nan") break; c = step[m, j] < 0 ? -step[m, j] : step[m, j]; if (c >= 0.05) break; at = from[m, j] }
    printf "G_f, m = %s: %s\n", m, at == "" ? "moves by 5 % or more per doubling at the last step: not converged within these sizes" : "every doubling from " at " spheres on moves it by less than 5 %"
  }
  print "\n## Straight line against the sphere diameter, Q = Q_0 + a D (Q_0: extrapolated to D -> 0; +- one standard error), over the finest sizes it fits\n"
  print "(the coarsest size is dropped while the line misses the means by more than the packings scatter: lack-of-fit F test, p < 0.05)\n"
  print "| material | quantity | Q_0 | a [per mm] | slope / its standard error | runs | sizes (spheres) used | lack of fit p |"
  print "| --- | --- | --- | --- | --- | --- | --- | --- |"
  for (o = 1; o <= 2; ++o) { m = order[o]; if (!(m in mats)) continue
    nr = 0; for (i = 1; i <= R; ++i) if (rm[i] == m) nr++
    for (q = 1; q <= nq; ++q) { fit(m, q)
      sc = q == 3 ? 1e-6 : 1
      if (FIT0 == "nan") { printf "| m = %s | %s | - (%s) | - | - | %d | - | - |\n", m, Q[q], FITWHY, nr; continue }
      used = ""; for (i = ns; i >= 1; --i) if (sizes[list[i]] <= FITDMAX && (list[i] SUBSEP m) in N) used = list[i] (used == "" ? "" : ", ") used
      printf "| m = %s | %s | %.3g +- %.2g | %.3g +- %.2g | %s | %d | %s | %s |\n", m, Q[q], FIT0 * sc, FITS * sc, FITA * sc, FITAS * sc,
        (FITAS > 0 ? sprintf("%.1f", FITA / FITAS) : "- (no residual)"), FITN, used, FITP == "nan" ? "- (one packing per size)" : sprintf("%.2g", FITP)
      # the fit line from D = 0 to the largest D it used, in the columns of size_m*.txt (G_f in 3, B in 5)
      if (q == 2) printf "0 0 %.6g 0 0 0\n%.6g 0 %.6g 0 0 0\n", FIT0, FITDMAX, FIT0 + FITA * FITDMAX > ("fit_m" m "_q" q ".txt")
      if (q == 4) printf "0 0 0 0 %.6g 0\n%.6g 0 0 0 %.6g 0\n", FIT0, FITDMAX, FIT0 + FITA * FITDMAX > ("fit_m" m "_q" q ".txt")
    }
  }
}' ladder_runs.txt > ladder_summary.md.part
mv ladder_summary.md.part ladder_summary.md
cat ladder_summary.md
plot() {  # OUT Y-COLUMN ERR-COLUMN FIT-Q YLABEL TITLE
  local tables=() labels=() fits=() m nofit=0
  for m in inf 3; do
    [ -s "size_m$m.txt" ] && [ "$(wc -l < "size_m$m.txt")" -ge 2 ] || continue
    tables+=("size_m$m.txt") labels+=(--label "$([ $m = inf ] && echo "m = inf (MgO-like)" || echo "m = 3 (MH15-like)")")
    if [ -s "fit_m${m}_q$4.txt" ]; then fits+=(--dashed "fit_m${m}_q$4.txt"); else nofit=1; fi
  done
  [ ${#tables[@]} -gt 0 ] || { echo "ladder_summary: $1: no material with two sizes yet" >&2; return 0; }
  [ "$nofit" -eq 0 ] || fits=()   # fj_plot colours a dashed line as the curve of its rank: all or none
  local also=() p
  for p in "${tables[@]:1}"; do also+=(--also "$p"); done
  for p in "${fits[@]}"; do [ "$p" = --dashed ] || labels+=(--label "straight-line fit, $(echo "$p" | sed 's/fit_m\(.*\)_q.*/m = \1/')"); done
  "$build/fj_plot" "${tables[0]}" "$1" --x 1 --y "$2" --yerr "$3" "${also[@]}" "${fits[@]}" "${labels[@]}" \
    --xlabel "mean sphere diameter D [mm]" --ylabel "$5" --title "$6" --legend top-left --headroom 0.45
}
plot gf_size.png 3 4 2 "G_f [J/m^2]" "WST fracture energy against sphere size (mean +- sd over packings)"
plot b_size.png 5 6 4 "brittleness number B" "WST brittleness number against sphere size (mean +- sd over packings)"
echo "ladder_summary: wrote $out/ladder_summary.md, ladder_runs.txt, gf_size.png, b_size.png"
