#!/usr/bin/env bash
# The WST example deck (examples/wst/in.wst) on a small specimen: 1,500 spheres in the
# 24 x 24 x 12 mm prism, uniform local
# strength 6 MPa, opening rate 0.01 m/s, stopped when F_H < 0.1 x peak. Checks:
#  (1) bad input stops before any work and names the variable, its value and the allowed range;
#  (2) the wedge's force relation: every row has fv = 2 fh tan(alpha/2) (alpha 10 deg) and
#      fh = (fh_left + fh_right) / 2; fjpost on the series without its fh column (F_H from fv
#      through the wedge) gives the same F_H,max and G_f within 1e-6;
#  (3) the crack starts at the notch: the first 10 bonds to fail lie within 2 mean sphere spacings
#      (1.33 measured) of the notch's bottom face (in the x-y plane: the face is the segment
#      |x - W/2| <= notch width / 2 at y = y_tip, extended along z);
#  (4) symmetric loading: left and right F_H agree: before the peak (F_H > 0.1 peak) the mean of
#      |F_left - F_right| / mean is below 0.02 and its largest value below 0.1;
#  (5) fjpost on the series and bond dump gives a finite, positive G_f, sigma_NT and B, G_f not a
#      lower bound, and a crack plane within 2 spacings of the notch plane;
#  (6) 1 vs 2 MPI ranks, elastic part (opening up to 1 um): F_H agrees within 5e-4 of its largest value (1.5e-4 measured: round-off
#      amplified by the sign(v) of Cundall's local damping, as in tests/tension.sh).
# usage: wst.sh BUILD_DIR WORK_DIR
set -uo pipefail   # no -e: each check reports PASS or FAIL; the set-up steps exit on failure
build=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/columns.sh"   # fj_cols, fj_ncols: columns by name
ex=$here/../examples/wst
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
read -r _ _ gap < <(bash "$ex/make_wst_specimen.sh" "$build" 1500 7 specimen.data 2> pack.txt) && [ -n "${gap:-}" ] || { cat pack.txt; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# separate mpirun calls side by side: without this each would pin its rank 0 to the same core
export OMPI_MCA_hwloc_base_binding_policy=none
fail=0
check() { if [ "$1" -eq 0 ]; then echo "PASS: $2"; else echo "FAIL: $2"; fail=1; fi; }
deck() {  # dir np extra-vars... (before the defaults: of two -var of one name LIGGGHTS keeps the first)
  local d=$1 np=$2; shift 2
  mkdir -p "$d" && (cd "$d" && mpirun -np "$np" "$build/liggghts-fj" -log log -echo none "$@" -var data ../specimen.data -var gap "$gap" \
    -var rate 0.01 -var common "$ex/../common" -in "$ex/in.wst" > screen 2>&1)
}
trap 'kill $(jobs -p) 2> /dev/null || true' EXIT   # no run left behind when a step fails

# (1) bad input
for c in "rate 0|rate 0: allowed (0, 1] m/s" "stop 1.5|stop 1.5: allowed (0, 1)" "groove_w 0.7|groove_w 0.7: allowed (0, 0.6]" \
         "notch_w 0.02|notch_w 0.02 gives a notch .* m wide: allowed >= (2 rmax + gap) / W" "alpha 95|alpha 95: allowed (0, 90) degrees" \
         "checkpoint -5|checkpoint -5: allowed >= 0 steps (0: none)" "resume 2|resume 2: allowed 0 or 1"; do
  var=${c%%|*} msg=${c#*|}
  deck "bad_${var%% *}" 1 -var $var; rc=$?
  grep -q "ERROR: in.wst: $msg" "bad_${var%% *}/screen" && [ "$rc" -ne 0 ] && [ ! -e "bad_${var%% *}/wst_series.txt" ]
  check $? "bad input -var $var: '$(grep -o "ERROR: in.wst: .*" "bad_${var%% *}/screen" | head -1)', exit status $rc, no series written"
done

deck bad_prepare 1 -var checkpoint 5000 -var prepare "$ex/../common/cool_free.in"; rc=$?
grep -q "ERROR: cool_free.in: checkpoint 5000: allowed 0" bad_prepare/screen && [ "$rc" -ne 0 ] && [ ! -e bad_prepare/wst_series.txt ]
check $? "checkpoints with a preparation that leaves fixes for the load path (cool_free.in): refused before the firing, exit status $rc"

# the runs: the fracture test on 1 rank beside the elastic part on 1 rank, then the elastic part on 2 ranks
deck main 1 & pid=$!
deck np1 1 -var maxopen 1e-6 || { tail np1/screen; exit 1; }
deck np2 2 -var maxopen 1e-6 || { tail np2/screen; exit 1; }
wait "$pid" || { tail main/screen; exit 1; }
s=main/wst_series.txt
spacing=$(grep -o "mean spacing [^ ]*" main/screen | awk '{ print $3 }')
# the series' columns by name (its title line), the bond dump's by its ENTRIES header
cols=$(fj_cols "$s" step opening fh fv fh_left fh_right imbalance failures_tension failures_shear) || exit 1
read -r c_step c_open c_fh c_fv c_fhl c_fhr c_imb c_ft c_fs <<< "$cols"
cv="-v c_step=$c_step -v c_open=$c_open -v c_fh=$c_fh -v c_fv=$c_fv -v c_fhl=$c_fhl -v c_fhr=$c_fhr -v c_imb=$c_imb -v c_ft=$c_ft -v c_fs=$c_fs"
dcols=$(fj_cols main/wst.dump "c_fjl[3]" "c_fjl[4]" "c_fjl[13]") || exit 1
read -r d_cx d_cy d_first <<< "$dcols"

# (2) force relation of the wedge
awk $cv '/^# @wedge_angle_deg/ { a = $3 } !/^#/ { n++; t = sin(a * 3.14159265358979 / 360) / cos(a * 3.14159265358979 / 360)
      fh = $c_fh; e1 = $c_fv - 2 * fh * t; e2 = fh - 0.5 * ($c_fhl + $c_fhr); if (e1 < 0) e1 = -e1; if (e2 < 0) e2 = -e2
      if (e1 > 1e-9 * (fh > 0 ? fh : -fh) + 1e-12 || e2 > 1e-9 * (fh > 0 ? fh : -fh) + 1e-12) bad++ }
    END { printf "  %d rows, wedge angle %s deg\n", n, a; exit !(n > 10 && a == 10 && bad == 0) }' "$s"
check $? "every row: fv = 2 fh tan(alpha/2) and fh = (fh_left + fh_right) / 2"
awk $cv '/^# wst/ { print "# wst step opening fv"; next } /^#/ { print; next } { print $c_step, $c_open, $c_fv }' "$s" > fv_only.txt
"$build/fjpost" "$s" --out fj_fh --no-png > fh.txt
"$build/fjpost" fv_only.txt --out fj_fv --no-png > fv.txt
awk 'FNR == NR { a[$1] = $2; next } $1 == "F_H_max_N" || $1 == "G_f_J_per_m2" { d = (a[$1] - $2) / a[$1]; if (d < 0) d = -d
      printf "  %s from fh %s, from fv %s (%.2g)\n", $1, a[$1], $2, d; if (d > 1e-6) bad++; n++ }
    END { exit !(n == 2 && bad == 0) }' fh.txt fv.txt
check $? "fjpost's F_H from fv through the 10 deg wedge equals the deck's fh (F_H,max and G_f within 1e-6)"

# (3) the crack starts at the notch tip
awk -v sp="$spacing" -v cx="$d_cx" -v cy="$d_cy" -v cf="$d_first" 'FNR == NR { if ($2 == "@notch_tip_x") xt = $3; if ($2 == "@notch_tip_y") yt = $3; if ($2 == "@notch_width") nw = $3; next }
    /ITEM: ENTRIES/ { f = 1; next } f && $cf >= 0 { dx = $cx - xt; if (dx < 0) dx = -dx; dx -= nw / 2; if (dx < 0) dx = 0
      print $cf, sqrt(dx^2 + ($cy - yt)^2) / sp }' "$s" main/wst.dump |
  sort -g | awk 'NR <= 10' | awk '{ if ($2 > m) m = $2; n++ } END { printf "  first 10 failed bonds (steps up to %s): farthest %.2f spacings from the notch bottom\n", $1, m; exit !(n == 10 && m <= 2) }'
check $? "the first 10 bonds to fail lie within 2 mean spacings of the notch's bottom face"

# (4) left and right forces before the peak
awk $cv '!/^#/ { n++; f[n] = $c_fh; im[n] = $c_imb; if ($c_fh > pk) { pk = $c_fh; ip = n } }
    END { for (i = 1; i <= ip; i++) if (f[i] > 0.1 * pk) { s += im[i]; c++; if (im[i] > mx) mx = im[i] }
          printf "  %d points before the peak: |F_left - F_right| / mean: mean %.4f, largest %.4f\n", c, s / c, mx; exit !(c > 5 && s / c < 0.02 && mx < 0.1) }' "$s"
check $? "symmetric loading: left and right F_H agree before the peak (mean imbalance < 0.02, largest < 0.1)"

# (5) fjpost: G_f, sigma_NT, B, crack plane
"$build/fjpost" main/wst.dump --out fj_all > all.txt   # the dump brings its series and the crack axis
cat all.txt | grep -v "wrote" | sed 's/^/  /'
awk -v sp="$spacing" 'FNR == NR { if ($2 == "@notch_tip_x") xt = $3; next } { v[$1] = $2 } /lower bound/ { lb = 1 }
    END { ok = v["G_f_J_per_m2"] > 0 && v["G_f_J_per_m2"] < 1e6 && v["brittleness_B"] > 0 && v["brittleness_B"] < 1e6 && v["sigma_NT_Pa"] > 0 && !lb
          d = v["crack_plane_m"] - xt; if (d < 0) d = -d; exit !(ok && d < 2 * sp) }' "$s" all.txt
check $? "fjpost: finite positive G_f, sigma_NT and B (G_f not a lower bound); crack plane within 2 spacings of the notch plane"

# (6) 1 vs 2 ranks before any failure
nc=$(fj_ncols np1/wst_series.txt) && [ "$(fj_ncols np2/wst_series.txt)" = "$nc" ] && [ "$(fj_cols np1/wst_series.txt step fh failures_tension failures_shear)" = "$c_step $c_fh $c_ft $c_fs" ] ||
  { echo "FAIL: the 1- and 2-rank series do not name their columns as the main run's"; exit 1; }
paste <(grep -v "^#" np1/wst_series.txt) <(grep -v "^#" np2/wst_series.txt) | awk $cv -v nc="$nc" '{ n++; if ($c_step != $(nc + c_step)) bad++
      f1 = $c_fh; d = f1 - $(nc + c_fh); if (d < 0) d = -d
      if (d > dm) dm = d; if (f1 > pk) pk = f1; if ($c_ft + $c_fs + $(nc + c_ft) + $(nc + c_fs) > 0) failed++ }
    END { printf "  %d lines, largest F_H %.4g N, largest difference %.3g of it; element failures in %d lines\n", n, pk, dm / pk, failed
          exit !(n > 10 && bad == 0 && dm <= 5e-4 * pk) }'
check $? "1 vs 2 MPI ranks: the same F_H-opening curve in the elastic part (within 5e-4 of the largest F_H)"
[ "$fail" -eq 0 ] && echo "PASS" || { echo "FAIL"; exit 1; }
