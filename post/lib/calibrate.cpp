#include "calibrate.h"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "text.h"

namespace fj::post {
namespace {

// A probe does not depend on the strength parameters: fixed values so that equal elastic
// parameters make equal jobs (and hit the simulation log).
Job job(Test test, LocalParams p) {
  if (test != Test::tension && test != Test::wst) p.sigma0 = 0, p.m = kInf, p.gI = 0;
  return {test, p};
}

struct Point {
  double u, f;  // search variable and measured quantity
};

// Measurement of a stage: the quantity from a simulation result.
using Quantity = std::function<double(const Measured&)>;

// The mean and sample standard deviation of a quantity over WSTs [first, last) (sd NaN for one).
std::pair<double, double> mean_sd(const std::vector<Measured>& r, size_t first, size_t last, double Measured::*q) {
  const double n = static_cast<double>(last - first);
  double sum = 0, sq = 0;
  for (size_t i = first; i < last; ++i) sum += r[i].*q;
  const double mean = sum / n;
  for (size_t i = first; i < last; ++i) sq += (r[i].*q - mean) * (r[i].*q - mean);
  return {mean, n > 1 ? std::sqrt(sq / (n - 1)) : kNaN};
}

// One WST measurement over its packings: the means of G_f and sigma_NT, their spreads, the run
// times summed.
Measured over_packings(const std::vector<Measured>& r, size_t first, size_t last) {
  if (last - first == 1) return r[first];
  Measured m = r[first];
  std::tie(m.gf, m.gf_sd) = mean_sd(r, first, last, &Measured::gf);
  std::tie(m.sigma_nt, m.sigma_nt_sd) = mean_sd(r, first, last, &Measured::sigma_nt);
  m.seconds = 0;
  for (size_t i = first; i < last; ++i) m.seconds += r[i].seconds;
  m.packings = static_cast<int>(last - first);
  return m;
}

// Runs the searches' jobs: a WST job becomes one simulation per packing (all in the same batch,
// side by side), answered as their mean; a failed simulation stops the calibration.
class Runner {
 public:
  Runner(const Evaluator& run, int& count, int wst_packings) : run_(run), count_(count), packings_(wst_packings) {}
  int simulations(const Job& j) const { return j.test == Test::wst ? packings_ : 1; }
  std::vector<Measured> operator()(const std::vector<Job>& jobs) {
    std::vector<Job> all;
    std::vector<size_t> first;
    for (const Job& j : jobs) {
      first.push_back(all.size());
      for (int k = 0; k < simulations(j); ++k) all.push_back({j.test, j.p, k});
    }
    first.push_back(all.size());
    count_ += static_cast<int>(all.size());
    const std::vector<Measured> r = run_(all);
    for (size_t i = 0; i < r.size(); ++i)
      if (!r[i].ok) throw std::runtime_error("simulation failed: " + r[i].error);
    std::vector<Measured> out;
    for (size_t i = 0; i < jobs.size(); ++i) out.push_back(over_packings(r, first[i], first[i + 1]));
    return out;
  }

 private:
  const Evaluator& run_;
  int& count_;
  int packings_;
};

// One stage's search: quantity(params(u)) = target for the search variable u in [ulo, uhi].
struct Search {
  std::string name, quantity;  // the parameter searched and the quantity it sets ("K*", "nu")
  Target target;
  Test test = Test::probe;
  std::function<void(LocalParams&, double)> set;  // the parameter from u (e.g. K* = exp(u))
  std::function<double(double)> shown;            // the parameter's value at u, for the report
  double u0 = 0, u1 = 0, ulo = 0, uhi = 0;        // first two points, bounds
  Quantity q;
  bool proportional = false;  // quantity proportional to exp(u): one proportional step first
  bool start_alone = false;   // run u0 alone first (a later round, likely on target already)
  bool increasing = true;     // the quantity rises with u
};

// Solves a Search for a monotonic relation, from two first points run side by side (u0, u1),
// then secant steps (regula falsi once bracketed, bisection when a step would leave the
// bracket). Reports the range seen when the target lies beyond a bound. `last` receives the
// measurement at the parameter found.
class Solver {
 public:
  Solver(const Search& sp, LocalParams& p, Runner& run) : sp_(sp), p_(p), run_(run) {
    s_.name = sp.name, s_.quantity = sp.quantity, s_.target = sp.target.value;
  }
  Stage solve(int max_steps, Measured& last);

 private:
  LocalParams params(double u) const { LocalParams x = p_; sp_.set(x, u); return x; }
  double err(double f) const { return target_error(sp_.target, f); }
  bool on_target(size_t i) const { return std::abs(err(pts_[i].f)) <= sp_.target.tol; }
  bool off_target(size_t i) const { return std::abs(err(pts_[i].f)) > sp_.target.tol; }  // false for NaN, unlike !on_target
  void first_points();
  void measure(double u);
  size_t best() const;
  void finish(size_t b, Measured& last);
  Stage finished(size_t b, Measured& last);
  Stage unreachable_at_bound(size_t b, Measured& last);
  Stage unreachable_over_range(Measured& last);
  double step_from_single_point(size_t b) const;
  bool bracket(const Point*& a, const Point*& c) const;
  std::optional<double> secant_step() const;

  const Search& sp_;
  LocalParams& p_;
  Runner& run_;
  std::vector<Point> pts_;
  std::vector<Measured> measured_;  // the simulation behind each point
  Stage s_;
};

Stage Solver::solve(int max_steps, Measured& last) {
  first_points();
  for (int step = 0;; ++step) {
    const size_t b = best();
    if (on_target(b) || step >= max_steps) return finished(b, last);
    if (pts_.size() < 2) {  // single start point: step towards the target by 10 % of the range
      if (!off_target(b)) return finished(b, last);
      const double u = step_from_single_point(b);
      if (u == pts_[b].u) return unreachable_at_bound(b, last);
      measure(u);
      continue;
    }
    const std::optional<double> u = secant_step();
    if (!u) return unreachable_over_range(last);
    measure(*u);
  }
}

// The first two points side by side; in a later round the start is likely on target already, so
// it runs alone first and the partner only if it is not; a proportional quantity's second point
// lands on the target if the law holds.
void Solver::first_points() {
  const Search& sp = sp_;
  std::vector<double> us = {sp.u0};
  if (sp.u1 != sp.u0 && !sp.proportional && !sp.start_alone) us.push_back(sp.u1);
  std::vector<Job> jobs;
  for (double u : us) jobs.push_back(job(sp.test, params(u)));
  const std::vector<Measured> res = run_(jobs);
  for (const Job& j : jobs) s_.simulations += run_.simulations(j);
  for (size_t i = 0; i < us.size(); ++i) pts_.push_back({us[i], sp.q(res[i])}), measured_.push_back(res[i]);
  if (sp.start_alone && !sp.proportional && sp.u1 != sp.u0 && off_target(0)) measure(sp.u1);
  if (sp.proportional && off_target(0) && pts_[0].f > 0)
    measure(std::clamp(sp.u0 + std::log(sp.target.value / pts_[0].f), sp.ulo, sp.uhi));
}

// One simulation at u, its point appended.
void Solver::measure(double u) {
  const Job j = job(sp_.test, params(u));
  const std::vector<Measured> r = run_({j});
  s_.simulations += run_.simulations(j);
  pts_.push_back({u, sp_.q(r[0])}), measured_.push_back(r[0]);
}

size_t Solver::best() const {
  size_t b = 0;
  for (size_t i = 1; i < pts_.size(); ++i)
    if (std::abs(err(pts_[i].f)) < std::abs(err(pts_[b].f))) b = i;
  return b;
}

// The parameter of point b into p and the stage's result.
void Solver::finish(size_t b, Measured& last) {
  sp_.set(p_, pts_[b].u);
  s_.value = sp_.shown(pts_[b].u), s_.achieved = pts_[b].f, s_.error = err(pts_[b].f);
  s_.reached = std::abs(s_.error) <= sp_.target.tol;
  last = measured_[b];
}

Stage Solver::finished(size_t b, Measured& last) {
  finish(b, last);
  if (!s_.reached) s_.note = "not reached in " + std::to_string(s_.simulations) + " simulations";
  return s_;
}

Stage Solver::unreachable_at_bound(size_t b, Measured& last) {
  finish(b, last);
  s_.reachable = false, s_.range_lo = s_.range_hi = pts_[b].f;
  s_.note = "unreachable: " + sp_.quantity + " is " + std::to_string(pts_[b].f) + " at the bound of the " + sp_.name + " range";
  return s_;
}

Stage Solver::unreachable_over_range(Measured& last) {
  double lo = pts_[0].f, hi = pts_[0].f;
  for (const auto& pt : pts_) lo = std::min(lo, pt.f), hi = std::max(hi, pt.f);
  finish(best(), last);
  s_.reachable = false, s_.range_lo = lo, s_.range_hi = hi;
  std::ostringstream n;
  n << "unreachable: " << sp_.quantity << " spans [" << lo << ", " << hi << "] over the " << sp_.name << " range searched";
  s_.note = n.str();
  return s_;
}

// 10 % of the range from the single point b towards the target along the monotonic relation.
double Solver::step_from_single_point(size_t b) const {
  const bool up = (pts_[b].f < sp_.target.value) == sp_.increasing;
  return std::clamp(pts_[b].u + 0.1 * (sp_.uhi - sp_.ulo) * (up ? 1 : -1), sp_.ulo, sp_.uhi);
}

// The two points closest in u that bracket the target (true), else the two latest (false).
bool Solver::bracket(const Point*& a, const Point*& c) const {
  a = c = nullptr;
  const double t = sp_.target.value;
  for (size_t i = 0; i < pts_.size(); ++i)
    for (size_t j = 0; j < pts_.size(); ++j)
      if (i != j && pts_[i].f < t && pts_[j].f > t && (!a || std::abs(pts_[i].u - pts_[j].u) < std::abs(a->u - c->u)))
        a = &pts_[i], c = &pts_[j];
  if (a) return true;
  a = &pts_[pts_.size() - 2], c = &pts_[pts_.size() - 1];
  return false;
}

// The next u: secant through the bracket (bisection when it would leave it) or the two latest
// points; none when it repeats a point unbracketed (at a bound, the target out of reach).
std::optional<double> Solver::secant_step() const {
  const Point* a = nullptr;
  const Point* c = nullptr;
  const bool bracketed = bracket(a, c);
  const double slope = (c->f - a->f) / (c->u - a->u);
  double u;
  if (!std::isfinite(slope) || slope == 0) {
    u = bracketed ? 0.5 * (a->u + c->u) : std::clamp(c->u + (c->u - a->u), sp_.ulo, sp_.uhi);
  } else {
    u = c->u + (sp_.target.value - c->f) / slope;
    const double lo = std::min(a->u, c->u), hi = std::max(a->u, c->u);
    if (bracketed && !(u > lo && u < hi)) u = 0.5 * (lo + hi);
  }
  u = std::clamp(u, sp_.ulo, sp_.uhi);
  bool repeat = false;
  for (const auto& pt : pts_) repeat = repeat || std::abs(pt.u - u) <= 1e-12 * (std::abs(u) + 1e-300);
  if (repeat && !bracketed) return std::nullopt;
  return repeat ? 0.5 * (a->u + c->u) : u;
}

Stage solve(const Search& sp, LocalParams& p, Runner& run, int max_steps, Measured& last) {
  return Solver(sp, p, run).solve(max_steps, last);
}

double quantity_E(const Measured& m) { return m.E; }
double quantity_nu(const Measured& m) { return m.nu; }
double quantity_strength(const Measured& m) { return m.strength; }
double quantity_es_ratio(const Measured& m) { return m.es_ratio; }
double quantity_gf(const Measured& m) { return m.gf; }

// A search in u = ln of the parameter `field` (the parameter shown as exp(u)).
Search log_search(const std::string& name, const std::string& quantity, const Target& t, Test test,
                  double LocalParams::*field, const Quantity& q) {
  Search s;
  s.name = name, s.quantity = quantity, s.target = t, s.test = test, s.q = q;
  s.set = [field](LocalParams& x, double u) { x.*field = std::exp(u); };
  s.shown = [](double u) { return std::exp(u); };
  return s;
}

// Over e^-10..e^10 of the start, the quantity nearly proportional to the parameter (E_ap to E*,
// the strength to sigma0): one proportional step first.
Search proportional_search(const std::string& name, const std::string& quantity, const Target& t, Test test,
                           double LocalParams::*field, double start, const Quantity& q) {
  Search s = log_search(name, quantity, t, test, field, q);
  s.u0 = s.u1 = std::log(start), s.ulo = s.u0 - 10, s.uhi = s.u0 + 10;
  s.proportional = true;
  return s;
}

// K* for Poisson's ratio: secant in ln K* from K* and 2 K*, within [K_lo, K_hi] (nu rises with K*).
Search stiffness_ratio_search(const Target& t, double K, const Limits& lim, bool later_round) {
  Search s = log_search("K*", "nu", t, Test::probe, &LocalParams::K, quantity_nu);
  s.u0 = std::log(K), s.u1 = std::min(std::log(K * 2), std::log(lim.K_hi));
  s.ulo = std::log(lim.K_lo), s.uhi = std::log(lim.K_hi);
  s.start_alone = later_round;
  return s;
}

// Weibull modulus for E_s / E_ap: secant in u = 1 / m (u = 0: uniform, m = inf) within
// [0, 1 / m_lo]; E_s / E_ap falls with u.
Search weibull_search(const Target& t, double m, const Limits& lim, bool later_round) {
  Search s;
  s.name = "m", s.quantity = "E_s/E_ap", s.target = t, s.test = Test::tension;
  s.set = [](LocalParams& x, double u) { x.m = u > 0 ? 1 / u : kInf; };
  s.shown = [](double u) { return u > 0 ? 1 / u : kInf; };
  s.u0 = std::isinf(m) ? 0 : 1 / m, s.u1 = std::isinf(m) ? 0.2 : 1 / std::max(m / 2, lim.m_lo);
  s.ulo = 0, s.uhi = 1 / lim.m_lo;
  s.q = quantity_es_ratio;
  s.start_alone = later_round, s.increasing = false;
  return s;
}

}  // namespace


std::string log_line(const std::string& key, const Measured& m) {
  const std::string wst = std::isfinite(m.gf)
                              ? " gf " + number_text(m.gf, 17) + " sigma_nt " + number_text(m.sigma_nt, 17)
                              : std::string();
  return key + " | E " + number_text(m.E, 17) + " nu " + number_text(m.nu, 17) + " strength " + number_text(m.strength, 17) +
         " es_ratio " + number_text(m.es_ratio, 17) + " seconds " + number_text(m.seconds, 4) + wst + " end";
}

namespace {
// Reads "NAME VALUE ... end" into m; "" or why the results are not whole.
std::string parse_results(const std::string& text, Measured& m) {
  // the first five are in every line; gf and sigma_nt in a WST's only
  static const char* kNames[7] = {"E", "nu", "strength", "es_ratio", "seconds", "gf", "sigma_nt"};
  double* slots[7] = {&m.E, &m.nu, &m.strength, &m.es_ratio, &m.seconds, &m.gf, &m.sigma_nt};
  bool seen[7] = {false, false, false, false, false, false, false};
  std::istringstream r(text);
  std::string k, value, rest;
  while (r >> k && k != "end") {
    const auto* it = std::find_if(std::begin(kNames), std::end(kNames), [&](const char* n) { return k == n; });
    if (it == std::end(kNames)) return "unknown name '" + k + "'";
    const size_t i = static_cast<size_t>(it - std::begin(kNames));
    if (!(r >> value)) return "no value of " + k;
    char* end = nullptr;
    *slots[i] = std::strtod(value.c_str(), &end);  // accepts nan and inf, unlike >> double
    if (end == value.c_str() || *end != '\0') return k + " '" + value + "' is not a number";  // a torn or joined line
    if (seen[i]) return k + " given twice";
    seen[i] = true;
  }
  if (k != "end") return "no closing 'end' (cut off while it was written)";
  if (r >> rest) return "text after 'end'";  // two lines joined
  for (size_t i = 0; i < 5; ++i)
    if (!seen[i]) return std::string("no value of ") + kNames[i];
  if (seen[5] != seen[6]) return seen[5] ? "gf without sigma_nt" : "sigma_nt without gf";
  if (seen[5] && !std::isfinite(m.gf)) return "gf " + number_text(m.gf, 6) + " is not a finite result (a failed simulation)";
  if (!seen[5] && !std::isfinite(m.E)) return "E " + number_text(m.E, 6) + " is not a finite result (a failed simulation)";
  return "";
}
}  // namespace

bool parse_log_line(const std::string& line, std::string& key, Measured& m, std::string* why) {
  std::string problem;
  Measured x;
  const auto bar = line.find(" | ");
  if (bar == std::string::npos || line.find(" | ", bar + 3) != std::string::npos)
    problem = "not 'KEY | RESULTS' (one ' | ')";
  else
    problem = parse_results(line.substr(bar + 3), x);
  if (why) *why = problem;
  if (!problem.empty()) return false;
  x.ok = true;
  key = line.substr(0, bar), m = x;
  return true;
}

double target_error(const Target& t, double achieved) {
  return t.relative ? (achieved - t.value) / t.value : achieved - t.value;
}

Calibration calibrate(const Targets& tg, const LocalParams& start, const Evaluator& evaluator, const Limits& lim) {
  Calibration cal;
  cal.params = start;
  LocalParams& p = cal.params;
  if (tg.wst_packings < 1) throw std::invalid_argument("WST packings " + std::to_string(tg.wst_packings) + ": allowed >= 1");
  Runner run(evaluator, cal.simulations, tg.wst_packings);
  const bool brittle_strength = tg.strength.set && !tg.es_ratio.set;
  if (tg.gf.set && !(start.gI > 0 && std::isfinite(start.gI)))
    throw std::invalid_argument("a G_f target needs softening elements: a start G_I > 0 (got " + number_text(start.gI) + ")");

  // 1. installation gap: tension and compression probes side by side, the gap raised by 1.5x until
  //    their stiffnesses match (seed Fig. 4, step 1)
  if (tg.match_gap) {
    Stage s;
    s.name = "gap", s.quantity = "E_c/E_t", s.target = 1;
    const double g0 = p.gap;
    for (double g = g0; g <= g0 * lim.gap_hi_factor * (1 + 1e-12); g *= 1.5) {
      LocalParams x = p;
      x.gap = g;
      auto r = run({job(Test::probe, x), job(Test::compression, x)});
      s.simulations += 2;
      const double ratio = r[1].E / r[0].E;
      if (std::isnan(s.error) || std::abs(ratio - 1) < std::abs(s.error))  // keep the best gap tried
        s.value = g, s.achieved = ratio, s.error = ratio - 1;
      if (std::abs(ratio - 1) <= tg.gap_tol) { s.reached = true; break; }
    }
    p.gap = s.value;
    if (!s.reached) s.note = "compression and tension stiffness still differ at the largest gap searched (best gap kept)";
    cal.stages.push_back(s);
  }
  for (int round = 0; round < lim.max_rounds; ++round) {
    const size_t first = cal.stages.size();
    // 2. K* for Poisson's ratio (nu does not depend on E*): secant in ln K*
    if (tg.nu.set && tg.elastic == Test::probe)
      cal.stages.push_back(solve(stiffness_ratio_search(tg.nu, p.K, lim, round > 0), p, run, lim.max_steps, cal.elastic));
    // 3. E*: E_ap is proportional to E* (one proportional step, then secant in ln-ln)
    if (tg.E.set) {
      const Test t = tg.elastic;
      cal.stages.push_back(solve(proportional_search("E*", "E", tg.E, t, &LocalParams::E, p.E, quantity_E), p, run,
                                 lim.max_steps, t == Test::tension ? cal.tension : cal.elastic));
    }
    // 4. local tensile strength (uniform) for the apparent strength: nearly proportional
    if (brittle_strength)
      cal.stages.push_back(solve(proportional_search(std::isinf(p.m) ? "t" : "sigma0", "strength", tg.strength, Test::tension,
                                                     &LocalParams::sigma0, p.sigma0, quantity_strength),
                                 p, run, lim.max_steps, cal.tension));
    // 5. Weibull modulus for E_s / E_ap (falls with 1/m), then 6. sigma0 for the strength
    if (tg.es_ratio.set) {
      cal.stages.push_back(solve(weibull_search(tg.es_ratio, p.m, lim, round > 0), p, run, lim.max_steps, cal.tension));
      if (tg.strength.set)
        cal.stages.push_back(solve(proportional_search("sigma0", "strength", tg.strength, Test::tension, &LocalParams::sigma0,
                                                       p.sigma0, quantity_strength),
                                   p, run, lim.max_steps, cal.tension));
    }
    // 7. the softening elements' G_I for the WST's G_f: G_f grows nearly in proportion to G_I
    //    (the energy of the crack's elements; the strength moves with G_I too, hence the rounds)
    if (tg.gf.set)
      cal.stages.push_back(solve(proportional_search("G_I", "G_f", tg.gf, Test::wst, &LocalParams::gI, p.gI, quantity_gf), p,
                                 run, lim.max_steps, cal.wst));
    // check every target at the final parameters (cached simulations cost nothing)
    std::vector<Job> jobs;
    const bool elastic_probe = (tg.E.set || tg.nu.set) && tg.elastic == Test::probe;
    const bool tension = tg.strength.set || tg.es_ratio.set || (tg.E.set && tg.elastic == Test::tension);
    if (elastic_probe) jobs.push_back(job(Test::probe, p));
    if (tension) jobs.push_back(job(Test::tension, p));
    if (tg.gf.set) jobs.push_back(job(Test::wst, p));
    auto r = run(jobs);
    if (elastic_probe) cal.elastic = r[0];
    if (tension) cal.tension = r[elastic_probe ? 1 : 0];
    if (tg.gf.set) cal.wst = r.back();
    const Measured& el = tg.elastic == Test::probe ? cal.elastic : cal.tension;
    bool all = true;
    auto ok = [&](const Target& t, double v) { return !t.set || std::abs(target_error(t, v)) <= t.tol; };
    all = ok(tg.E, el.E) && ok(tg.nu, el.nu) && ok(tg.strength, cal.tension.strength) && ok(tg.es_ratio, cal.tension.es_ratio) &&
          ok(tg.gf, cal.wst.gf);
    if (tg.match_gap) all = all && cal.stages.front().reached;
    bool any_unreachable = false;
    for (size_t i = first; i < cal.stages.size(); ++i) any_unreachable = any_unreachable || !cal.stages[i].reachable;
    cal.all_reached = all;
    if (all || any_unreachable) break;
  }
  return cal;
}

}  // namespace fj::post
