# Paired timing for the benchmarks (sourced): two variants run alternately, pair by pair, so
# that the shared machine's drift hits both alike. A variant is a shell function that runs one
# LIGGGHTS deck and prints its output; the "Loop time of" line gives the time.
#   paired_times OUT PAIRS VARIANT_A VARIANT_B [ARGS...]  -> OUT holds "time_a time_b" per pair
#   paired_report LABEL OUT STEPS ATOMS                   -> bests, ratio of bests, median ratio

loop_time_of() { "$@" 2>&1 | awk '/^Loop time of/ { print $4 }'; }

paired_times() {
  local out=$1 pairs=$2 a=$3 b=$4
  shift 4
  : > "$out"
  for _ in $(seq "$pairs"); do
    echo "$(loop_time_of "$a" "$@") $(loop_time_of "$b" "$@")" >> "$out"
  done
}

paired_report() {
  local label=$1 out=$2 steps=$3 atoms=$4 med
  med=$(awk '{ print $2 / $1 }' "$out" | sort -g |
        awk '{ r[NR] = $1 } END { print NR % 2 ? r[(NR + 1) / 2] : 0.5 * (r[NR / 2] + r[NR / 2 + 1]) }')
  awk -v label="$label" -v steps="$steps" -v atoms="$atoms" -v med="$med" '
    { if (NR == 1 || $1 < ba) ba = $1; if (NR == 1 || $2 < bb) bb = $2 }
    END { printf "%s: %.3f vs %.3f us/part-step (best of %d each), ratio of bests %.3f, median paired ratio %.3f\n",
                 label, ba / steps / atoms * 1e6, bb / steps / atoms * 1e6, NR, bb / ba, med }' "$out"
}
