# Sourced by every example driver before it writes or runs anything: checks of its arguments and
# environment variables. A value outside its range stops the driver with exit status 2 and the
# message "WHO: NAME VALUE: allowed RANGE" on stderr (integers and words quoted: 'VALUE').
# usage: source examples/common/checks.sh WHO      (WHO: the driver's name in its messages)
check_who=$1

refuse() { echo "$check_who: $*" >&2; exit 2; }

# a decimal number: digits, an optional point and exponent (no inf, nan, hex or expressions)
is_number() { [[ $1 =~ ^[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?$ ]]; }

# "(LO, HI) UNIT" of BOUNDS "()", "(]", "[)" or "[]"; HI "inf": "> LO" or ">= LO"
range_text() {  # LO HI BOUNDS UNIT
  local t
  if [ "$2" = inf ]; then t="${3:0:1}"; [ "$t" = "(" ] && t="> $1" || t=">= $1"
  else t="${3:0:1}$1, $2${3:1:1}"; fi
  echo "$t${4:+ $4}"
}

in_range() {  # VALUE LO HI BOUNDS: a finite number within them
  awk -v x="$1" -v lo="$2" -v hi="$3" -v b="$4" 'BEGIN { x += 0; lo += 0
    ok = x >= -1e300 && x <= 1e300 && (substr(b, 1, 1) == "(" ? x > lo : x >= lo)
    if (hi != "inf") ok = ok && (substr(b, 2, 1) == ")" ? x < hi + 0 : x <= hi + 0)
    exit !ok }'
}

# need_number NAME VALUE LO HI [UNIT] [BOUNDS]: a decimal number in the range (BOUNDS "()" by default)
need_number() {
  local b=${6:-"()"}
  is_number "$2" && in_range "$2" "$3" "$4" "$b" || refuse "$1 $2: allowed $(range_text "$3" "$4" "$b" "${5:-}")"
}

# need_numbers NAME "WORDS" LO HI [UNIT] [BOUNDS]: one word at least, each a number in the range
need_numbers() {
  local w b=${6:-"()"}
  [ -n "${2// /}" ] || refuse "$1 '': allowed one number at least, each $(range_text "$3" "$4" "$b" "${5:-}")"
  for w in $2; do
    is_number "$w" && in_range "$w" "$3" "$4" "$b" || refuse "$1: '$w': allowed numbers $(range_text "$3" "$4" "$b" "${5:-}")"
  done
}

# need_int NAME VALUE MIN [MAX] [WHAT]: a whole number (no sign, no leading zeros) in MIN..MAX
need_int() {
  local max=${4:-inf} what=${5:+ ($5)} range
  [ "$max" = inf ] && range=">= $3" || range="in $3..$max"
  [[ $2 =~ ^(0|[1-9][0-9]{0,17})$ ]] && [ "$2" -ge "$3" ] && { [ "$max" = inf ] || [ "$2" -le "$max" ]; } ||
    refuse "$1 '$2': allowed an integer $range$what"
}

# need_ints NAME "WORDS" MIN [MAX] [WHAT]: one word at least, each such an integer
need_ints() {
  local w max=${4:-inf} range
  [ "$max" = inf ] && range=">= $3" || range="in $3..$max"
  [ -n "${2// /}" ] || refuse "$1 '': allowed one integer at least, each $range"
  for w in $2; do
    [[ $w =~ ^(0|[1-9][0-9]{0,17})$ ]] && [ "$w" -ge "$3" ] && { [ "$max" = inf ] || [ "$w" -le "$max" ]; } ||
      refuse "$1: '$w': allowed integers $range${5:+ ($5)}"
  done
}

# need_word NAME VALUE ALLOWED...: one of the allowed words
need_word() {
  local n=$1 v=$2 a
  shift 2
  for a in "$@"; do [ "$v" = "$a" ] && return 0; done
  refuse "$n '$v': allowed $(echo "$@" | sed 's/ /, /g')"
}

# need_words NAME "WORDS" ALLOWED...: one word at least, each allowed, none twice
need_words() {
  local n=$1 ws=$2 w a ok seen=" "
  shift 2
  [ -n "${ws// /}" ] || refuse "$n '': allowed one word at least of $(echo "$@" | sed 's/ /, /g')"
  for w in $ws; do
    ok=0
    for a in "$@"; do [ "$w" = "$a" ] && ok=1; done
    [ "$ok" -eq 1 ] || refuse "$n: '$w': allowed $(echo "$@" | sed 's/ /, /g')"
    [[ $seen == *" $w "* ]] && refuse "$n: '$w' given twice"
    seen+="$w "
  done
}

# need_moduli NAME "WORDS": Weibull moduli, each inf or a number in (0, 1000], none twice
need_moduli() {
  local w seen=" "
  [ -n "${2// /}" ] || refuse "$1 '': allowed one Weibull modulus at least (inf or a number in (0, 1000])"
  for w in $2; do
    [ "$w" = inf ] || { is_number "$w" && in_range "$w" 0 1000 "(]"; } || refuse "$1: '$w': allowed inf or a number in (0, 1000] (Weibull moduli)"
    [[ $seen == *" $w "* ]] && refuse "$1: '$w' given twice (each would run into the same directory)"
    seen+="$w "
  done
}

# need_ranks VALUE: the ranks argument, an integer >= 1
need_ranks() { [[ $1 =~ ^[1-9][0-9]{0,5}$ ]] || refuse "ranks '$1': allowed an integer in 1..999999"; }

# need_out NAME PATH: a directory or nothing yet (not a file, nor under one)
need_out() {
  local p
  p=$(realpath -m "$2")
  [ "$p" != / ] || refuse "$1 '$2': allowed a directory other than /"
  while [ ! -e "$p" ] && [ "$p" != / ]; do p=$(dirname "$p"); done
  [ -d "$p" ] || refuse "$1 '$2': $p is a file, not a directory"
}

# need_build DIR TOOL...: prints DIR's absolute path when every TOOL is an executable in it
need_build() {
  local d=$1 t
  shift
  [ -d "$d" ] || refuse "FJ_BUILD '$d': no such directory (run scripts/setup.sh, or give FJ_BUILD)"
  for t in "$@"; do [ -x "$d/$t" ] || refuse "FJ_BUILD '$d': no $t in it (run scripts/setup.sh, or give FJ_BUILD)"; done
  (cd "$d" && pwd)
}

# need_progress: FJ_PROGRESS of examples/common/progress.sh, seconds in [0, 86400]
need_progress() { need_number FJ_PROGRESS "${FJ_PROGRESS:-20}" 0 86400 s "[]"; }

# need_jobs NAME VALUE: cases side by side, an integer >= 1
need_jobs() { need_int "$1" "$2" 1 999999 "cases at the same time"; }
