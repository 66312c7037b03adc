#!/usr/bin/env bash
# Joins the time series of a WST run that went through checkpoints (examples/wst/in.wst -var
# checkpoint N): wst_series.txt (the metadata, the title and the rows up to the first checkpoint)
# and each wst_series_from_S.txt (the rows of the segment continued from the checkpoint at step S)
# into one wst_series.txt. A segment's rows count up to the step the next segment starts from (a
# segment stopped after a later checkpoint left rows that the continued one wrote again). The joined
# file replaces wst_series.txt whole, then the segment files are removed; without segment files
# nothing changes.
# usage: examples/wst/join_series.sh DIR
set -euo pipefail
[ $# -eq 1 ] && [ -d "$1" ] || { echo "join_series: usage: join_series.sh DIR (a WST run's directory)" >&2; exit 2; }
cd "$1"
[ -s wst_series.txt ] || { echo "join_series: $1/wst_series.txt: missing or empty" >&2; exit 1; }
segs=$(ls wst_series_from_*.txt 2> /dev/null | sed 's/^wst_series_from_\([0-9]*\)\.txt$/\1/' | sort -n) || true
[ -n "$segs" ] || exit 0
starts=$(echo $segs)
files=(wst_series.txt)
for s in $segs; do files+=("wst_series_from_$s.txt"); done
trap 'rm -f wst_series.txt.part' ERR   # a join cut short (a full disk, a file size limit) leaves no part behind
# file k (0: the first run) keeps its rows with start_k < step <= start_k+1; the first keeps its header
awk -v starts="0 $starts" 'BEGIN { n = split(starts, st, " ") }
  FILENAME != last { k++; last = FILENAME }
  /^#/ { if (k == 1) print; next }
  { lo = st[k]; hi = k < n ? st[k + 1] : -1
    if ($1 + 0 > lo && (hi < 0 || $1 + 0 <= hi)) print }' "${files[@]}" > wst_series.txt.part
rows=$(grep -vc '^#' wst_series.txt.part || true)
[ "$rows" -gt 0 ] || { rm -f wst_series.txt.part; echo "join_series: $1: no rows joined" >&2; exit 1; }
mv wst_series.txt.part wst_series.txt
rm -f "${files[@]:1}"
