#!/usr/bin/env bash
# Cooling damage and dilatometry of a periodic glass / alumina cell (issue 15; README.md here).
# One fj_pack periodic cell with FCC alumina-like inclusions; bonds installed at the sintering
# temperature; cooled to room temperature at a stress-free box (in.cool), case A (matrix expands
# more than the inclusions) and case B (less); per temperature step the element failures by phase
# pair (1-1 matrix, 1-2 interface, 2-2 inclusion) and mode from a bond dump; the apparent E and nu
# before and after cooling (normal probes, fjpost); with FJ_CYCLE 1 a heating-cooling cycle of the
# damaged cell (fjpost thermal: alpha(T), loop area, damage against T, PNGs).
# usage: examples/thermal/run.sh [ranks per case]
#   FJ_BUILD     build directory                                    [examples/../build]
#   FJ_COUNT     spheres in the cell                                [3000]
#   FJ_SEED      packing seed                                       [3]
#   FJ_FRACTION  inclusion volume fraction (4 FCC inclusions)       [0.25]
#   FJ_CASES     cases to run (A, B)                                ["A B"]
#   FJ_DTSTEP    temperature step [K]                               [100]
#   FJ_RAMP      time steps over which each temperature step is ramped [500]
#   FJ_CYCLE     1: also the dilatometry cycle                      [1]
#   FJ_TREF      sintering (reference) temperature [K]              [1500]
#   FJ_TLOW      room temperature [K]                               [300]
#   FJ_TENSION   1: then uniaxial tension along z (in.cool, step 5)   [0]
#   FJ_VARS      more -var pairs for in.cool (e.g. "-var ten1 50e6") [""]
# cases: A (alpha matrix 9.0e-6 > inclusion 8.0e-6), B (3.3e-6 < 8.0e-6); U, U5, U3: the same cell
# not cooled (undamaged at T_ref) with uniform or Weibull m = 5, 3 local tensile strengths
#   FJ_OUT       output directory (replaced whole at the end)       [examples/thermal/out]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/checks.sh" thermal   # every input checked before any work: exit 2
[ $# -le 1 ] || refuse "$# arguments: allowed at most one (ranks per case)"
np=${1:-1}
need_ranks "$np"
build=$(need_build "${FJ_BUILD:-$here/../../build}" liggghts-fj fj_pack fjpost fj_plot) || exit 2
count=${FJ_COUNT:-3000} seed=${FJ_SEED:-3} fraction=${FJ_FRACTION:-0.25}
cases=${FJ_CASES:-A B} dtstep=${FJ_DTSTEP:-100} ramp=${FJ_RAMP:-500} cycle=${FJ_CYCLE:-1}
tref=${FJ_TREF:-1500} tlow=${FJ_TLOW:-300} extra=${FJ_VARS:-} tension=${FJ_TENSION:-0}
need_int FJ_COUNT "$count" 100 5000000 spheres
need_int FJ_SEED "$seed" 0
need_number FJ_FRACTION "$fraction" 0 0.74048 "(FCC inclusions)"
need_words FJ_CASES "$cases" A B U U5 U3
need_number FJ_TREF "$tref" 0 1e4 K "(]"
need_number FJ_TLOW "$tlow" 0 "$tref" "K (below FJ_TREF)"
need_number FJ_DTSTEP "$dtstep" 0 "$(awk -v a="$tref" -v b="$tlow" 'BEGIN { print a - b }')" "K (at most FJ_TREF - FJ_TLOW)" "(]"
need_int FJ_RAMP "$ramp" 1 100000000 "time steps"
need_word FJ_CYCLE "$cycle" 0 1
need_word FJ_TENSION "$tension" 0 1
# FJ_VARS: whole "-var NAME VALUE" triples for in.cool
read -ra extra_words <<< "$extra"
for ((i = 0; i < ${#extra_words[@]}; i += 3)); do
  [ "${extra_words[i]}" = -var ] && [[ ${extra_words[i + 1]:-} =~ ^[A-Za-z_][A-Za-z0-9_]*$ ]] && [ -n "${extra_words[i + 2]:-}" ] ||
    refuse "FJ_VARS '$extra': allowed '-var NAME VALUE' triples (e.g. \"-var ten1 50e6\")"
done
need_progress
out=${FJ_OUT:-$here/out} name=thermal
need_out FJ_OUT "$out"
[ "${FJ_CHECK_ONLY:-0}" = 0 ] || exit 0   # FJ_CHECK_ONLY=1: the checks alone (ladders check every entry first)
jobs=$(( $(nproc) / np > 0 ? $(nproc) / np : 1 ))
source "$here/../common/workdir.sh"   # work directory, Open MPI settings, finish_run, run_cases
source "$here/../common/progress.sh"  # progress lines on stderr while a case runs (FJ_PROGRESS seconds)
start=$(date +%s)
"$build/fj_pack" cell.data --count "$count" --phi 0.63 --periodic xyz --seed "$seed" --gap 1e-4 \
  --inclusions "$fraction" | grep -v wrote | tee pack.txt | sed 's/^/  /'
# glass and alumina flat joints as calibrated in examples/homogenisation (E 78 / 340 GPa, nu 0.206 / 0.240);
# interface bonds: the two halves in series
E1=128.71e9 K1=4.72 E2=646.97e9 K2=8.0
read -r E12 K12 < <(awk -v e1="$E1" -v k1="$K1" -v e2="$E2" -v k2="$K2" 'BEGIN {
  e = 2 * e1 * e2 / (e1 + e2); s1 = e1 / k1; s2 = e2 / k2; s = 2 * s1 * s2 / (s1 + s2); printf "%.10g %.10g\n", e, e / s }')
R=$(awk '/FCC inclusions of radius/ { for (i = 1; i <= NF; i++) if ($i == "radius") print $(i + 1) }' pack.txt)
L0=$(awk '/ xlo xhi/ { print $2 - $1 }' cell.data)
fs=$(awk '/inclusion volume fraction/ { for (i = 1; i <= NF; i++) if ($i == "fraction") print $(i + 1) }' pack.txt)
# expansion coefficients [1/K]: matrix, inclusion (README.md: sources)
alphas() { case $1 in A | U*) echo "9.0e-6 8.0e-6" ;; B) echo "3.3e-6 8.0e-6" ;; *) echo "thermal: unknown case $1" >&2; return 1 ;; esac; }
casevars() { case $1 in U) echo "-var cool 0" ;; U5) echo "-var cool 0 -var wm 5" ;; U3) echo "-var cool 0 -var wm 3" ;; esac; }

# thermal series from the deck's raw rows and the bond dumps (one per row, in order)
series() {  # raw dump... > series
  awk 'FNR == 1 { f++ }
    f == 1 && !/^#/ { n++; row[n] = $0; next }
    f > 1 && /^ITEM: ENTRIES/ { inb = 1; next }
    f > 1 && /^ITEM:/ { inb = 0; next }
    f > 1 && inb && NF == 4 { p = ($1 == 1 && $2 == 1) ? 1 : (($1 == 2 && $2 == 2) ? 3 : 2); t[f - 1, p] += $3; s[f - 1, p] += $4 }
    END {
      print "# thermal step temperature strain failed_elements failed_tension failed_shear matrix_tension matrix_shear interface_tension interface_shear inclusion_tension inclusion_shear s_mean s_max relax_steps corrections"
      for (i = 1; i <= n; i++) {
        split(row[i], r, " ")
        printf "%s %s %s %d %d %d", r[1], r[2], r[3], r[9] + r[10], r[9], r[10]
        for (p = 1; p <= 3; p++) printf " %d %d", t[i, p], s[i, p]
        printf " %s %s %s %s\n", r[7], r[8], r[12], r[14]
      }
    }' "$@"
}
# where and how the cooled cell cracked: per phase pair and shell r/R around the nearest inclusion
# centre (FCC sites of the periodic box, fj_pack --inclusions), the failed elements and their mean
# |cos| between the bond normal and the radial direction (weighted by failed elements; 0.5 for random
# orientations: < 0.5 = crack planes containing the radius, radial cracks; > 0.5 = crack planes
# facing the inclusion, debonding and circumferential cracks)
crackmap() {  # dump R_ref > table
  awk -v R0="$2" '
    /^ITEM: BOX BOUNDS/ { getline; split($0, b, " "); L = b[2] - b[1]; getline; getline; next }
    /^ITEM: ENTRIES/ { on = 1; next }
    /^ITEM:/ { on = 0; next }
    on && NF >= 13 && ($8 + $9) > 0 {
      split("0 0 0 0.5 0.5 0 0.5 0 0.5 0 0.5 0.5", s, " "); best = 1e30
      for (i = 0; i < 4; i++) { d2 = 0
        for (k = 1; k <= 3; k++) { d = $k - b[1] - s[3 * i + k] * L; d -= L * int(d / L + (d > 0 ? 0.5 : -0.5)); v[k] = d; d2 += d * d }
        if (d2 < best) { best = d2; for (k = 1; k <= 3; k++) w[k] = v[k] } }
      r = sqrt(best); c = (r > 0) ? ($4 * w[1] + $5 * w[2] + $6 * w[3]) / r : 0; if (c < 0) c = -c
      x = r / (R0 * L / L0); sh = (x < 0.8) ? 1 : (x < 1.2) ? 2 : (x < 1.6) ? 3 : 4
      p = ($12 == 1 && $13 == 1) ? "matrix" : ($12 == 2 && $13 == 2) ? "inclusion" : "interface"
      f = $8 + $9; n[p, sh] += f; cs[p, sh] += f * c; nb[p, sh]++; tot[p] += f; ct[p] += f * c; bt[p]++ }
    END {
      print "| phase pair | failed bonds | failed elements | mean cos | r/R < 0.8 | 0.8-1.2 | 1.2-1.6 | > 1.6 |"
      print "| --- | --- | --- | --- | --- | --- | --- | --- |"
      split("matrix interface inclusion", P, " ")
      for (j = 1; j <= 3; j++) { p = P[j]; printf "| %s | %d | %d | %s |", p, bt[p], tot[p], tot[p] ? sprintf("%.3f", ct[p] / tot[p]) : "-"
        for (sh = 1; sh <= 4; sh++) printf " %s |", n[p, sh] ? sprintf("%d (%.2f)", n[p, sh], cs[p, sh] / n[p, sh]) : "0"
        printf "\n" } }' L0="$3" "$1"
}
fjpost_probe() {  # probe_file -> "E nu"
  "$build/fjpost" "$1" --out "${1%.txt}.fjpost" --no-png > "${1%.txt}.fjpost.txt"
  awk '$1 == "E_mean_Pa" { e = $2 } $1 == "nu_mean" { n = $2 } END { print e, n }' "${1%.txt}.fjpost.txt"
}

# progress lines per phase of a case, each on its series, on one rhythm from the case's start: the
# cooling (temperature along T_ref -> T_low), then the probes at T_low and, with the cycle, the
# cycle (along T_low -> T_ref -> T_low); a phase's watcher stops when the next one's series starts
watch_phases() {  # LABEL PID
  progress_origin=$(date +%s)
  local after="then the probes at $tlow K"
  [ "$cycle" = 1 ] && after="$after and the cycle"
  progress_start "$1, cooling" cool_raw.txt temperature "$tref:$tlow" failed_tension 1 elements "$after"
  [ "$cycle" = 1 ] || return 0
  progress_wait_for dil_raw.txt "$2"; progress_stop
  progress_start "$1, cycle" dil_raw.txt temperature "$tlow:$tref:$tlow" failed_tension 1 elements "then the probes again"
}

one() {  # case
  local c=$1 a1 a2 t0 run progress_origin
  read -r a1 a2 < <(alphas "$c")
  mkdir -p "case_$c" && cd "case_$c"
  t0=$(date +%s.%N)
  # shellcheck disable=SC2086
  mpirun -np "$np" "$build/liggghts-fj" -log log -echo none -var data ../cell.data -var E1 "$E1" -var K1 "$K1" \
    -var E2 "$E2" -var K2 "$K2" -var E12 "$E12" -var K12 "$K12" -var alpha1 "$a1" -var alpha2 "$a2" \
    -var alpha0 "$(awk -v a="$a1" -v b="$a2" -v f="$fs" 'BEGIN { print (1 - f) * a + f * b }')" \
    -var tref "$tref" -var tlow "$tlow" -var dTstep "$dtstep" -var ramp "$ramp" -var cycle "$cycle" -var tension "$tension" $(casevars "$c") $extra \
    -in "$here/in.cool" > screen 2>&1 & run=$!
  watch_phases "thermal case $c" "$run"
  wait "$run" || { progress_stop; tail -n 15 screen >&2; echo "thermal: case $c failed" >&2; return 1; }
  progress_stop
  awk -v s="$t0" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f\n", e - s }' > wall.txt
  local nst n i title
  rm -f screen && gzip -9f log   # screen = log; the log kept compressed
  if [ -f tension_series.txt ]; then
    "$build/fjpost" tension_series.txt --out tension.fjpost > tension.fjpost.txt || echo "thermal: fjpost on the tension series of case $c failed" >&2
  fi
  if [ ! -f cool_raw.txt ]; then cd .. && return 0; fi
  nst=$(awk 'END { print NR - 2 }' cool_raw.txt)
  series cool_raw.txt $(for ((i = 0; i <= nst; i++)); do echo "bd_1_$i.dump"; done) > cool_series.txt
  title="case $c"
  "$build/fjpost" cool_series.txt --out cool.fjpost --alpha-window $((2 * dtstep)) --title "$title, cooled $tref -> $tlow K" > cool.fjpost.txt
  if [ "$cycle" = 1 ]; then
    n=$(awk 'END { print NR - 2 }' dil_raw.txt) nst=$((n / 2))
    series dil_raw.txt $(for ((i = 0; i <= nst; i++)); do echo "bd_2_$i.dump"; done) \
      $(for ((i = 1; i <= nst; i++)); do echo "bd_3_$i.dump"; done) > dil_series.txt
    "$build/fjpost" dil_series.txt --out dil.fjpost --alpha-window $((2 * dtstep)) --title "$title, cycle $tlow -> $tref -> $tlow K" > dil.fjpost.txt
  fi
  crackmap cracks_cooled.dump "$R" "$L0" > cracks_by_shell.md || echo "thermal: crack map of case $c failed" >&2
  gzip -9f cracks_cooled.dump
  for p in probe_*.txt; do echo "${p%.txt} $(fjpost_probe "$p")"; done > elastic.txt
  # failures by phase pair against temperature (first cooling)
  for k in 7:matrix_tension 8:matrix_shear 9:interface_tension 10:interface_shear 11:inclusion_tension 12:inclusion_shear; do
    awk -v k="${k%%:*}" '!/^#/ { print $2, $k }' cool_series.txt > "pair_${k#*:}.txt"
  done
  "$build/fj_plot" pair_matrix_tension.txt failures_T.png --x 1 --y 2 --also pair_matrix_shear.txt --also pair_interface_tension.txt \
    --also pair_interface_shear.txt --also pair_inclusion_tension.txt --also pair_inclusion_shear.txt \
    --label "matrix, tension" --label "matrix, shear" --label "interface, tension" --label "interface, shear" \
    --label "inclusion, tension" --label "inclusion, shear" --xlabel "temperature [K]" --ylabel "failed elements" \
    --title "$title (alpha matrix $a1, inclusion $a2 /K), cooled $tref -> $tlow K" --headroom 0.9 > /dev/null
  mv "bd_1_$(awk 'END { print NR - 2 }' cool_raw.txt).dump" bonds_cooled.dump && rm -f bd_*.dump   # kept: the cooled cell's bonds
  cd ..
}
run_cases one $cases

# summary table
{
  echo "| case | alpha matrix, inclusion [1/K] | failed elements after cooling: matrix t / s | interface t / s | inclusion t / s | all | intact bonds | E before [GPa] | nu before | E after [GPa] | nu after | alpha* cooling [1e-6/K] | run [s] |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  for c in $cases; do
    [ -f "case_$c/cool_series.txt" ] || continue
    read -r a1 a2 < <(alphas "$c")
    awk -v c="$c" -v a="$a1, $a2" -v w="$(cat "case_$c/wall.txt")" -v el="$(awk '$1 == "probe_before" { b = $2 " " $3 } $1 == "probe_after" { a = $2 " " $3 } END { print b, a }' "case_$c/elastic.txt")" \
      -v ib="$(awk 'END { print $11 }' "case_$c/cool_raw.txt")" '
      !/^#/ { if (!n++) { T0 = $2; e0 = $3 } last = $0; T1 = $2; e1 = $3 }
      END { split(last, r, " "); split(el, q, " ")
        printf "| %s | %s | %d / %d | %d / %d | %d / %d | %d | %d | %.2f | %.4f | %.2f | %.4f | %.4f | %s |\n", c, a, r[7], r[8], r[9], r[10], r[11], r[12], r[4], ib,
          q[1] / 1e9, q[2], q[3] / 1e9, q[4], (e1 - e0) / (T1 - T0) * 1e6, w }' "case_$c/cool_series.txt"
  done
} > table.md
if [ "$tension" = 1 ]; then
  {
    echo "| case | E_ap [GPa] | strength [MPa] | peak strain | E_s [GPa] | E_s / E_ap | run [s] |"
    echo "| --- | --- | --- | --- | --- | --- | --- |"
    for c in $cases; do
      awk -v c="$c" -v w="$(cat "case_$c/wall.txt")" '{ v[$1] = $2 }
        END { printf "| %s | %.2f | %.2f | %.3g | %.2f | %.3f | %s |\n", c, v["E_ap_Pa"] / 1e9, v["strength_Pa"] / 1e6, v["peak_strain"], v["E_s_Pa"] / 1e9, v["E_s_over_E_ap"], w }' "case_$c/tension.fjpost.txt"
    done
  } > tension_table.md
  cat tension_table.md
  plots=() labels=()
  for c in $cases; do plots+=(--also "case_$c/tension_series.txt") labels+=(--label "$c"); done
  "$build/fj_plot" "case_${cases%% *}/tension_series.txt" stress_strain.png --x 3 --y 4 --yscale 1e-6 --xlabel "strain" --ylabel "stress [MPa]" \
    "${plots[@]:2}" "${labels[@]}" > /dev/null || echo "thermal: fj_plot of the tension curves failed" >&2
fi
cat table.md
echo "thermal: $(( $(date +%s) - start )) s in all"
finish_run
