# Reads a tension_series.txt (in.tension) and prints one line of results:
#   E_ap [Pa], R^2 of its fit, strength [Pa], gauge strain at the peak, E_s [Pa], E_s/E_ap,
#   mean grip-force imbalance before the peak, mean kinetic/strain energy before the peak.
# E_ap: least-squares line (with intercept) of stress against gauge strain over the points before
# the peak with stress between 10 % and 50 % of the peak (the initial linear part); the intercept
# absorbs the small start-up stress of the grips. E_s = peak stress / gauge strain at the peak.
# usage: awk -f analyse.awk tension_series.txt
!/^#/ && NF >= 9 {
  n++; eg[n] = $4; s[n] = $5; imb[n] = $8; ke[n] = $9
  if ($5 > pk) { pk = $5; ipk = n }
}
END {
  if (n < 5 || pk <= 0) { print "analyse.awk: no loading curve in " FILENAME > "/dev/stderr"; exit 1 }
  for (i = 1; i <= ipk; i++) {
    qi += imb[i]; ki += ke[i]
    if (s[i] >= 0.1 * pk && s[i] <= 0.5 * pk) { m++; sx += eg[i]; sy += s[i]; sxx += eg[i] * eg[i]; sxy += eg[i] * s[i]; syy += s[i] * s[i] }
  }
  if (m < 3) { print "analyse.awk: fewer than 3 points in the fit window of " FILENAME > "/dev/stderr"; exit 1 }
  slope = (m * sxy - sx * sy) / (m * sxx - sx * sx)
  r2 = (m * sxy - sx * sy) ^ 2 / ((m * sxx - sx * sx) * (m * syy - sy * sy))
  es = pk / eg[ipk]
  printf "%.6g %.6f %.6g %.6g %.6g %.4f %.4g %.4g %d\n", slope, r2, pk, eg[ipk], es, es / slope, qi / ipk, ki / ipk, m
}
