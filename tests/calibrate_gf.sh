#!/usr/bin/env bash
# fjcalibrate's G_f target on cheap 1,400-sphere WST prisms (12 x 12 x 6 mm; the notch needs 1,330) with softening elements,
# two packings (seeds 7 and 11: G_f is met on their mean):
#  (1) one WST evaluation (--max-simulations 2, exit 3) runs examples/wst/in.wst on each prism with the
#      job's G_I and G_II = 5 G_I and logs G_f and sigma_NT of each (the second's key ends "packing 1");
#  (2) the logged G_f and sigma_NT are fjpost's of the same series (one analysis, post/lib):
#      equal to the 6 digits fjpost prints;
#  (3) the elements softened: the series counts softening elements and fracture energy > 0;
#  (4) a rerun answers both WSTs from the log (no new line) and stops at the next new
#      simulation (--max-simulations 0, exit 3).
# usage: calibrate_gf.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_hwloc_base_binding_policy=none
read -r _ _ gap < <(bash "$here/../examples/wst/make_wst_specimen.sh" "$build" 1400 7 wst.data 12 12 6 2> pack.txt)
bash "$here/../examples/wst/make_wst_specimen.sh" "$build" 1400 11 wst11.data 12 12 6 > /dev/null 2> pack11.txt
args=(--work cal --gf 40 --wst-specimen wst.data wst11.data --gap "$gap" --start-gI 15 --start-sigma0 6e6 --wst-rate 0.05
      --wst-maxopen 2e-4 --progress 0 --jobs 2)
set +e
"$build/fjcalibrate" "${args[@]}" --max-simulations 2 > first.txt 2>&1; st=$?
set -e
grep -q "stopped after 2 new simulations" first.txt && [ "$st" -eq 3 ] || { cat first.txt; echo "FAIL: not stopped after two simulations (status $st)"; exit 1; }
[ "$(grep -c " | " cal/calibration.log)" -eq 2 ] || { cat cal/calibration.log; echo "FAIL: not two WST lines"; exit 1; }
for k in 0 1; do
  sim=$(printf 'cal/sims/%04d' "$k")
  prism=$([ "$(grep -o "wst11.data" "$sim/job.txt" | head -n 1)" ] && echo 1 || echo 0)   # side by side: either order
  line=$(grep " | " cal/calibration.log | if [ "$prism" = 1 ]; then grep " packing 1 | "; else grep -v " packing "; fi)
  echo "prism $prism ($sim) logged: $line"
  [[ $line == "wst gap "*" sigma0 6000000 m inf gI 15"*" | "*" gf "*" sigma_nt "*" end" ]] || { echo "FAIL: not a WST line with gf and sigma_nt"; exit 1; }
  grep -q -- "-var gI 15 -var gII 75 -in '[^']*/examples/wst/in.wst'" "$sim/job.txt" ||
    { echo "FAIL: the WST was not given G_I 15, G_II 75"; exit 1; }
  "$build/fjpost" "$sim/wst_series.txt" --out "fp$k" --no-png > "fjpost$k.txt"
  gf=$(echo "$line" | awk '{ for (i = 1; i < NF; ++i) if ($i == "gf") print $(i + 1) }')
  sn=$(echo "$line" | awk '{ for (i = 1; i < NF; ++i) if ($i == "sigma_nt") print $(i + 1) }')
  awk -v g="$gf" -v s="$sn" '$1 == "G_f_J_per_m2" { G = $2 } $1 == "sigma_NT_Pa" { S = $2 } END {
    printf "fjcalibrate G_f %.9g J/m^2, sigma_NT %.9g Pa; fjpost %s, %s\n", g, s, G, S
    if (!(G > 0) || (g / G - 1) ^ 2 > 1e-11 || (s / S - 1) ^ 2 > 1e-11) { print "FAIL: fjcalibrate and fjpost differ"; exit 1 } }' "fjpost$k.txt"
  grep -q "not reached: G_f is a lower bound" "fjpost$k.txt" && { echo "FAIL: the WST did not reach the cut-off"; exit 1; }
  awk '!/^#/ { e = $15; n = $17 } END { printf "bond fracture energy at the end %.6g J, %d elements softening\n", e, n
    if (!(e > 0) || !(n > 0)) { print "FAIL: no softening elements"; exit 1 } }' "$sim/wst_series.txt"
done
[ "$(grep " | " cal/calibration.log | awk '{ for (i = 1; i < NF; ++i) if ($i == "gf") print $(i + 1) }' | sort -u | wc -l)" -eq 2 ] ||
  { echo "FAIL: the two packings gave the same G_f"; exit 1; }
set +e
"$build/fjcalibrate" "${args[@]}" --max-simulations 0 > second.txt 2>&1; st=$?
set -e
[ "$st" -eq 3 ] && grep -q "stopped after 0 new simulations" second.txt && [ "$(grep -c " | " cal/calibration.log)" -eq 2 ] ||
  { cat second.txt; echo "FAIL: the rerun did not answer the WSTs from the log (status $st)"; exit 1; }
echo "the rerun answered both WSTs from the log and stopped at the next new simulation (status $st)"
echo PASS
