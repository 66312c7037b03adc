#!/usr/bin/env bash
# fjpost reading speed and memory on a generated dump of about 1 GB: the bond table of the
# tension example (examples/tension/out/m_inf/tension_bonds.dump, run the example first)
# repeated as snapshots at increasing steps. Prints MB/s and the peak resident memory.
# usage: bench/fjpost_read.sh [target MB]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$here/../build
src=${FJ_DUMP:-$here/../examples/tension/out/m_inf/tension_bonds.dump}
target=${1:-1024}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
awk 'NR > 9' "$src" > "$tmp/rows"                 # the rows of the (single) snapshot
header=$(sed -n '2,9p' "$src" | sed '1d')          # count, box and column lines
rows_bytes=$(stat -c %s "$tmp/rows")
n=$(( target * 1024 * 1024 / rows_bytes + 1 ))
for ((i = 1; i <= n; i++)); do
  printf 'ITEM: TIMESTEP\n%d\n%s\n' "$((i * 1000))" "$header"
  cat "$tmp/rows"
done > "$tmp/big.dump"
bytes=$(stat -c %s "$tmp/big.dump")
start=$(date +%s.%N)
/usr/bin/time -f "%M" -o "$tmp/rss" "$build/fjpost" "$tmp/big.dump" --out "$tmp/out" > "$tmp/log"
end=$(date +%s.%N)
awk -v b="$bytes" -v s="$start" -v e="$end" -v n="$n" -v r="$(cat "$tmp/rss")" 'BEGIN {
  printf "fjpost: %d snapshots, %.0f MB read in %.2f s: %.0f MB/s; peak resident memory %.1f MB\n",
         n, b / 1048576, e - s, b / 1048576 / (e - s), r / 1024 }'
grep -E "bonds |broken " "$tmp/log" | sed 's/^/  last snapshot: /'
