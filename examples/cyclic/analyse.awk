# Reads a cyclic_series.txt (in.cyclic) and prints one line per cycle:
#   cycle, peak stress [Pa], gauge strain at reversal, unloading modulus E_u [Pa] (fit R^2),
#   damage 1 - E_u / E_ap, residual gauge strain at the end of the unloading.
# E_ap: least-squares line of stress against gauge strain over the first loading between 20 % and
# 90 % of its reversal stress. E_u: the same over the cycle's unloading between 20 % and 80 % of
# its reversal stress (the upper, nearly linear part before the crack faces close).
# usage: awk -f analyse.awk cyclic_series.txt
function fit(n, xs, ys,    i, sx, sy, sxx, sxy, syy, d) {
  sx = sy = sxx = sxy = syy = 0
  for (i = 1; i <= n; i++) { sx += xs[i]; sy += ys[i]; sxx += xs[i] * xs[i]; sxy += xs[i] * ys[i]; syy += ys[i] * ys[i] }
  d = n * sxx - sx * sx
  fit_r2 = (n * sxy - sx * sy) ^ 2 / (d * (n * syy - sy * sy) + 1e-300)
  return (n * sxy - sx * sy) / d
}
!/^#/ && NF >= 16 {
  c = $15; p = $16; n++
  cyc[n] = c; ph[n] = p; eg[n] = $4; s[n] = $5
  if (p == 1) { last_load[c] = n; if ($5 > pk[c]) pk[c] = $5 }
  if (p == -1) { if (!(c in first_unload)) first_unload[c] = n; last_unload[c] = n }
  if (c > nc) nc = c
}
END {
  if (nc < 1) { print "analyse.awk: no cycles in " FILENAME > "/dev/stderr"; exit 1 }
  srev = s[last_load[1]]; m = 0
  for (i = 1; i <= last_load[1]; i++) if (cyc[i] == 1 && s[i] >= 0.2 * srev && s[i] <= 0.9 * srev) { m++; xs[m] = eg[i]; ys[m] = s[i] }
  if (m < 3) { print "analyse.awk: fewer than 3 points on the first loading" > "/dev/stderr"; exit 1 }
  eap = fit(m, xs, ys)
  printf "# E_ap %.6g Pa (fit R^2 %.4f, %d points)\n", eap, fit_r2, m
  print "# cycle peak_stress_Pa reversal_gauge_strain E_unload_Pa fit_R2 damage residual_gauge_strain"
  for (c = 1; c <= nc; c++) {
    if (!(c in first_unload)) continue
    srev = s[first_unload[c]]; m = 0
    for (i = first_unload[c]; i <= last_unload[c]; i++) if (s[i] >= 0.2 * srev && s[i] <= 0.8 * srev) { m++; xs[m] = eg[i]; ys[m] = s[i] }
    eu = (m >= 3) ? fit(m, xs, ys) : 0; r2 = (m >= 3) ? fit_r2 : 0
    printf "%d %.6g %.6g %.6g %.4f %.4f %.6g\n", c, pk[c], eg[first_unload[c]], eu, r2, 1 - eu / eap, eg[last_unload[c]]
  }
}
