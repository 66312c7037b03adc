#!/usr/bin/env bash
# One calibrated material of the WST ladder from fjcalibrate's work directory (docs/fjcalibrate.md,
# "Output" and "Simulation log"): prints "M SIGMA0 E_AP F_T", the Weibull modulus (inf for the
# uniform mgo case, 3 for mh15), the local strength or Weibull scale found [Pa], and the apparent
# Young's modulus and tensile strength that its tension simulation measured [Pa]. Refuses a
# calibration that did not reach its targets.
# usage: ladder_material.sh CALIBRATION_DIR        (e.g. ladder_out/cal_3330/mgo)
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: ladder_material.sh CALIBRATION_DIR" >&2; exit 2; }
dir=$1 md=$1/calibration.md log=$1/calibration.log
[ -s "$md" ] && [ -s "$log" ] || { echo "ladder_material: $dir: no calibration.md or calibration.log" >&2; exit 1; }
grep -q "^all targets reached" "$md" || { echo "ladder_material: $md: the calibration did not reach its targets: not used" >&2; exit 1; }
# the stage row: | t | strength | target | achieved | PARAMETER | simulations | note |  (t: uniform, sigma0: Weibull scale)
read -r stage found < <(awk -F'|' '$2 ~ /^ (t|sigma0) $/ { s = $2; p = $6; gsub(/ /, "", s); gsub(/ /, "", p); print s, p }' "$md" | tail -n 1)
[ -n "${found:-}" ] || { echo "ladder_material: $md: no t or sigma0 stage row" >&2; exit 1; }
# its simulation in the log: "tension gap G E E* K K sigma0 S m M | E E_ap nu .. strength F ... end"
awk -v s="$found" -v md="$md" 'index($0, " sigma0 " s " m ") && / end$/ { split($0, part, "|")
    k = split(part[1], w, " "); for (i = 1; i < k; ++i) if (w[i] == "m") m = w[i + 1]
    k = split(part[2], w, " "); for (i = 1; i < k; ++i) { if (w[i] == "E") e = w[i + 1]; if (w[i] == "strength") f = w[i + 1] }
    line = sprintf("%s %s %.6g %.6g", m, s, e, f) }
  END { if (line == "" || e + 0 <= 0 || f + 0 <= 0) { print "ladder_material: " md ": no whole log line of its simulation (sigma0 " s ")" > "/dev/stderr"; exit 1 }
        print line }' "$log"
