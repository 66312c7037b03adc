#!/usr/bin/env bash
# Same-pairs comparison (issue 18) on one dense jittered-FCC specimen (bench/run.sh's lattice:
# CELLS^3 x 4 spheres, R = 0.95-1 mm): (a) stock `hertz tangential history`, every sphere grown
# by half the flat joints' installation gap (3e-5 m), so that exactly the pairs that get a bond
# overlap; (b) flat joints 2 x 8, intact; (c) flat joints in progressive failure (top grip at
# 1 m/s). The cases run interleaved, round by round, so the shared machine's drift hits all alike.
# Prints per case the best us per particle-step (core time), the ratios to (a) (of the bests and
# the median of the per-round ratios), the peak memory (RSS of the one-rank process) and the memory
# per bond ((b) - (a)) / bonds; then 2 ranks against 1 (parallel efficiency = T1 / (2 T2), best
# of each), the element-count table (1, 4, 16, 32 elements) and the cost against specimen size.
# YADE (JCFpm, one thread, its peak memory) runs on the same spheres and pairs when `yade` is installed (Debian: apt-get
# install yade; not a set-up requirement). ESyS-Particle (BrittleBeamPrms bonds, bench/esys_bonded.py; 1 master + 1
# worker under mpirun against 1 liggghts-fj rank) runs interleaved with the intact flat joints on a touching FCC
# lattice (CELLS^3 x 4 spheres, R = 1 mm, no jitter: ESyS's bonds rest at r_i + r_j, so only touching pairs are
# stress-free in both codes) when `esysparticle` is installed (Debian: apt-get install esys-particle; not a set-up
# requirement).
#   usage: bench/run_side_by_side.sh [BUILD=build] [CELLS=17] [STEPS=500] [ROUNDS=5]
#   FJ_SIDE_PARTS="pairs ranks elements sizes yade esys softening" (default: all), FJ_SIDE_SIZES="11 17 27 37"
#   part softening: the failing case (c) with brittle elements and with softening ones (bench.in -var soft 1),
#   interleaved, for each fracture-energy pair of FJ_SIDE_SOFT="G_I:G_II ..." (default "1:5 5:25" J/m^2):
#   time, peak memory, damaged bonds, bytes per damaged bond
#   FJ_SIDE_SPECIMEN=pack: a dense random packing (fj_pack, R 0.5-0.83 mm, solid fraction 0.63,
#   box 1 x 1 x 2.5) of CELLS spheres instead of the lattice (e.g. CELLS=20000)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../build}" && pwd)
cells=${2:-17}
steps=${3:-500}
rounds=${4:-5}
parts=${FJ_SIDE_PARTS:-pairs ranks elements sizes yade esys softening}
sizes=${FJ_SIDE_SIZES:-11 17 27 37}
work=${FJ_BENCH_DIR:-$here/out/side_by_side}
mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_hwloc_base_binding_policy=none
has() { [[ " $parts " == *" $1 "* ]]; }

. "$here/lib/specimen.sh"  # specimen CELLS: lattice_N.data and its same-pairs Hertz twin hertz_N.data
deck() {  # deck RANKS CASE CELLS [ARGS...]: one run; prints its output (with MAXRSS_KB for 1 rank)
  local np=$1 c=$2 n=$3 data
  shift 3
  data=lattice_$n.data; [ "$c" = 0 ] && data=hertz_$n.data
  if [ "$np" = 1 ]; then
    /usr/bin/time -f "MAXRSS_KB %M" "$build/liggghts-fj" -log none -echo none -var case "$c" -var data "$data" \
      -var steps "$steps" "$@" -in "$here/bench.in" 2>&1
  else
    mpirun -np "$np" "$build/liggghts-fj" -log none -echo none -var case "$c" -var data "$data" \
      -var steps "$steps" "$@" -in "$here/bench.in" 2>&1
  fi
}
field() { awk -v k="$1" '$1 == k { print $2; exit }'; }
summary() {  # summary LOG: "loop_s atoms bonds_or_contacts failures maxrss_kb"
  awk '/^Loop time of/ { loop = $4; match($0, /with [0-9]+ atoms/); atoms = substr($0, RSTART + 5, RLENGTH - 11) }
       /installed [0-9]+ bonds/ { match($0, /installed [0-9]+ bonds/); pairs = substr($0, RSTART + 10, RLENGTH - 16) }
       /^HERTZ_CONTACTS/ { pairs = $2 }
       /^FJ_FAILURES/ { fail = $2 }
       /^MAXRSS_KB/ { rss = $2 }
       END { print loop, atoms, pairs, fail + 0, rss + 0 }' "$1"
}
median() { sort -g | awk '{ r[NR] = $1 } END { print NR % 2 ? r[(NR + 1) / 2] : 0.5 * (r[NR / 2] + r[NR / 2 + 1]) }'; }

# ---- (a), (b), (c) on the same pairs, interleaved
if has pairs; then
  specimen "$cells"
  : > pairs.txt
  for r in $(seq "$rounds"); do
    line=""
    for c in 0 1 2; do
      deck 1 $c "$cells" > "pairs_c$c.r$r.log"
      line="$line $(summary "pairs_c$c.r$r.log")"
    done
    echo "$line" >> pairs.txt  # per case: loop atoms pairs failures rss
  done
  awk -v steps="$steps" -v rounds="$rounds" '
    { for (c = 0; c < 3; c++) { t = $(1 + 5 * c); if (NR == 1 || t < best[c]) best[c] = t
        atoms[c] = $(2 + 5 * c); pairs[c] = $(3 + 5 * c); fail[c] += $(4 + 5 * c) / rounds; if ($(5 + 5 * c) > rss[c]) rss[c] = $(5 + 5 * c) } }
    END {
      name[0] = "(a) hertz tangential history, same pairs"; name[1] = "(b) flatjoint 2x8, intact"; name[2] = "(c) flatjoint 2x8, failing"
      printf "same pairs: %d spheres, %d Hertz contacts, %d bonds, %d steps, %d rounds\n", atoms[1], pairs[0], pairs[1], steps, rounds
      printf "%-42s %13s %15s %12s %13s %11s\n", "case", "us/part-step", "x (a), bests", "peak MB", "bytes/bond", "failures"
      for (c = 0; c < 3; c++) printf "%-42s %13.3f %15.3f %12.1f %13s %11d\n", name[c], best[c] / steps / atoms[c] * 1e6, best[c] / best[0],
             rss[c] / 1024, c ? sprintf("%.0f", (rss[c] - rss[0]) * 1024 / pairs[c]) : "-", fail[c] }' pairs.txt | tee pairs_table.txt
  for c in 1 2; do
    printf "median of the per-round ratios (%s) / (a): %.3f\n" "$([ $c = 1 ] && echo b || echo c)" \
      "$(awk -v c=$c '{ print $(1 + 5 * c) / $1 }' pairs.txt | median)"
  done | tee -a pairs_table.txt
fi

# ---- failing with brittle elements against failing with softening ones, same pairs, interleaved
# (each round: the brittle run, then one run per fracture-energy pair of FJ_SIDE_SOFT, "G_I:G_II ...")
if has softening; then
  specimen "$cells"
  read -r -a soft_pairs <<< "${FJ_SIDE_SOFT:-1:5 5:25}"
  : > softening.txt
  for r in $(seq "$rounds"); do
    deck 1 2 "$cells" > "brittle.r$r.log"
    line="$(summary "brittle.r$r.log") $(awk '/^FJ_DAMAGED_BONDS/ { print $2, $4 }' "brittle.r$r.log")"
    for g in "${soft_pairs[@]}"; do
      deck 1 2 "$cells" -var soft 1 -var gI "${g%%:*}" -var gII "${g##*:}" > "softening_$g.r$r.log"
      line="$line $(summary "softening_$g.r$r.log") $(awk '/^FJ_DAMAGED_BONDS/ { print $2, $4 }' "softening_$g.r$r.log")"
    done
    echo "$line" >> softening.txt
  done
  # per round: loop atoms bonds failures rss damaged softening, for the brittle run and each pair
  awk -v steps="$steps" -v pairs="${soft_pairs[*]}" '
    { nc = NF / 7
      for (c = 0; c < nc; c++) { t = $(1 + 7 * c); if (NR == 1 || t < best[c]) best[c] = t; if ($(5 + 7 * c) > rss[c]) rss[c] = $(5 + 7 * c)
        atoms = $2; fail[c] = $(4 + 7 * c); dam[c] = $(6 + 7 * c); soft[c] = $(7 + 7 * c); ratio[c, NR] = t / $1 } }
    END {
      split(pairs, g, " ")
      printf "failing, brittle against softening elements: %d spheres, %d steps, best of %d rounds\n", atoms, steps, NR
      printf "  brittle:                       %.3f us/part-step, peak %.1f MB, %d damaged bonds, %d element failures\n", best[0] / steps / atoms * 1e6, rss[0] / 1024, dam[0], fail[0]
      for (c = 1; c < nc; c++) {
        split(g[c], e, ":"); n = 0
        for (k = 1; k <= NR; k++) v[++n] = ratio[c, k]
        for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (v[j] < v[i]) { x = v[i]; v[i] = v[j]; v[j] = x }
        med = n % 2 ? v[(n + 1) / 2] : 0.5 * (v[n / 2] + v[n / 2 + 1])
        printf "  softening G_I %s, G_II %s J/m^2: %.3f us/part-step, peak %.1f MB, %d damaged bonds, %d element failures, %d elements softening: x %.3f brittle (bests), %.3f (median of the rounds)\n", e[1], e[2], best[c] / steps / atoms * 1e6, rss[c] / 1024, dam[c], fail[c], soft[c], best[c] / best[0], med
      }
      print "  a damaged bond'"'"'s element block: 2 x 16 doubles (256 bytes) brittle, 5 x 16 (640 bytes) softening; intact bonds none"
    }' softening.txt | tee softening_table.txt
fi

# ---- 2 ranks against 1 (intact and failing), interleaved
if has ranks; then
  for n in $cells 27; do
    specimen "$n"
    : > ranks_$n.txt
    for r in $(seq "$rounds"); do
      line=""
      for c in 1 2; do
        for np in 1 2; do line="$line $(deck $np $c "$n" | awk '/^Loop time of/ { print $4 }')"; done
      done
      echo "$line" >> ranks_$n.txt   # intact np1 np2, failing np1 np2
    done
    awk -v n="$n" '{ for (k = 1; k <= 4; k++) if (NR == 1 || $k < b[k]) b[k] = $k }
      END { printf "2 ranks, %d^3 cells: intact %.3f s -> %.3f s, efficiency %.3f; failing %.3f s -> %.3f s, efficiency %.3f (best of %d)\n",
                   n, b[1], b[2], b[1] / (2 * b[2]), b[3], b[4], b[3] / (2 * b[4]), NR }' ranks_$n.txt | tee -a ranks_table.txt
  done
fi

# ---- element count: 1, 4, 16, 32 elements (intact and failing), interleaved
if has elements; then
  specimen "$cells"
  layouts="1x1 1x4 2x8 4x8"
  : > elements.txt
  for r in $(seq "$rounds"); do
    line=""
    for l in $layouts; do
      for c in 1 2; do
        deck 1 $c "$cells" -var er "${l%x*}" -var ea "${l#*x}" > "el_${l}_c$c.log"
        line="$line $(summary "el_${l}_c$c.log")"
      done
    done
    echo "$line" >> elements.txt
  done
  awk -v steps="$steps" -v layouts="$layouts" '
    { for (k = 0; k < 8; k++) { t = $(1 + 5 * k); if (NR == 1 || t < best[k]) best[k] = t; atoms = $2; bonds = $3
        if ($(5 + 5 * k) > rss[k]) rss[k] = $(5 + 5 * k); fail[k] = $(4 + 5 * k) } }
    END { split(layouts, L, " "); printf "%-9s %9s %16s %14s %16s %14s %11s\n", "elements", "layout", "intact us/p-s", "intact MB", "failing us/p-s", "failing MB", "failures"
      for (i = 1; i <= 4; i++) { split(L[i], rc, "x"); printf "%-9d %9s %16.3f %14.1f %16.3f %14.1f %11d\n", rc[1] * rc[2], L[i],
        best[2 * i - 2] / steps / atoms * 1e6, rss[2 * i - 2] / 1024, best[2 * i - 1] / steps / atoms * 1e6, rss[2 * i - 1] / 1024, fail[2 * i - 1] } }' \
    elements.txt | tee elements_table.txt
fi

# ---- cost per particle-step against size (hertz and intact flat joints, interleaved)
if has sizes; then
  : > sizes_table.txt
  for n in $sizes; do
    specimen "$n"
    : > sizes_$n.txt
    for r in $(seq "$rounds"); do echo "$(summary <(deck 1 0 "$n")) $(summary <(deck 1 1 "$n"))" >> sizes_$n.txt; done
    awk -v steps="$steps" '{ if (NR == 1 || $1 < a) a = $1; if (NR == 1 || $6 < b) b = $6; atoms = $2; bonds = $8; ra = $5; rb = $10 }
      END { printf "%9d spheres %9d bonds: hertz %.3f, flatjoint intact %.3f us/part-step (x %.3f), %.0f bytes/bond\n",
                   atoms, bonds, a / steps / atoms * 1e6, b / steps / atoms * 1e6, b / a, (rb - ra) * 1024 / bonds }' sizes_$n.txt | tee -a sizes_table.txt
  done
fi

# ---- YADE JCFpm on the same spheres and pairs (only where installed)
if has yade; then
  if command -v yade > /dev/null; then
    specimen "$cells"
    # one thread (YADE's default), the peak memory of the process; against (b) of the pairs part
    # when it ran in this call (its best intact us per particle-step)
    /usr/bin/time -f "MAXRSS_KB %M" yade -j1 -n -x "$here/yade_jcfpm.py" "lattice_$cells.data" "$steps" > yade.log 2>&1 || true
    awk -v fj="$(has pairs && awk 'NR == 4 { print $(NF - 4) }' pairs_table.txt)" '
      /^YADE JCFpm/ { line = $0; match($0, /[0-9.]+ us\/part-step/); us = substr($0, RSTART, RLENGTH - 13) }
      /^MAXRSS_KB/ { mb = $2 / 1024 }
      END { if (line == "") { print "yade: no result (yade.log)"; exit }
            printf "%s, peak %.1f MB", line, mb
            if (fj > 0) printf "; %.2fx the flat joints intact (%s us)", us / fj, fj
            printf "\n" }' yade.log | tee yade_table.txt
  else
    echo "yade: not installed (apt-get install yade), skipped"
  fi
fi

# ---- ESyS-Particle BrittleBeam bonds against the intact flat joints, touching FCC lattice, interleaved
# (the order of the two codes flips every round); one liggghts-fj rank against ESyS's 1 master + 1 worker.
# Wall: the loop times. CPU: ESyS's worker over its loop (bench/esys_bonded.py), liggghts-fj's process CPU of a
# STEPS-step run less that of a 0-step run of the same deck (set-up alike), so that a loaded machine's share of
# the cores, which hits the two codes' wall times unevenly (ESyS runs two busy processes), drops out.
if has esys; then
  if command -v esysparticle > /dev/null; then
    fcc=fcc_$cells.data
    [ -f "$fcc" ] || "$build/fj_lattice" "$fcc" "$cells" "$cells" "$cells" 0.001 0 1 > /dev/null
    fj_cpu() {  # fj_cpu STEPS LOG: one intact run on the FCC lattice; prints its process CPU seconds
      /usr/bin/time -f "CPU_S %U %S %M" "$build/liggghts-fj" -log none -echo none -var case 1 -var data "$fcc" \
        -var steps "$1" -in "$here/bench.in" > "$2" 2>&1
      awk '/^CPU_S/ { print $2 + $3 }' "$2"
    }
    fj_rss() {  # fj_rss LOG: the run's peak RSS [kB]
      awk '/^CPU_S/ { print $4 }' "$1"
    }
    : > esys.txt
    for r in $(seq "$rounds"); do
      order="fj esys"; [ $((r % 2)) = 0 ] && order="esys fj"
      for code in $order; do
        if [ "$code" = fj ]; then
          c0=$(fj_cpu 0 "esys_fj0.r$r.log"); c1=$(fj_cpu "$steps" "esys_fj.r$r.log")
        else
          mpirun -np 2 esysparticle "$here/esys_bonded.py" "$fcc" "$steps" > "esys.r$r.log" 2>&1 || true
        fi
      done
      echo "$(awk '/^Loop time of/ { print $4, $12 } /installed [0-9]+ bonds/ { print $3 }' "esys_fj.r$r.log" | xargs) $c1 $c0 $(fj_rss "esys_fj.r$r.log")" \
        "$(awk '/^ESYS BrittleBeam/ { gsub(/,/, ""); print $12, $5, $18, $22, $26, $33, $37 }' "esys.r$r.log")" >> esys.txt
    done
    # per round: fj bonds loop atoms cpu_run cpu_setup rss_kb, esys loop bonds worker_cpu master_cpu worker_MB displacement master_MB
    awk -v steps="$steps" '
      NF < 13 { bad++; next }
      { n++; fjc = $4 - $5; if (n == 1 || $2 < fj) fj = $2; if (n == 1 || $7 < es) es = $7; if (n == 1 || fjc < fjcpu) fjcpu = fjc
        if (n == 1 || $9 < escpu) escpu = $9; ratio[n] = $7 / $2; cratio[n] = $9 / fjc; if ($6 > rss) rss = $6
        atoms = $3; fjb = $1; esb = $8; if ($11 > wmb) wmb = $11; if ($13 > mmb) mmb = $13; mshare += $10 / $7; wshare += $9 / $7; disp = $12 }
      END { if (n == 0) { print "esys: no result (esys.r*.log)"; exit }
        printf "ESyS-Particle on the touching FCC lattice: %d spheres, %d flat joints, %d ESyS bonds, %d steps, %d rounds%s\n", atoms, fjb, esb, steps, n, bad ? sprintf(" (%d failed)", bad) : ""
        printf "  %-40s %14s %14s %20s %20s %10s\n", "code", "wall us/p-s", "CPU us/p-s", "x fj, wall (bests)", "x fj, CPU (bests)", "peak MB"
        printf "  %-40s %14.3f %14.3f %20s %20s %10.1f\n", "liggghts-fj intact, 1 rank", fj / steps / atoms * 1e6, fjcpu / steps / atoms * 1e6, "1", "1", rss / 1024
        printf "  %-40s %14.3f %14.3f %20.2f %20.2f %10.1f\n", "ESyS BrittleBeam, 1 master + 1 worker", es / steps / atoms * 1e6, escpu / steps / atoms * 1e6, es / fj, escpu / fjcpu, wmb
        printf "  medians of the per-round ratios: wall %.2f, CPU %.2f\n", median(ratio, n), median(cratio, n)
        printf "  ESyS CPU over its loop time (means of the rounds): worker %.2f, master %.2f (ESyS peak MB: the worker'"'"'s; the master'"'"'s %.1f MB besides); largest displacement after 22 steps %s m\n", wshare / n, mshare / n, mmb, disp }
      function median(v, n,   i, j, x) { for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (v[j] < v[i]) { x = v[i]; v[i] = v[j]; v[j] = x }
        return n % 2 ? v[(n + 1) / 2] : 0.5 * (v[n / 2] + v[n / 2 + 1]) }' \
      esys.txt | tee esys_table.txt
  else
    echo "esys: not installed (apt-get install esys-particle), skipped"
  fi
fi
