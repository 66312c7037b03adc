#!/usr/bin/env bash
# Resolution ladder of the thermal shock test (issue 16): the brittle bar (m = inf) of run.sh at
# several sphere counts and packings over a fine dT grid. Per bar: undamaged strength, retained /
# undamaged at each dT, dT_c where that fraction first falls below 0.9 (linear between the two dT
# around the crossing), Hasselman's R of the same bar, dT_c / R and the run time.
# usage: examples/thermal_shock/ladder.sh [ranks per bar]     (after scripts/setup.sh)
#   FJ_LADDER  "count seed dTs; ..." (dTs comma-separated)
#              ["1000 7 0,15,20,25,30,40; 1000 8 0,15,20,25,30,40; 2000 7 0,15,20,25,30,40;
#                2000 8 0,15,20,25,30,40; 4000 7 0,10,15,20"]
#   FJ_OUT     output directory                              [examples/thermal_shock/out_ladder]
#   the other FJ_ variables of run.sh (FJ_H, FJ_TQ, FJ_RELAX, FJ_DTQ, FJ_JOBS) pass through
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../common/checks.sh" ladder   # every entry checked before any work: exit 2
[ $# -le 1 ] || refuse "$# arguments: allowed at most one (ranks per bar)"
np=${1:-1}
need_ranks "$np"
ladder=${FJ_LADDER:-"1000 7 0,15,20,25,30,40; 1000 8 0,15,20,25,30,40; 2000 7 0,15,20,25,30,40; 2000 8 0,15,20,25,30,40; 4000 7 0,10,15,20"}
out=${FJ_OUT:-$here/out_ladder}
need_out FJ_OUT "$out"
IFS=';' read -ra entries <<< "$ladder"
[ ${#entries[@]} -gt 0 ] || refuse "FJ_LADDER '': allowed \"count seed dTs; ...\" entries"
seen=" "
for entry in "${entries[@]}"; do
  read -r count seed dts extra <<< "$entry"
  [ -n "${dts:-}" ] && [ -z "${extra:-}" ] && [[ $dts =~ ^[^,]+(,[^,]+)*$ ]] ||
    refuse "FJ_LADDER: '$entry': allowed 'COUNT SEED DT,DT,...' entries separated by ';'"
  [[ $seen == *" n${count}_s${seed} "* ]] && refuse "FJ_LADDER: '$count $seed' given twice (each would run into the same directory)"
  seen+="n${count}_s${seed} "
  # the entry's settings as run.sh takes them, checked by run.sh itself (FJ_CHECK_ONLY: nothing written)
  FJ_CHECK_ONLY=1 FJ_COUNT=$count FJ_SEED=$seed FJ_DTS="${dts//,/ }" FJ_CASES=inf FJ_OUT="$out/n${count}_s${seed}" \
    bash "$here/run.sh" "$np" 2>&1 | sed "s/^thermal_shock: /ladder: FJ_LADDER '$entry': /" >&2 || exit 2
done
mkdir -p "$out"
printf "| spheres | seed | undamaged strength [MPa] | retained / undamaged at dT [K] | dT_c [K] | R [K] | dT_c / R | run [s] |\n"
printf "| --- | --- | --- | --- | --- | --- | --- | --- |\n"
IFS=';' read -ra entries <<< "$ladder"
for entry in "${entries[@]}"; do
  read -r count seed dts <<< "$entry"
  dir="$out/n${count}_s${seed}"
  FJ_COUNT=$count FJ_SEED=$seed FJ_DTS="${dts//,/ }" FJ_CASES=inf FJ_OUT="$dir" \
    bash "$here/run.sh" "$np" > "$dir.txt" 2>&1 || { tail -5 "$dir.txt"; exit 1; }
  R=$(sed -n 's/.*Hasselman R = .* = \([0-9.e+-]*\) K (sigma_t.*/\1/p' "$dir.txt")
  # retained_m_inf.txt: dT strength ratio; dT_c at the first fall below 0.9 (linear in between)
  awk -v n="$count" -v s="$seed" -v R="$R" -v runs="$(awk -F'|' '/^\| m = inf/ { t += $9 } END { printf "%.0f", t }' "$dir.txt")" '
    /^#/ { next }
    { k++; T[k] = $1; f[k] = $3; if (k == 1) sig = $2 }
    END {
      list = ""; c = "> " T[k]
      for (i = 1; i <= k; ++i) list = list sprintf("%s%s: %.3f", i > 1 ? ", " : "", T[i], f[i])
      for (i = 2; i <= k; ++i) if (f[i] < 0.9) { c = sprintf("%.1f", T[i-1] + (f[i-1] - 0.9) / (f[i-1] - f[i]) * (T[i] - T[i-1])); break }
      ratio = (c ~ />/) ? "-" : sprintf("%.2f", c / R)
      printf "| %s | %s | %.3f | %s | %s | %.3g | %s | %s |\n", n, s, sig / 1e6, list, c, R, ratio, runs }' "$dir/retained_m_inf.txt"
done
