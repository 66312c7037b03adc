#include "fix_flatjoint_weibull.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>

#include "atom.h"
#include "error.h"
#include "flatjoint_messages.h"
#include "fnv1a.h"
#include <mpi.h>
#include <algorithm>

namespace fjl {

namespace {
constexpr const char* kUsage =
    "fix ID group flatjoint/weibull seed S m M sigma0 X [scatter tensile|cohesion|both] "
    "[pair I J m M sigma0 X ...]";

bool parse_double(const char* s, double& v) {
  if (!strcmp(s, "inf") || !strcmp(s, "INF")) {
    v = std::numeric_limits<double>::infinity();
    return true;
  }
  char* end = nullptr;
  v = strtod(s, &end);
  return end && *end == '\0' && end != s;
}

// A whole decimal number in [lo, hi], nothing else (no fraction, no clamping at overflow).
bool parse_integer(const char* s, long long lo, long long hi, long long& v) {
  char* end = nullptr;
  errno = 0;
  v = strtoll(s, &end, 10);
  return end != s && *end == '\0' && errno != ERANGE && v >= lo && v <= hi;
}
}  // namespace

void FixFlatJointWeibull::fail(const std::string& what) const {
  refuse(lmp, "fix flatjoint/weibull: " + what + " (usage: " + kUsage + ")");
  __builtin_unreachable();
}

fj::WeibullLaw FixFlatJointWeibull::parse_law(int narg, char** arg, int& iarg, const std::string& where) const {
  fj::WeibullLaw law{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  for (int k = 0; k < 2; ++k) {
    if (iarg + 1 >= narg) fail(where + ": m and sigma0 both needed");
    const std::string key = arg[iarg];
    double v;
    if (!parse_double(arg[iarg + 1], v)) fail(where + ": " + key + " " + arg[iarg + 1] + " is not a number");
    if (key == "m" && std::isnan(law.m)) law.m = v;
    else if (key == "sigma0" && std::isnan(law.scale)) law.scale = v;
    else fail(where + ": expected m and sigma0 once each, got " + key);
    iarg += 2;
  }
  const std::string why = fj::check(law);
  if (!why.empty()) fail(where + ": " + why);
  return law;
}

FixFlatJointWeibull::FixFlatJointWeibull(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  std::set<std::string> seen;
  bool have_law = false;
  int iarg = 3;
  std::ostringstream sig;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "seed") {
      if (seen.count(key)) fail("keyword seed given twice");
      if (iarg + 1 >= narg) fail("seed needs a value");
      long long s = 0;
      if (!parse_integer(arg[iarg + 1], 1, std::numeric_limits<long long>::max(), s))
        fail(std::string("seed ") + arg[iarg + 1] + ": must be an integer in 1.." +
             std::to_string(std::numeric_limits<long long>::max()));
      seed_ = static_cast<uint64_t>(s);
      iarg += 2;
    } else if (key == "m" || key == "sigma0") {
      if (have_law) fail("keywords m and sigma0 given twice");
      global_ = parse_law(narg, arg, iarg, "global law");
      have_law = true;
      continue;
    } else if (key == "scatter") {
      if (seen.count(key)) fail("keyword scatter given twice");
      if (iarg + 1 >= narg) fail("scatter needs a value");
      const std::string v = arg[iarg + 1];
      if (v == "tensile") scatter_ = kTensile;
      else if (v == "cohesion") scatter_ = kCohesion;
      else if (v == "both") scatter_ = kBoth;
      else fail("scatter " + v + ": allowed tensile, cohesion, both");
      iarg += 2;
    } else if (key == "pair") {
      if (iarg + 2 >= narg) fail("pair needs two atom types");
      long long ti = 0, tj = 0;
      if (!parse_integer(arg[iarg + 1], 1, atom->ntypes, ti) || !parse_integer(arg[iarg + 2], 1, atom->ntypes, tj))
        fail(std::string("pair ") + arg[iarg + 1] + " " + arg[iarg + 2] + ": atom types must be integers in 1.." +
             std::to_string(atom->ntypes));
      const int i = static_cast<int>(ti), j = static_cast<int>(tj);
      iarg += 3;
      const fj::WeibullLaw law = parse_law(narg, arg, iarg, "pair " + std::to_string(i) + " " + std::to_string(j));
      for (const PairLaw& p : pairs_)
        if ((p.i == i && p.j == j) || (p.i == j && p.j == i))
          fail("pair " + std::to_string(i) + " " + std::to_string(j) + " given twice");
      pairs_.push_back({i, j, law});
      sig << " pair " << i << " " << j << " " << law.m << " " << law.scale;
      continue;
    } else {
      fail("unknown keyword " + key);
    }
    seen.insert(key);
  }
  if (!seed_) fail("missing keyword seed");
  if (!have_law) fail("missing keywords m and sigma0");
  sig << seed_ << " " << global_.m << " " << global_.scale << " " << scatter_;
  // 52-bit FNV-1a of the parameters: exact as a double in the restart file
  const std::string text = sig.str();
  signature_ = fj::signature52(fj::fnv1a(text.data(), text.size()));
}

void FixFlatJointWeibull::init() {
  ntypes_ = atom->ntypes;
  table_.assign((ntypes_ + 1) * (ntypes_ + 1), global_);
  for (const PairLaw& p : pairs_) {
    if (p.i > ntypes_ || p.j > ntypes_)
      fail("pair " + std::to_string(p.i) + " " + std::to_string(p.j) + ": the box has " +
           std::to_string(ntypes_) + " atom types");
    table_[p.i * (ntypes_ + 1) + p.j] = table_[p.j * (ntypes_ + 1) + p.i] = p.law;
  }
}

const fj::WeibullLaw& FixFlatJointWeibull::law(int itype, int jtype) const {
  return table_[itype * (ntypes_ + 1) + jtype];
}

void FixFlatJointWeibull::draw(int itype, int jtype, long tag_a, long tag_b, double& tensile,
                               double& cohesion) const {
  const fj::WeibullLaw& l = law(itype, jtype);
  const double value = l.quantile(fj::bond_uniform(seed_, tag_a, tag_b));
  switch (scatter_) {
    case kTensile: tensile = value; break;
    case kCohesion: cohesion = value; break;
    case kBoth:  // one draw scales both: t = sigma_0 w, c = c_deck w
      cohesion *= value / l.scale;
      tensile = value;
      break;
  }
}

std::string FixFlatJointWeibull::describe() const {
  std::ostringstream s;
  s << "seed " << seed_ << ", scatter " << (scatter_ == kTensile ? "tensile" : scatter_ == kCohesion ? "cohesion" : "both");
  return s.str();
}

void FixFlatJointWeibull::begin_installation() { drawn_.assign((ntypes_ + 1) * (ntypes_ + 1), Drawn{}); }

void FixFlatJointWeibull::record(int itype, int jtype, double tensile, double cohesion) {
  if (drawn_.empty()) begin_installation();
  const double v = scatter_ == kCohesion ? cohesion : tensile;
  Drawn& s = drawn_[std::min(itype, jtype) * (ntypes_ + 1) + std::max(itype, jtype)];
  s.n += 1;
  s.sum += v;
  s.sum2 += v * v;
  s.min = std::min(s.min, v);
  s.max = std::max(s.max, v);
}

void FixFlatJointWeibull::report_installation() {
  // drawn values beside the law's own mean and CoV (seed D3.1 section 4.1; docs/formulas.md)
  if (drawn_.empty()) begin_installation();
  const int n = ntypes_ + 1;
  for (int i = 1; i < n; ++i)
    for (int j = i; j < n; ++j) {
      const Drawn& s = drawn_[i * n + j];
      double sums[3] = {s.n, s.sum, s.sum2}, all[3], lo, hi;
      MPI_Allreduce(sums, all, 3, MPI_DOUBLE, MPI_SUM, world);
      MPI_Allreduce(&s.min, &lo, 1, MPI_DOUBLE, MPI_MIN, world);
      MPI_Allreduce(&s.max, &hi, 1, MPI_DOUBLE, MPI_MAX, world);
      if (all[0] == 0) continue;
      const double mean = all[1] / all[0];
      const double cov = mean > 0 ? std::sqrt(std::max(0.0, all[2] / all[0] - mean * mean)) / mean : 0;
      const fj::WeibullLaw& l = law(i, j);
      say(lmp, "flatjoint/weibull: types " + std::to_string(i) + "-" + std::to_string(j) + ": " + num(all[0]) +
                   " bonds drawn (m " + num(l.m) + ", sigma0 " + num(l.scale) + ", " + describe() + "): mean " +
                   num(mean) + " (law " + num(l.mean()) + "), CoV " + num(cov) + " (law " + num(l.cov()) +
                   "), min " + num(lo) + ", max " + num(hi));
    }
  drawn_.clear();
}

}  // namespace fjl
