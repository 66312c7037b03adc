# c1525.sh's summary (examples/thermal_shock/README.md "C1525 ladder"): rows "N SEED DT strength E_ap wall R dTcH"
# (R and dTcH "-" but at dT = 0) -> the markdown tables on stdout; per size OUT/nN/curve.txt
# "dT mean_fraction its_standard_error", and OUT/hasselman_line.txt (the finest size's plate
# estimate as a vertical line). Variables: drop, sizes, seeds, out.
function crossing(n, s,    i, d, prev_d, prev_r, r, f0) {  # a packing's first fall below 1 - drop, linear between its dTs
  f0 = sig[n, s, 0]
  prev_d = 0; prev_r = 1
  for (i = 1; i <= nd[n]; ++i) {
    d = dts[n, i]
    if (d == 0 || !((n, s, d) in sig)) continue
    r = sig[n, s, d] / f0
    if (r < 1 - drop) return prev_d + (prev_r - (1 - drop)) / (prev_r - r) * (d - prev_d)
    prev_d = d; prev_r = r
  }
  return "none"
}
{
  n = $1; s = $2; d = $3 + 0
  sig[n, s, d] = $4; E[n, s, d] = $5; wall[n] += $6
  if (!((n, d) in seen)) { seen[n, d] = 1; dts[n, ++nd[n]] = d }
  if (d == 0 && $7 != "-") { R[n] += $7; H[n] += $8; nh[n]++ }
  if (!(n in have)) { have[n] = 1; order[++ns] = n }
  bars[n]++
}
END {
  k = split(seeds, S, " ")
  printf "| spheres | packings | mean undamaged strength [MPa] | dT_c bracket (lo, hi] [K] | dT_c midpoint [K] | packings' crossings [K] | their mean +- sd (s.e.) [K] | Hasselman R [K] | plate estimate [K] | bars | core-hours |\n"
  printf "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n"
  for (j = 1; j <= ns; ++j) {
    n = order[j]
    # the dTs in rising order (insertion sort: a handful)
    for (a = 2; a <= nd[n]; ++a) { v = dts[n, a]; for (b = a - 1; b >= 1 && dts[n, b] > v; --b) dts[n, b + 1] = dts[n, b]; dts[n, b + 1] = v }
    ref = 0; for (i = 1; i <= k; ++i) ref += sig[n, S[i], 0]; ref /= k
    curve = out "/n" n "/curve.txt"
    print "# dT_K mean_retained_fraction standard_error" > (curve ".part")
    for (i = 1; i <= nd[n]; ++i) {
      d = dts[n, i]; m = 0; q = 0; c = 0
      for (a = 1; a <= k; ++a) if ((n, S[a], d) in sig) { m += sig[n, S[a], d]; c++ }
      if (c < k) continue   # a dT whose packings did not all finish
      m /= c
      for (a = 1; a <= k; ++a) q += (sig[n, S[a], d] - m) ^ 2
      se = c > 1 ? sqrt(q / (c - 1) / c) / ref : 0
      printf "%s %.6g %.6g\n", d, m / ref, se > (curve ".part")
    }
    if (close(curve ".part") != 0 || system("mv '" curve ".part' '" curve "'") != 0) { print "c1525: cannot write " curve > "/dev/stderr"; exit 1 }
    getline br < (out "/n" n "/bracket.txt"); split(br, B, " "); close(out "/n" n "/bracket.txt")
    lo[n] = B[1]; hi[n] = B[2]
    mid[n] = hi[n] == "-" ? "-" : (lo[n] + hi[n]) / 2
    list = ""; cm = 0; cq = 0; cn = 0
    for (a = 1; a <= k; ++a) {
      x = crossing(n, S[a]); list = list (a > 1 ? ", " : "") (x == "none" ? "none" : sprintf("%.1f", x))
      if (x != "none") { X[cn++] = x; cm += x }
    }
    if (cn > 0) { cm /= cn; for (a = 0; a < cn; ++a) cq += (X[a] - cm) ^ 2 }
    sd[n] = cn > 1 ? sqrt(cq / (cn - 1)) : ""; sem[n] = cn > 1 ? sd[n] / sqrt(cn) : ""
    printf "| %s | %d | %.3f | (%s, %s] | %s | %s | %s | %s | %s | %d | %.3g |\n", n, k, ref / 1e6, lo[n], hi[n],
      (mid[n] == "-" ? "> " lo[n] : sprintf("%.1f", mid[n])), list,
      (cn > 1 ? sprintf("%.1f +- %.1f (%.1f)", cm, sd[n], sem[n]) : cn == 1 ? sprintf("%.1f (one)", cm) : "-") \
        (cn < k ? sprintf("; %d of %d crossed", cn, k) : ""),
      (nh[n] ? sprintf("%.3g", R[n] / nh[n]) : "-"), (nh[n] ? sprintf("%.3g", H[n] / nh[n]) : "-"), bars[n], wall[n] / 3600
    if (nh[n]) last_h = H[n] / nh[n]
  }
  printf "\nChange of the dT_c midpoint per doubling of the sphere count, (mid_b / mid_a)^(1 / doublings) - 1 (its standard error from the packings' crossings' standard errors; the bracket adds +- half its width):\n\n"
  printf "| from | to | change per doubling | +- s.e. |\n| --- | --- | --- | --- |\n"
  for (j = 2; j <= ns; ++j) {
    a = order[j - 1]; b = order[j]
    if (mid[a] == "-" || mid[b] == "-") continue
    dbl = log(b / a) / log(2); q = mid[b] / mid[a]
    # se of q = mid_b / mid_a from the two standard errors, then through q^(1 / dbl)
    seq = (sem[a] == "" || sem[b] == "") ? "" : sqrt(q ^ 2 * sem[a] ^ 2 + sem[b] ^ 2) / mid[a]
    printf "| %s | %s | %+.1f %% | %s |\n", a, b, 100 * (q ^ (1 / dbl) - 1),
      (seq == "" ? "-" : sprintf("%.1f %%", 100 * seq * q ^ (1 / dbl - 1) / dbl))
  }
  if (last_h != "") {
    f = out "/hasselman_line.txt"
    printf "%.6g 0\n%.6g 1\n", last_h, last_h > (f ".part")
    if (close(f ".part") != 0 || system("mv '" f ".part' '" f "'") != 0) { print "c1525: cannot write " f > "/dev/stderr"; exit 1 }
  }
}
