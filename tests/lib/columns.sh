# Columns by name (issue 13): source this file, then
#   fj_cols FILE NAME...   prints the positions (1-based, as in the data rows) of the named columns
#   fj_ncols FILE          prints the number of columns the header names
# The header is the first line of FILE that is one of
#   a LIGGGHTS dump header:   "ITEM: ATOMS id x y ..." or "ITEM: ENTRIES c_fjl[1] c_fjl[2] ..."
#   a fix print title:        "# <title> name1 name2 ..." (the first "# " line that is not
#                             fjpost metadata "# @key value"; the word after "#" is the title)
# A name that the header does not hold, or a file without a header, prints a message on stderr
# (naming the file, the column and the header) and returns 1, so that a test stops with a FAIL
# instead of reading the wrong column.
fj_cols() {
  local file=$1; shift
  awk -v names="$*" -v file="$file" '
    /^ITEM: (ATOMS|ENTRIES)( |$)/ || (/^# / && !/^# @/) {
      for (i = 3; i <= NF; i++) if (!($i in pos)) pos[$i] = i - 2
      header = $0; found = 1; exit }
    END {
      if (!found) { printf "FAIL fj_cols: no column header in %s\n", file > "/dev/stderr"; exit 1 }
      n = split(names, want, " "); out = ""
      for (k = 1; k <= n; k++) {
        if (!(want[k] in pos)) { printf "FAIL fj_cols: no column \"%s\" in %s (header: %s)\n", want[k], file, header > "/dev/stderr"; exit 1 }
        out = out (k > 1 ? " " : "") pos[want[k]] }
      print out }' "$file"
}
fj_ncols() {
  awk -v file="$1" '/^ITEM: (ATOMS|ENTRIES)( |$)/ || (/^# / && !/^# @/) { print NF - 2; found = 1; exit }
    END { if (!found) { printf "FAIL fj_ncols: no column header in %s\n", file > "/dev/stderr"; exit 1 } }' "$1"
}
