#include "analysis.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "constants.h"

namespace fj::post {

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<size_t>& idx) {
  LineFit f;
  f.points = static_cast<int>(idx.size());
  if (idx.size() < 2) return f;
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  const double n = static_cast<double>(idx.size());
  for (size_t i : idx) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i], syy += y[i] * y[i];
  const double dxx = n * sxx - sx * sx, dxy = n * sxy - sx * sy, dyy = n * syy - sy * sy;
  if (dxx <= 0) return f;
  f.slope = dxy / dxx;
  f.intercept = (sy - f.slope * sx) / n;
  f.r2 = dyy > 0 ? dxy * dxy / (dxx * dyy) : 1.0;
  return f;
}

TensionResult analyse_tension(const std::vector<double>& strain, const std::vector<double>& stress, TensionWindow w) {
  if (strain.size() != stress.size() || strain.size() < 3) throw std::invalid_argument("tension: fewer than 3 points");
  TensionResult r;
  r.peak_index = static_cast<size_t>(std::max_element(stress.begin(), stress.end()) - stress.begin());
  r.peak_stress = stress[r.peak_index];
  r.peak_strain = strain[r.peak_index];
  if (!(r.peak_stress > 0)) throw std::invalid_argument("tension: no positive stress");
  std::vector<size_t> idx;
  for (size_t i = 0; i <= r.peak_index; ++i)
    if (stress[i] >= w.lo * r.peak_stress && stress[i] <= w.hi * r.peak_stress) idx.push_back(i);
  if (idx.size() < 3) throw std::invalid_argument("tension: fewer than 3 points in the E_ap window");
  r.fit = fit_line(strain, stress, idx);
  r.secant = r.peak_stress / r.peak_strain;  // seed section 4.2.1
  r.ratio = r.secant / r.fit.slope;
  r.final_stress = stress.back();
  const double de = strain.back() - r.peak_strain;
  r.softening = (r.peak_index + 1 < stress.size() && de != 0) ? (stress.back() - r.peak_stress) / de : 0;
  return r;
}

CyclicResult analyse_cyclic(const std::vector<double>& strain, const std::vector<double>& stress,
                            const std::vector<double>& cycle, const std::vector<double>& phase) {
  const size_t n = strain.size();
  if (stress.size() != n || cycle.size() != n || phase.size() != n) throw std::invalid_argument("cyclic: column lengths differ");
  CyclicResult out;
  const int ncycles = n ? static_cast<int>(*std::max_element(cycle.begin(), cycle.end())) : 0;
  if (ncycles < 1) throw std::invalid_argument("cyclic: no cycle numbers");
  auto rows_of = [&](int c, int p) {
    std::vector<size_t> r;
    for (size_t i = 0; i < n; ++i)
      if (static_cast<int>(cycle[i]) == c && static_cast<int>(phase[i]) == p) r.push_back(i);
    return r;
  };
  for (int c = 1; c <= ncycles; ++c) {
    const auto load = rows_of(c, 1), unload = rows_of(c, -1);
    if (load.empty() || unload.empty()) continue;
    CycleResult cr;
    cr.cycle = c;
    for (size_t i : load) cr.peak_stress = std::max(cr.peak_stress, stress[i]);
    const double srev = stress[load.back()];  // the last loading point: the reversal
    cr.reversal_strain = strain[load.back()];
    if (c == 1) {
      std::vector<size_t> w;
      const double s1 = stress[load.back()];
      for (size_t i : load)
        if (stress[i] >= 0.2 * s1 && stress[i] <= 0.9 * s1) w.push_back(i);
      out.first_loading = fit_line(strain, stress, w);
    }
    std::vector<size_t> w;
    for (size_t i : unload)
      if (stress[i] >= 0.2 * srev && stress[i] <= 0.8 * srev) w.push_back(i);
    cr.unloading = fit_line(strain, stress, w);
    cr.damage = out.first_loading.slope > 0 ? 1 - cr.unloading.slope / out.first_loading.slope : 0;  // docs/formulas.md
    // residual strain at zero stress: the last unloading point carried down the unloading line
    // (the deck stops the unloading a little above zero stress)
    const size_t last = unload.back();
    cr.residual_strain = strain[last] - (cr.unloading.slope > 0 ? stress[last] / cr.unloading.slope : 0);
    out.cycles.push_back(cr);
  }
  if (out.cycles.empty()) throw std::invalid_argument("cyclic: no complete load-unload cycle");
  if (out.cycles.front().cycle != 1 || !(out.first_loading.slope > 0))
    throw std::invalid_argument("cyclic: cycle 1 is incomplete or has no loading line: no E_ap, so no damage");
  return out;
}

double splitting_force(double fv, double alpha_deg, double mu) {
  const double t = std::tan(0.5 * alpha_deg * fj::kPi / 180.0);
  return fv * (1 - mu * t) / (2 * (t + mu));  // wedge equilibrium with Coulomb friction on both faces
}

WstResult analyse_wst(const std::vector<double>& opening, const std::vector<double>& fh, const WstGeometry& g) {
  if (opening.size() != fh.size() || fh.size() < 3) throw std::invalid_argument("wst: fewer than 3 points");
  if (!(g.ligament_width > 0 && g.ligament_height > 0)) throw std::invalid_argument("wst: ligament width and height must be > 0");
  WstResult r;
  const size_t imax = static_cast<size_t>(std::max_element(fh.begin(), fh.end()) - fh.begin());
  r.fh_max = fh[imax];
  r.opening_at_max = opening[imax];
  const double limit = g.cutoff * r.fh_max;
  size_t end = fh.size() - 1;
  for (size_t i = imax; i < fh.size(); ++i)
    if (fh[i] < limit) {
      end = i, r.reached_cutoff = true;
      break;
    }
  double work = 0, stop = opening[end];
  for (size_t i = 1; i <= end; ++i) {
    double x0 = opening[i - 1], x1 = opening[i], f0 = fh[i - 1], f1 = fh[i];
    if (i == end && r.reached_cutoff && f0 != f1) {  // stop where F_H crosses the cut-off (linear)
      const double s = (f0 - limit) / (f0 - f1);
      x1 = x0 + s * (x1 - x0), f1 = limit, stop = x1;
    }
    work += 0.5 * (f0 + f1) * (x1 - x0);  // trapezoidal rule
  }
  r.work = work;
  r.cutoff_opening = stop;
  const double area = g.ligament_width * g.ligament_height;
  r.gf = work / area;                                                      // G_f = W / A_lig
  r.sigma_nt = r.fh_max / area * (1 + 6 * g.lever / g.ligament_height);    // Harmuth: sigma_NT
  if (g.youngs_modulus > 0 && r.gf > 0) {
    r.lch = r.gf * g.youngs_modulus / (r.sigma_nt * r.sigma_nt);           // l_ch = G_f E / sigma_NT^2
    r.brittleness = g.ligament_height / r.lch;                             // B = sigma_NT^2 h / (G_f E)
  }
  return r;
}

CrackResult analyse_cracks(const std::vector<BondRow>& bonds, int axis, const double* plane) {
  CrackResult r;
  r.bonds = static_cast<long>(bonds.size());
  std::vector<double> pos, broken;
  double rsum = 0;
  for (const BondRow& b : bonds) {
    r.tension_elements += b.tension, r.shear_elements += b.shear;
    rsum += b.radius;
    if (b.state == 1) ++r.damaged;
    if (b.state == 2) ++r.broken;
    if (b.state >= 1) pos.push_back(b.x[axis]);
    if (b.state == 2) broken.push_back(b.x[axis]);
  }
  if (pos.empty()) return r;
  if (plane) {
    r.plane = *plane;
  } else {
    std::vector<double> s = pos;
    std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
    r.plane = s[s.size() / 2];
  }
  double ss = 0;
  for (double p : pos) ss += (p - r.plane) * (p - r.plane);
  r.spread = std::sqrt(ss / pos.size());
  double sb = 0;
  for (double p : broken) sb += (p - r.plane) * (p - r.plane);
  r.spread_broken = broken.empty() ? 0 : std::sqrt(sb / broken.size());
  r.spread_over_size = rsum > 0 ? r.spread / (rsum / bonds.size()) : 0;
  return r;
}

ProbeResult analyse_probes(const std::vector<std::array<double, 6>>& strain, const std::vector<std::array<double, 6>>& stress) {
  if (strain.size() != stress.size() || strain.empty()) throw std::invalid_argument("probe: no probes");
  ProbeResult r;
  r.probes = static_cast<int>(strain.size());
  double emax = 0;
  for (const auto& e : strain)
    for (double v : e) emax = std::max(emax, std::abs(v));
  if (!(emax > 0)) throw std::invalid_argument("probe: all strains are zero");
  std::vector<int> cols;
  for (int j = 0; j < 6; ++j) {
    for (const auto& e : strain) r.probed[j] = r.probed[j] || std::abs(e[j]) > 1e-9 * emax;
    if (r.probed[j]) cols.push_back(j);
  }
  const int n = r.probes, k = static_cast<int>(cols.size());
  if (n < k) throw std::invalid_argument("probe: " + std::to_string(n) + " probes for " + std::to_string(k) + " strain components");
  Eigen::MatrixXd E(n, k), S(n, 6);
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < k; ++c) E(i, c) = strain[i][cols[c]];
    for (int j = 0; j < 6; ++j) S(i, j) = stress[i][j];
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(E);
  if (qr.rank() < k) throw std::invalid_argument("probe: the probes' strains are not independent");
  const Eigen::MatrixXd Ct = qr.solve(S);  // k x 6: row c = column cols[c] of C
  for (auto& row : r.stiffness) row.fill(std::nan(""));
  for (int c = 0; c < k; ++c)
    for (int i = 0; i < 6; ++i) r.stiffness[i][cols[c]] = Ct(c, i);
  if (r.probed[0] && r.probed[1] && r.probed[2]) {  // normal block: E_i = 1 / S_ii, nu_ij = -S_ij / S_ii
    Eigen::Matrix3d C3;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) C3(i, j) = r.stiffness[i][j];
    const Eigen::Matrix3d S3 = C3.inverse();
    double lo = 1e300, hi = 0, nsum = 0;
    for (int i = 0; i < 3; ++i) {
      r.youngs[i] = 1 / S3(i, i);
      r.e_mean += r.youngs[i] / 3, lo = std::min(lo, r.youngs[i]), hi = std::max(hi, r.youngs[i]);
      for (int j = 0; j < 3; ++j)
        if (i != j) r.poisson[i][j] = -S3(i, j) / S3(i, i), nsum += r.poisson[i][j];
    }
    r.nu_mean = nsum / 6;
    r.e_spread = (hi - lo) / r.e_mean;
    double nlo = 1e300, nhi = -1e300, cmax = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if (i != j) nlo = std::min(nlo, r.poisson[i][j]), nhi = std::max(nhi, r.poisson[i][j]);
        cmax = std::max(cmax, std::abs(r.stiffness[3 + i][j]));
      }
    r.nu_spread = nhi - nlo;
    r.shear_coupling = cmax / ((C3(0, 0) + C3(1, 1) + C3(2, 2)) / 3);
  }
  r.full = k == 6;
  if (r.full) {  // Voigt-Reuss-Hill and the universal anisotropy index (Ranganathan & Ostoja-Starzewski 2008)
    Eigen::Matrix<double, 6, 6> C;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) C(i, j) = r.stiffness[i][j];
    C = 0.5 * (C + C.transpose()).eval();
    const Eigen::Matrix<double, 6, 6> Sc = C.inverse();
    const double kv = (C(0, 0) + C(1, 1) + C(2, 2) + 2 * (C(0, 1) + C(0, 2) + C(1, 2))) / 9;
    const double gv = (C(0, 0) + C(1, 1) + C(2, 2) - (C(0, 1) + C(0, 2) + C(1, 2)) + 3 * (C(3, 3) + C(4, 4) + C(5, 5))) / 15;
    const double kr = 1 / (Sc(0, 0) + Sc(1, 1) + Sc(2, 2) + 2 * (Sc(0, 1) + Sc(0, 2) + Sc(1, 2)));
    const double gr = 15 / (4 * (Sc(0, 0) + Sc(1, 1) + Sc(2, 2)) - 4 * (Sc(0, 1) + Sc(0, 2) + Sc(1, 2)) +
                            3 * (Sc(3, 3) + Sc(4, 4) + Sc(5, 5)));
    r.bulk_hill = 0.5 * (kv + kr), r.shear_hill = 0.5 * (gv + gr);
    r.e_hill = 9 * r.bulk_hill * r.shear_hill / (3 * r.bulk_hill + r.shear_hill);                          // docs/formulas.md
    r.nu_hill = (3 * r.bulk_hill - 2 * r.shear_hill) / (2 * (3 * r.bulk_hill + r.shear_hill));
    r.anisotropy_au = 5 * gv / gr + kv / kr - 6;
  }
  return r;
}

// ---- dilatometry

namespace {

// Splits the rows into runs where the temperature rises or falls (rows of equal T join the run).
std::vector<ThermalBranch> monotonic_branches(const std::vector<double>& t) {
  std::vector<ThermalBranch> out;
  size_t start = 0;
  int dir = 0;
  for (size_t i = 1; i < t.size(); ++i) {
    const int d = t[i] > t[i - 1] ? 1 : (t[i] < t[i - 1] ? -1 : 0);
    if (d == 0) continue;
    if (dir != 0 && d != dir) {
      out.push_back({dir > 0, start, i - 1, t[start], t[i - 1], {}});
      start = i - 1;
    }
    dir = d;
  }
  if (dir != 0) out.push_back({dir > 0, start, t.size() - 1, t[start], t.back(), {}});
  return out;
}

}  // namespace

DilatometryResult analyse_dilatometry(const std::vector<double>& temperature, const std::vector<double>& strain,
                                      double window) {
  if (temperature.size() != strain.size()) throw std::invalid_argument("dilatometry: columns of different lengths");
  DilatometryResult r;
  const size_t n = temperature.size();
  if (n < 2) return r;
  r.t_min = *std::min_element(temperature.begin(), temperature.end());
  r.t_max = *std::max_element(temperature.begin(), temperature.end());
  r.residual_strain = strain.back() - strain.front();
  // loop area: the path integral of strain dT (trapezoids), closed by the segment back to the start
  double area = 0;
  for (size_t i = 1; i <= n; ++i) {
    const size_t a = i - 1, b = i % n;
    area += 0.5 * (strain[a] + strain[b]) * (temperature[b] - temperature[a]);
  }
  r.loop_area = std::fabs(area);
  r.branches = monotonic_branches(temperature);
  r.alpha.assign(n, std::nan(""));
  for (ThermalBranch& br : r.branches) {
    std::vector<size_t> all;
    for (size_t i = br.first; i <= br.last; ++i) all.push_back(i);
    br.fit = fit_line(temperature, strain, all);
    for (size_t i = br.first; i <= br.last; ++i) {  // local slope: rows of this branch within +-window
      std::vector<size_t> near;
      for (size_t j = br.first; j <= br.last; ++j)
        if (std::fabs(temperature[j] - temperature[i]) <= window) near.push_back(j);
      if (near.size() >= 2) r.alpha[i] = fit_line(temperature, strain, near).slope;
    }
  }
  return r;
}

}  // namespace fj::post
