#!/usr/bin/env bash
# Uniaxial tension of the thermally damaged cells (cases A, B cooled 1500 -> 300 K) beside the
# undamaged cell with uniform and Weibull (m = 5, 3) local tensile strengths (the seed's Weibull
# proxy); in.cool step 5 on every case, no dilatometry cycle. Output in out_tension/
# (tension_table.md, stress_strain.png, case_*/tension_series.txt, tension.fjpost*); the cooling
# outputs of A and B are those of out/ (the same run), so their dumps are not kept here.
# FJ_BUILD and the other FJ_ settings as run.sh.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${FJ_OUT:-$here/out_tension}
# run.sh checks every input before any work (exit 2, nothing written); this script adds none
FJ_CASES=${FJ_CASES:-A B U U5 U3} FJ_CYCLE=0 FJ_TENSION=1 FJ_OUT=$out bash "$here/run.sh" "$@"
cd "$out" && rm -rf cell.data case_*/bonds_cooled.dump case_*/cracks_cooled.dump* case_*/probe_*.fjpost
