# Sourced by the example drivers: a progress line on the terminal (stderr, so the results on
# stdout stay as they were) every FJ_PROGRESS seconds (default 20; 0: none) while a case runs,
# read from the series its deck is writing (fix print: a title line "# <kind> <column> ...", every
# word after the kind a column name: "# tension step time ...", "# shock time_s mean_T ...").
#
#   progress_start LABEL SERIES XCOL XLIMIT YCOL YSCALE YUNIT [NOTE [STOP]]
#       XCOL    the column that moves linearly in time to at most XLIMIT (grip strain, opening,
#               cycle, ...), or along FROM:TO (a temperature from 1500:300), or there and back
#               along FROM:VIA:TO (a dilatometry cycle 300:1500:300): percent of the load path =
#               XCOL / XLIMIT, (XCOL - FROM) / (TO - FROM), or the distance moved along the path over
#               its length; time left at this rate elapsed x (1 - done) / done (an upper bound for
#               a run that stops before XLIMIT); at 100 % "this phase done" instead
#       YCOL    the column shown with its peak (stress_Pa, fh, ...), times YSCALE in YUNIT; whole
#               numbers (counts) printed whole, others to 4 digits
#       NOTE    appended (e.g. "stops after the peak")
#       STOP    the run stops when YCOL falls below STOP x its peak after the peak: once falling,
#               the time left is also estimated from its fall over the last 10 rows (the series'
#               `time` column scaled to the elapsed wall time), the smaller of the two shown
#   progress_stop    ends the watcher started last in this shell
#   progress_wait_for FILE PID    returns once FILE has data or process PID has ended: a deck
#               with phases (quench, soak, tension) switches watchers as each phase's series starts;
#               with progress_origin set (date +%s at the run's start) the lines of its watchers come
#               every FJ_PROGRESS seconds from it, so phases shorter than that still get lines
# A SERIES path with * is resolved to the newest match at each tick; the older matches in its
# directory are the earlier segments of a run continued from checkpoints (wst_series.txt, then
# wst_series_from_S.txt): the peak is over all of them, the percentage from the newest row, the time
# left at the rate since the first row this watcher timed (the first file written since it started:
# the whole run when the deck continued in one process, the continued segment after a stop).
#   e.g. tension m = 3: grip_strain 0.00021 = 21 % of 0.001, stress_Pa 5.12 MPa (peak 6.01 MPa), 1 min 40 s, 6 min 16 s left at this rate (stops after the peak)
progress_every=${FJ_PROGRESS:-20}
progress_pid=

progress_line() {  # LABEL FILE XCOL XLIMIT YCOL YSCALE YUNIT NOTE ELAPSED [STOP [UNTIMED EARLIER...]]
  # EARLIER: the files of a run's earlier segments, oldest first (all count to the peak); the first
  # UNTIMED of them were written before ELAPSED began: the rate is taken from the first row after them
  awk -v label="$1" -v xc="$3" -v xl="$4" -v yc="$5" -v ys="$6" -v yu="$7" -v note="$8" -v t="$9" -v stop="${10:-}" \
      -v untimed="${11:-0}" '
    function dur(s) { s = int(s + 0.5); return s < 60 ? s " s" : int(s / 60) " min " s % 60 " s" }
    function names(  i) { for (i = 3; i <= NF; i++) if ($i !~ /^[A-Za-z_][A-Za-z0-9_]*$/) return 0; return NF > 2 }
    function abs(v) { return v < 0 ? -v : v }
    function val(v) { return (v == int(v) && abs(v) < 1e15) ? sprintf("%d", v) : sprintf("%.4g", v) }  # counts whole
    function fraction(x) {  # of the load path done at x (the distance moved, there and back)
      if (legs == 3) return moved / (abs(p[2] - p[1]) + abs(p[3] - p[2]))
      if (legs == 2) return (x - p[1]) / (p[2] - p[1])
      return x / (xl + 0)
    }
    BEGIN { legs = split(xl, p, ":"); xp = p[1] + 0; timed = ARGV[untimed + 1] }
    FNR == 1 && FILENAME == timed { now = 1 }   # from this file on this watcher timed the run
    /^# [a-z]+ / && names() { for (i = 3; i <= NF; i++) col[$i] = i - 2; n = NF - 2; next }
    /^#/ { next }
    n && NF == n { x = $(col[xc]); y = $(col[yc]) * ys; if (y > peak || !seen) { peak = y; ipk = rows + 1 }
                   if (legs == 3) { moved += abs(x - xp); xp = x }  # a path there and back: the distance along it
                   seen = 1; rows++; ty[rows] = y; tt[rows] = ("time" in col) ? $(col["time"]) : rows
                   if (now && !first) { first = rows; f0 = fraction(x) } }
    END {
      if (!seen || !(xc in col) || !(yc in col)) exit
      if (legs == 3) path = "the path " p[1] " -> " p[2] " -> " p[3]
      else if (legs == 2) path = "the path " p[1] " -> " p[2]
      else path = xl
      done = fraction(x)
      # a run continued after a stop: the rate and the series time from the first row timed
      done0 = 0; t0 = 0; lo = ipk
      if (untimed > 0 && first) { done0 = f0; t0 = tt[first]; if (first > lo) lo = first }
      left = done > done0 ? t * (1 - done) / (done - done0) : -1
      if (untimed > 0 && !first) { left = -1; stop = "" }   # no row timed yet: no rate
      # after the peak, with STOP: the time until y falls to STOP x peak at its fall rate over the last rows
      k = rows - 10 > lo ? rows - 10 : lo
      if (stop != "" && k < rows && tt[rows] > tt[k] && tt[rows] > t0 && ty[k] > y && y > stop * peak) {
        fall = (ty[k] - y) / (tt[rows] - tt[k]); soon = (y - stop * peak) / fall * t / (tt[rows] - t0)
        if (left < 0 || soon < left) left = soon
      }
      when = done >= 1 ? ", this phase done" : (left >= 0 ? ", " dur(left) " left at this rate" : "")
      printf "%s: %s %.4g = %.0f %% of %s, %s %s %s (peak %s %s), %s%s%s\n", label, xc, x, 100 * done, path, yc, val(y), yu,
             val(peak), yu, dur(t), when, (note == "" ? "" : " (" note ")")
    }' "${@:12}" "$2"
}

progress_start() {  # LABEL SERIES XCOL XLIMIT YCOL YSCALE YUNIT [NOTE [STOP]]
  [ "$progress_every" != 0 ] || return 0
  local t0 owner=$BASHPID first=$progress_every
  t0=$(date +%s)
  [ -z "${progress_origin:-}" ] || first=$(( progress_every - (t0 - progress_origin) % progress_every ))
  (
    sp=
    trap 'kill $sp 2> /dev/null; exit 0' TERM
    while kill -0 "$owner" 2> /dev/null; do  # ends with the shell that started it, however it ends
      sleep "$first" & sp=$!
      wait "$sp" || true
      first=$progress_every
      # shellcheck disable=SC2086  # a pattern is meant to expand here
      mapfile -t all < <(ls -tr $2 2> /dev/null)   # oldest first: a continued run's segments in order
      [ "${#all[@]}" -gt 0 ] && f=${all[-1]} && [ -s "$f" ] || continue
      earlier=() untimed=0
      for g in "${all[@]:0:${#all[@]}-1}"; do
        [ "$(dirname "$g")" = "$(dirname "$f")" ] || continue
        earlier+=("$g")
        [ "$(stat -c %Y "$g")" -ge "$t0" ] || untimed=${#earlier[@]}   # written before this watcher started
      done
      [ "$(stat -c %Y "$f")" -ge "$t0" ] || untimed=$(( ${#earlier[@]} + 1 ))
      progress_line "$1" "$f" "$3" "$4" "$5" "$6" "$7" "${8:-}" $(( $(date +%s) - t0 )) "${9:-}" "$untimed" "${earlier[@]}" >&2 || true
    done
  ) &
  progress_pid=$!
}

progress_stop() {
  [ -n "$progress_pid" ] || return 0
  kill "$progress_pid" 2> /dev/null || true
  wait "$progress_pid" 2> /dev/null || true
  progress_pid=
}

progress_wait_for() {  # FILE PID
  while kill -0 "$2" 2> /dev/null && [ ! -s "$1" ]; do sleep 1; done
}
