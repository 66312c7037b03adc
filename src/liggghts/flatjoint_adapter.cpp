#include "flatjoint_adapter.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "fix_contact_history.h"
#include "fix_flatjoint_continuation.h"
#include "contact_model_constants.h"
#include "error.h"
#include "fix_flatjoint_ledger.h"
#include "fix_flatjoint_weibull.h"
#include "fnv1a.h"
#include "fix_property_global.h"
#include "force.h"
#include "modify.h"
#include "neighbor.h"
#include "pair_gran.h"
#include "update.h"

#include "pointers.h"
using namespace LAMMPS_NS;
#include "contact_model_base.h"  // needs LAMMPS_NS names in scope
using LIGGGHTS::ContactModels::ForceData;
using LIGGGHTS::ContactModels::SurfacesCloseData;
using LIGGGHTS::ContactModels::SurfacesIntersectData;

namespace fjl {

namespace {

constexpr const char* kCaller = "pair_style gran ... cohesion flatjoint";
constexpr double kPi = 3.14159265358979323846;
// A time step is accepted up to this fraction of the critical one unless the deck sets
// flatjointTimestepFraction (docs/cohesion_flatjoint.md, "Time step").
constexpr double kDefaultSafeFraction = 1.0;
constexpr double kMaxSafeFraction = 4.0;

// Bonds may move at most this fraction of the bond range in one step (a blow-up otherwise).
constexpr double kBlowUpFraction = 0.5;

std::map<LAMMPS*, FlatJointBond*>& instances() {
  static std::map<LAMMPS*, FlatJointBond*> m;
  return m;
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

void say(LAMMPS* lmp, const std::string& line) {
  if (lmp->comm->me != 0) return;
  if (lmp->screen) fprintf(lmp->screen, "%s\n", line.c_str());
  if (lmp->logfile) fprintf(lmp->logfile, "%s\n", line.c_str());
}

// A message from the one rank that found the fault, on the screen and in the log and flushed
// before error->one aborts (MPI_Abort does not flush a buffered stdout), then the abort.
[[noreturn]] void stop_here(LAMMPS* lmp, const std::string& msg) {
  for (FILE* f : {lmp->screen, lmp->logfile})
    if (f) {
      fprintf(f, "ERROR on proc %d: %s\n", lmp->comm->me, msg.c_str());
      fflush(f);
    }
  if (stdout != lmp->screen) fflush(stdout);
  lmp->error->one(FLERR, msg.c_str());
  __builtin_unreachable();
}

// The largest time step that prints to 6 significant digits and is still <= limit.
std::string accepted_step(double limit) {
  const int e = static_cast<int>(std::floor(std::log10(limit))) - 5;
  for (double m = std::floor(limit / std::pow(10.0, e)); m > 0; m -= 1) {
    char b[32];
    snprintf(b, sizeof b, "%.6g", m * std::pow(10.0, e));
    if (strtod(b, nullptr) <= limit) return b;
  }
  return num(limit);
}

FixPropertyGlobal* find_property(LAMMPS* lmp, const char* name) {
  for (int k = 0; k < lmp->modify->nfix; ++k) {
    Fix* f = lmp->modify->fix[k];
    if (strcmp(f->style, "property/global") != 0) continue;
    FixPropertyGlobal* p = static_cast<FixPropertyGlobal*>(f);
    if (p->check_fix(name, "scalar", 0, 0, kCaller, false) ||
        p->check_fix(name, "vector", 0, 0, kCaller, false) ||
        p->check_fix(name, "peratomtypepair", 0, 0, kCaller, false))
      return p;
  }
  return nullptr;
}

}  // namespace

FlatJointBond::FlatJointBond(LAMMPS* lmp, LIGGGHTS::IContactHistorySetup* hsetup,
                             LIGGGHTS::ContactModels::ContactModelBase* cmb)
    : Pointers(lmp) {
  // one table declares the per-bond history (fj::history_names); no slot flips sign:
  // every value is kept in the canonical lower-tag-first orientation.
  const std::vector<std::string> names = fj::history_names();
  for (size_t k = 0; k < names.size(); ++k) {
    const int off = hsetup->add_history_value(names[k], "0");
    if (k == 0) offset_ = off;
  }
  cmb->add_history_offset("flatjoint", offset_);
  instances()[lmp] = this;
  static long serials = 0;
  serial_ = ++serials;
  // read_restart unpacks contact history (pair init_style) before connectToProperties runs:
  // make its pages fit already, with room for the other models' few history values
  const int dnum_bound = fj::slot::kSize + 32;
  if (static_cast<long>(neighbor->oneatom) * dnum_bound > neighbor->pgsize) {
    neighbor->oneatom = neighbor->pgsize / dnum_bound;
    neighbor->old_oneatom = neighbor->oneatom;
  }
}

FlatJointBond::~FlatJointBond() {
  auto it = instances().find(lmp);
  if (it != instances().end() && it->second == this) instances().erase(it);
}

FlatJointBond* FlatJointBond::of(LAMMPS* lmp) {
  auto it = instances().find(lmp);
  return it == instances().end() ? nullptr : it->second;
}

// ------------------------------------------------------------------ init

void FlatJointBond::connectToProperties(PropertyRegistry&) {
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "pair_style gran ... cohesion flatjoint: atom_style must carry radius, "
                      "rmass, omega and torque (use atom_style granular or sphere)");
  if (atom->map_style == 0)
    error->all(FLERR, "pair_style gran ... cohesion flatjoint: needs an atom map to find bond partners: "
                      "add 'atom_modify map array' (or hash) before the box is created");
  read_properties();

  // the ledger (restart-safe installation flag and totals): created once, restored by read_restart
  const int iledger = modify->find_fix(kLedgerId);
  if (iledger < 0) {
    const char* args[3] = {kLedgerId, "all", "flatjoint/ledger"};
    modify->add_fix(3, const_cast<char**>(args));
    ledger_ = static_cast<FixFlatJointLedger*>(modify->fix[modify->find_fix(kLedgerId)]);
  } else {
    ledger_ = static_cast<FixFlatJointLedger*>(modify->fix[iledger]);
  }
  if (exact_enabled_ && modify->find_fix(kContinuationId) < 0) {  // exact continuation of runs
    const char* args[3] = {kContinuationId, "all", "flatjoint/continuation"};
    modify->add_fix(3, const_cast<char**>(args));
  }
  if (ledger_->installed() &&
      (ledger_->rings() != layout_.rings() || ledger_->sectors() != layout_.sectors()))
    error->all(FLERR, ("pair_style gran ... cohesion flatjoint: flatjointElements " +
                       std::to_string(layout_.rings()) + " " + std::to_string(layout_.sectors()) +
                       " differs from the layout " + std::to_string(ledger_->rings()) + " " +
                       std::to_string(ledger_->sectors()) + " the bonds were installed with")
                          .c_str());
  claim_ledger();
  find_weibull();
  set_contact_range();
  fit_history_pages();
}

void FlatJointBond::claim_ledger() {
  if (ledger_->installed() && ledger_->owner() != 0 && ledger_->owner() != serial_)
    error->all(FLERR, ("pair_style gran ... cohesion flatjoint: pair_style was issued again after the bonds "
                       "were installed at step " + std::to_string(ledger_->install_step()) +
                       "; LIGGGHTS drops the contact history, and with it every bond, with the old pair "
                       "style: issue pair_style once (pair_coeff and the property fixes may change between runs)")
                          .c_str());
  ledger_->set_owner(serial_);
}

void FlatJointBond::find_weibull() {
  weibull_ = nullptr;
  for (int k = 0; k < modify->nfix; ++k) {
    if (strcmp(modify->fix[k]->style, "flatjoint/weibull") != 0) continue;
    if (weibull_) error->all(FLERR, "fix flatjoint/weibull: only one may be defined (use its pair keyword for type pairs)");
    weibull_ = static_cast<FixFlatJointWeibull*>(modify->fix[k]);
  }
  if (weibull_) weibull_->init();  // its per-type table is needed before Modify::init
  if (!ledger_->installed()) return;
  const double installed_with = ledger_->weibull_signature();
  if (weibull_ && installed_with == 0)
    error->all(FLERR, ("fix flatjoint/weibull: the bonds were installed at step " +
                       std::to_string(ledger_->install_step()) +
                       " without it; strengths are drawn once, at installation: define the fix "
                       "before the first run")
                          .c_str());
  if (weibull_ && installed_with != weibull_->signature())
    error->all(FLERR, ("fix flatjoint/weibull: the bonds were installed at step " +
                       std::to_string(ledger_->install_step()) +
                       " with other Weibull parameters; keep the fix as it was (or remove it: "
                       "the drawn strengths are in the restart file)")
                          .c_str());
}

void FlatJointBond::fit_history_pages() {
  dnum_ = static_cast<PairGran*>(force->pair)->dnum();
  // LIGGGHTS 3.8.0's fix contact/history allocates pages of neighbor->pgsize doubles for
  // chunks of oneatom x dnum doubles and crashes when a chunk does not fit a page; with a
  // bond's history (dnum ~ 90) the default 2000 x 90 > 100000. Lower 'one' to what fits.
  const int dnum = static_cast<PairGran*>(force->pair)->dnum();
  if (dnum > 0 && static_cast<long>(neighbor->oneatom) * dnum > neighbor->pgsize) {
    const int one = neighbor->pgsize / dnum;
    say(lmp, "flatjoint: neigh_modify one lowered from " + std::to_string(neighbor->oneatom) +
                 " to " + std::to_string(one) + " so that " + std::to_string(dnum) +
                 " history values per contact fit a page of " + std::to_string(neighbor->pgsize) +
                 " (raise neigh_modify page for more neighbours per atom)");
    neighbor->oneatom = one;
  }
  // Neighbor::init re-creates every list (dropping all contact history, hence every bond)
  // whenever oneatom/pgsize differ from old_oneatom/old_pgsize, and 3.8.0 updates those only
  // inside neigh_modify: after any 'neigh_modify one|page' each new run would lose the bonds.
  // The lists are (re)made at the first init anyway; mark the sizes as current.
  neighbor->old_oneatom = neighbor->oneatom;
  neighbor->old_pgsize = neighbor->pgsize;
}

void FlatJointBond::read_properties() {
  ntypes_ = atom->ntypes;
  const int n = ntypes_;
  laws_.assign((n + 1) * (n + 1), Law{});

  struct Spec {
    const char* name;
    double fj::Material::*field;
    bool required;
    double fallback;
  };
  const Spec specs[] = {
      {"flatjointYoungsModulus", &fj::Material::emod, true, 0},
      {"flatjointStiffnessRatio", &fj::Material::kratio, true, 0},
      {"flatjointTensileStrength", &fj::Material::tensile, true, 0},
      {"flatjointCohesion", &fj::Material::cohesion, true, 0},
      {"flatjointFrictionAngle", &fj::Material::friction_angle, true, 0},
      {"flatjointFriction", &fj::Material::friction, true, 0},
      {"flatjointInstallGap", &fj::Material::gap, true, 0},
      {"flatjointRadiusMultiplier", &fj::Material::radius_multiplier, false, 1.0},
  };
  for (const Spec& s : specs) {
    FixPropertyGlobal* p = find_property(lmp, s.name);
    if (!p && s.required)
      error->all(FLERR, (std::string(kCaller) + ": missing property " + s.name +
                         " (fix ID all property/global " + s.name + " peratomtypepair " +
                         std::to_string(n) + " <" + std::to_string(n * n) + " values>)")
                            .c_str());
    if (p && !p->check_fix(s.name, "peratomtypepair", n, n, kCaller, false))
      error->all(FLERR, (std::string(kCaller) + ": property " + s.name +
                         " must be peratomtypepair with " + std::to_string(n) + " x " +
                         std::to_string(n) + " values")
                            .c_str());
    for (int i = 1; i <= n; ++i)
      for (int j = 1; j <= n; ++j) {
        const double v = p ? p->compute_array(i - 1, j - 1) : s.fallback;
        if (p && v != p->compute_array(j - 1, i - 1))
          error->all(FLERR, (std::string(kCaller) + ": property " + s.name + " is not symmetric: types " +
                             std::to_string(i) + " " + std::to_string(j) + " give " + num(v) +
                             " and " + num(p->compute_array(j - 1, i - 1)))
                                .c_str());
        laws_[i * (n + 1) + j].m.*(s.field) = v;
      }
  }
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j) {
      Law& law = laws_[i * (n + 1) + j];
      const std::string why = fj::check(law.m);
      if (!why.empty())
        error->all(FLERR, (std::string(kCaller) + ": " + why + " (atom types " + std::to_string(i) +
                           " " + std::to_string(j) + ")")
                              .c_str());
      law.tan_phi = std::tan(law.m.friction_angle * kPi / 180.0);
    }

  int nr = 2, nal = 8;  // default 2 x 8 = 16 elements (seed D3.1, Fig. 1)
  if (FixPropertyGlobal* p = find_property(lmp, "flatjointElements")) {
    if (!p->check_fix("flatjointElements", "vector", 2, 0, kCaller, false) || p->size_vector != 2)
      error->all(FLERR, (std::string(kCaller) + ": property flatjointElements must be a vector of exactly 2 " +
                         "integers, N_r N_alpha (" + std::to_string(p->size_vector) + " given)")
                            .c_str());
    const double r = p->compute_vector(0), a = p->compute_vector(1);
    if (r != std::floor(r) || a != std::floor(a))
      error->all(FLERR, (std::string(kCaller) + ": flatjointElements " + num(r) + " " + num(a) +
                         ": element counts must be integers")
                            .c_str());
    nr = static_cast<int>(r);
    nal = static_cast<int>(a);
  }
  safe_fraction_ = kDefaultSafeFraction;
  if (FixPropertyGlobal* p = find_property(lmp, "flatjointTimestepFraction")) {
    if (!p->check_fix("flatjointTimestepFraction", "scalar", 0, 0, kCaller, false))
      error->all(FLERR, (std::string(kCaller) + ": property flatjointTimestepFraction must be a scalar").c_str());
    safe_fraction_ = p->compute_scalar();
    if (!(safe_fraction_ > 0 && safe_fraction_ <= kMaxSafeFraction))
      error->all(FLERR, (std::string(kCaller) + ": flatjointTimestepFraction " + num(safe_fraction_) +
                         ": allowed (0, " + num(kMaxSafeFraction) + "]")
                            .c_str());
    if (safe_fraction_ > 1.0)
      error->warning(FLERR, ("flatjoint: flatjointTimestepFraction " + num(safe_fraction_) +
                             " > 1 allows time steps above the critical one; runs may blow up")
                                .c_str());
  }
  exact_enabled_ = true;
  if (FixPropertyGlobal* p = find_property(lmp, "flatjointExactSums")) {
    const double v = p->check_fix("flatjointExactSums", "scalar", 0, 0, kCaller, false) ? p->compute_scalar() : -1;
    if (v != 0 && v != 1)
      error->all(FLERR, (std::string(kCaller) + ": property flatjointExactSums must be a scalar 0 or 1 (" +
                         num(v) + " given)").c_str());
    exact_enabled_ = v == 1;
  }
  const std::string why = fj::Layout::check(nr, nal);
  if (!why.empty())
    error->all(FLERR, (std::string(kCaller) + ": flatjointElements: " + why).c_str());
  layout_ = fj::Layout(nr, nal);
  law_signature_ = property_signature(nr, nal);
}

// What the forces depend on besides the atoms, for the exact continuation of a run (fix
// flatjoint/continuation): the element layout, the flat-joint laws and the values of every
// property/global fix (the deck's other contact models read theirs there too).
double FlatJointBond::property_signature(int nr, int nal) const {
  std::uint64_t h = fj::fnv1a(&nr, sizeof nr);
  h = fj::fnv1a(&nal, sizeof nal, h);
  for (const Law& l : laws_) h = fj::fnv1a(&l.m, sizeof l.m, h);
  auto add = [&h](double v) { h = fj::fnv1a(&v, sizeof v, h); };
  for (int k = 0; k < modify->nfix; ++k) {
    Fix* f = modify->fix[k];
    if (strcmp(f->style, "property/global") != 0) continue;
    h = fj::fnv1a(f->id, strlen(f->id) + 1, h);
    if (f->scalar_flag) add(f->compute_scalar());
    if (f->vector_flag)
      for (int i = 0; i < f->size_vector; ++i) add(f->compute_vector(i));
    if (f->array_flag)
      for (int i = 0; i < f->size_array_rows; ++i)
        for (int j = 0; j < f->size_array_cols; ++j) add(f->compute_array(i, j));
  }
  return fj::signature52(h);
}

void FlatJointBond::set_contact_range() {
  double local[2] = {1e300, 0}, global[2];  // smallest radius, -largest radius
  for (int i = 0; i < atom->nlocal; ++i) {
    local[0] = std::min(local[0], atom->radius[i]);
    local[1] = std::min(local[1], -atom->radius[i]);
  }
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MIN, world);
  const double rmin = global[0];
  if (rmin >= 1e300) return;  // no atoms yet: the range is set at the next init
  set_force_scales(-global[1]);
  scales_set_ = true;
  double gmax = 0;
  for (const Law& l : laws_) gmax = std::max(gmax, l.m.gap);
  // bonds are tracked up to a surface gap of 2 g_max + 0.05 R_min (docs: "bond range"); the
  // contact distance reaches 10 % beyond it, so every pair is still visited when it leaves
  range_gap_ = 2.0 * gmax + 0.05 * rmin;
  neighbor->register_contact_dist_factor(1.0 + 1.1 * range_gap_ / (2.0 * rmin));
}

void FlatJointBond::set_force_scales(double rmax) {
  // the force of a bond at unit strain, E*_max R_max^2, and its moment: the resolution of the
  // exact sums is ~1e-24 of these, their range 1e9 times them (exact_sum.h)
  double emax = 0;
  for (const Law& l : laws_) emax = std::max(emax, l.m.emod);
  sums_.set_scales(emax * rmax * rmax, emax * rmax * rmax * rmax);
}

// ------------------------------------------------------------------ per pass

void FlatJointBond::beginPass(SurfacesIntersectData& sidata) {
  setup_pass_ = sidata.computeflag && update->setupflag;
  installing_ = sidata.computeflag && ledger_ && !ledger_->installed();
  installed_here_ = 0;
  // the sums replace the pair style's own force update, unless something reads the per-contact
  // forces on their way (compute pair/gran/local, contact-force storage, CFD coupling, relax)
  PairGran* pg = static_cast<PairGran*>(force->pair);
  // (and not before the sums' scales are known: a deck that starts without atoms)
  exact_ = exact_enabled_ && scales_set_ && sidata.computeflag && !pg->cpl() && !pg->storeContactForces() &&
           !pg->storeContactForcesStress() && !pg->store_sum_normal_force();
  if (exact_) sums_.reserve(atom->nlocal);
  if (installing_) drawn_.assign((ntypes_ + 1) * (ntypes_ + 1), Drawn{});
  if (setup_pass_) {
    k_trans_.assign(atom->nlocal, 0.0);
    k_rot_.assign(atom->nlocal, 0.0);
  }
}

void FlatJointBond::endPass(SurfacesIntersectData&) {
  if (exact_) flush_sums();
  exact_ = false;
  if (installing_) {
    ledger_->add(FixFlatJointLedger::kInstalled, static_cast<double>(installed_here_));
    ledger_->mark_installed(update->ntimestep, layout_.rings(), layout_.sectors(),
                            weibull_ ? weibull_->signature() : 0.0);
    report_installation();
    if (weibull_) report_weibull();
    installing_ = false;
  }
  if (setup_pass_) check_time_step();
  setup_pass_ = false;
}

void FlatJointBond::report_installation() {
  double mine = static_cast<double>(installed_here_), all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  const double natoms = static_cast<double>(atom->natoms);
  say(lmp, "flatjoint: installed " + num(all) + " bonds at step " + std::to_string(update->ntimestep) +
               " (mean bond coordination " + num(natoms > 0 ? 2.0 * all / natoms : 0.0) + ", " +
               std::to_string(layout_.rings()) + " x " + std::to_string(layout_.sectors()) +
               " elements); no bond is installed later");
}

void FlatJointBond::report_weibull() {
  // drawn values beside the law's own mean and CoV (seed D3.1 section 4.1; docs/formulas.md)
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
      const fj::WeibullLaw& law = weibull_->law(i, j);
      say(lmp, "flatjoint/weibull: types " + std::to_string(i) + "-" + std::to_string(j) + ": " + num(all[0]) +
                   " bonds drawn (m " + num(law.m) + ", sigma0 " + num(law.scale) + ", " + weibull_->describe() +
                   "): mean " + num(mean) + " (law " + num(law.mean()) + "), CoV " + num(cov) + " (law " +
                   num(law.cov()) + "), min " + num(lo) + ", max " + num(hi));
    }
}

void FlatJointBond::check_time_step() {
  // dt_crit = min over bonded spheres of sqrt(m / sum k_t) and sqrt(I / sum k_r)
  // (Itasca PFC 6 documentation, "Timestep Determination": per-body stiffness sums)
  double local[2] = {1e300, 1e300};
  for (int i = 0; i < atom->nlocal; ++i) {
    if (k_trans_[i] <= 0) continue;
    const double m = atom->rmass[i], r = atom->radius[i];
    local[0] = std::min(local[0], std::sqrt(m / k_trans_[i]));
    local[1] = std::min(local[1], std::sqrt(0.4 * m * r * r / k_rot_[i]));
  }
  double global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MIN, world);
  if (global[0] >= 1e300) return;  // no bonds
  const double crit = std::min(global[0], global[1]);
  critical_dt_ = crit;
  const double dt = update->dt;
  say(lmp, "flatjoint: critical time step " + num(crit) + " s (translational " + num(global[0]) +
               " s, rotational " + num(global[1]) + " s); time step " + num(dt) + " s = " +
               num(dt / crit) + " of it (limit " + num(safe_fraction_) + ")");
  if (dt > safe_fraction_ * crit)
    error->all(FLERR, ("flatjoint: timestep " + num(dt) + " s is above the stable limit " +
                       num(safe_fraction_ * crit) + " s of the stiffest bond (critical time step " +
                       num(crit) + " s x safe fraction " + num(safe_fraction_) +
                       "); set timestep <= " + accepted_step(safe_fraction_ * crit))
                          .c_str());
}

void FlatJointBond::accumulate_stiffness(int a, int b, const fj::Pair& p, const fj::BondParams& bp) {
  const double dist = (p.x2 - p.x1).norm();
  const double c1 = 0.5 * (dist + p.r1 - p.r2), c2 = dist - c1;
  const int nlocal = atom->nlocal;
  if (a < nlocal) {
    const fj::Stiffness s = fj::bond_stiffness(bp, c1);
    k_trans_[a] += s.translational;
    k_rot_[a] += s.rotational;
  }
  if (b < nlocal) {
    const fj::Stiffness s = fj::bond_stiffness(bp, c2);
    k_trans_[b] += s.translational;
    k_rot_[b] += s.rotational;
  }
}

// ------------------------------------------------------------------ per pair

fj::BondParams FlatJointBond::params(int itype, int jtype, double r1, double r2) const {
  const Law& law = laws_[itype * (ntypes_ + 1) + jtype];
  return fj::make_params(law.m, law.tan_phi, r1, r2);
}

fj::Pair FlatJointBond::canonical_pair(int i, int j) const {
  const bool i_first = atom->tag[i] < atom->tag[j];
  return canonical_pair_ordered(i_first ? i : j, i_first ? j : i);
}

fj::Pair FlatJointBond::canonical_pair_ordered(int a, int b) const {
  fj::Pair p;
  p.x1 = fj::Vec3(atom->x[a][0], atom->x[a][1], atom->x[a][2]);
  p.x2 = fj::Vec3(atom->x[b][0], atom->x[b][1], atom->x[b][2]);
  p.w1 = fj::Vec3(atom->omega[a][0], atom->omega[a][1], atom->omega[a][2]);
  p.w2 = fj::Vec3(atom->omega[b][0], atom->omega[b][1], atom->omega[b][2]);
  p.r1 = atom->radius[a];
  p.r2 = atom->radius[b];
  return p;
}

bool FlatJointBond::is_owner_copy(int i, int j) const {
  // newton off: a pair with a ghost partner is computed on two ranks (or twice across a
  // periodic boundary); the copy whose owned atom has the lower tag is the one that counts
  return j < atom->nlocal || atom->tag[i] < atom->tag[j];
}

bool FlatJointBond::claims(SurfacesCloseData& d) {
  if (!d.contact_history) return false;
  double* h = d.contact_history + offset_;
  // the next neighbour's history follows this one: fetch its hot slots early (memory bound)
  __builtin_prefetch(h + dnum_);
  __builtin_prefetch(h + dnum_ + 8);
  __builtin_prefetch(h + dnum_ + 16);
  if (h[fj::slot::kFlag] == 1.0) return true;
  if (!installing_) return false;
  const Law& law = laws_[d.itype * (ntypes_ + 1) + d.jtype];
  const fj::Pair p = canonical_pair(d.i, d.j);
  // the two copies of a pair across a periodic boundary differ in the last bits of x2 - x1:
  // a tolerance of 1e-9 (R1 + R2) keeps them from disagreeing on an exactly touching pair
  if (!fj::within_installation_gap(p, law.m.gap + 1e-9 * (p.r1 + p.r2))) return false;
  double tensile = law.m.tensile, cohesion = law.m.cohesion;
  if (weibull_) weibull_->draw(d.itype, d.jtype, atom->tag[d.i], atom->tag[d.j], tensile, cohesion);
  fj::install(h, layout_, p, tensile, cohesion);
  if (is_owner_copy(d.i, d.j)) {
    ++installed_here_;
    if (weibull_) {
      const double v = weibull_->scatter() == FixFlatJointWeibull::kCohesion ? cohesion : tensile;
      Drawn& s = drawn_[std::min(d.itype, d.jtype) * (ntypes_ + 1) + std::max(d.itype, d.jtype)];
      s.n += 1;
      s.sum += v;
      s.sum2 += v * v;
      s.min = std::min(s.min, v);
      s.max = std::max(s.max, v);
    }
  }
  return true;
}

void FlatJointBond::non_finite(int a, int b) {
  char msg[512];
  snprintf(msg, sizeof msg,
           "flatjoint: non-finite force or torque (or one beyond 3e4 E*_max R_max^2, the range of the "
           "exact sums) in the contact between atoms %d and %d at step " BIGINT_FORMAT
           " (check the time step and the positions); the run stopped here",
           atom->tag[a], atom->tag[b], update->ntimestep);
  stop_here(lmp, msg);
}

void FlatJointBond::blow_up(int a, int b, double motion) {
  char msg[768];
  snprintf(msg, sizeof msg,
           "flatjoint: blow-up at step " BIGINT_FORMAT ": the bond between atoms %d and %d moved by %g m "
           "in one step, more than %g of its range %g m; the time step %g s is %g of the critical one "
           "%g s: lower it (or flatjointTimestepFraction); the run stopped here",
           update->ntimestep, atom->tag[a], atom->tag[b], motion, kBlowUpFraction, range_gap_,
           update->dt, critical_dt_ > 0 ? update->dt / critical_dt_ : 0.0, critical_dt_);
  stop_here(lmp, msg);
}

void FlatJointBond::blow_up_unseen(int a, int tag_b, double gap) {
  char msg[768];
  snprintf(msg, sizeof msg,
           "flatjoint: blow-up at step " BIGINT_FORMAT ": the bond between atoms %d and %d left its range "
           "%g m unseen, to a gap of %g m, within one step; the time step %g s is %g of the critical one "
           "%g s: lower it (or flatjointTimestepFraction); the run stopped here",
           update->ntimestep, atom->tag[a], tag_b, range_gap_, gap, update->dt,
           critical_dt_ > 0 ? update->dt / critical_dt_ : 0.0, critical_dt_);
  stop_here(lmp, msg);
}

void FlatJointBond::count_failures(const fj::Result& r) {
  ledger_->add(FixFlatJointLedger::kFailedTension, r.new_tension);
  ledger_->add(FixFlatJointLedger::kFailedShear, r.new_shear);
  ledger_->add(FixFlatJointLedger::kReleased, r.released);
  ledger_->add(FixFlatJointLedger::kFriction, r.friction);
}

void FlatJointBond::deliver(SurfacesCloseData& d, ForceData& fi, ForceData& fj_forces, bool opposite) {
  PairGran* pg = static_cast<PairGran*>(force->pair);
  const int i = d.i, j = d.j, nlocal = atom->nlocal;
  // the virial the pair style would have tallied from these forces (it now sees zeros)
  if (pg->evflag)
    pg->ev_tally_xyz(i, j, nlocal, 0, 0.0, 0.0, fi.delta_F[0], fi.delta_F[1], fi.delta_F[2], d.delta[0],
                     d.delta[1], d.delta[2]);
  const double relax_i = pg->relax(i), relax_j = j < nlocal ? pg->relax(j) : 1.0;
  bool ok;
  if (opposite && j < nlocal && relax_i == 1.0 && relax_j == 1.0) {  // a bond: f_j = -f_i exactly
    ok = sums_.add_pair(i, j, fi.delta_F, fi.delta_torque, fj_forces.delta_torque);
  } else {
    auto add = [&](int a, const ForceData& fd, double relax) {
      double f[3], t[3];
      for (int c = 0; c < 3; ++c) {
        f[c] = relax * fd.delta_F[c];
        t[c] = relax * fd.delta_torque[c];
      }
      return sums_.add(a, f, t);
    };
    ok = add(i, fi, relax_i) && (j >= nlocal || add(j, fj_forces, relax_j));
  }
  if (!ok) non_finite(i, j);
  fi.reset();
  fj_forces.reset();
  // delivered: the pair style has nothing left to add (it still adds the zeros of a touching pair)
  d.has_force_update = false;
}

void FlatJointBond::deliver_unbonded(SurfacesCloseData& d, ForceData& fi, ForceData& fj_forces) {
  if (exact_ && d.has_force_update) deliver(d, fi, fj_forces, false);
}

void FlatJointBond::flush_sums() {
  double** f = atom->f;
  double** t = atom->torque;
  for (int i = 0; i < atom->nlocal; ++i) {
    double fs[3], ts[3];
    sums_.take(i, fs, ts);
    for (int c = 0; c < 3; ++c) {
      f[i][c] += fs[c];
      t[i][c] += ts[c];
    }
  }
}

void FlatJointBond::retire_departed(bool in_run) {
  if (!in_run) retired_at_setup_ = 0;
  LAMMPS_NS::FixContactHistory* hist = static_cast<PairGran*>(force->pair)->get_fix_history();
  if (!hist || !ledger_ || !ledger_->installed() || offset_ < 0) return;
  const long step = static_cast<long>(update->ntimestep);
  double** x = atom->x;
  for (int i = 0; i < atom->nlocal; ++i)
    for (int k = 0; k < hist->n_partner(i); ++k) {
      double* h = hist->contacthistory(i, k) + offset_;
      if (h[fj::slot::kFlag] != 1.0) continue;
      const int tag_j = hist->partner(i, k);
      int j = atom->map(tag_j);
      double gap = 1e300;
      if (j >= 0) {
        j = domain->closest_image(i, j);
        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
        const double dist = std::sqrt(dx * dx + dy * dy + dz * dz), radsum = atom->radius[i] + atom->radius[j];
        if (dist < neighbor->contactDistanceFactor * radsum) continue;  // the pair loop sees it
        gap = dist - radsum;
      }
      // within a run a bond is retired while the pair is still visited (the contact distance
      // reaches 10 % beyond the range); one that left unseen jumped that margin in one step (a
      // partner not found at all was removed: lost through a boundary, deleted by a fix)
      if (in_run && j >= 0) blow_up_unseen(i, tag_j, gap);
      // a partner beyond the ghost cut-off is taken with this atom's type and radius for its
      // stiffness (docs: "Bond range")
      const int jtype = j >= 0 ? atom->type[j] : atom->type[i];
      const double rj = j >= 0 ? atom->radius[j] : atom->radius[i];
      const fj::Result r = fj::retire(h, params(atom->type[i], jtype, atom->radius[i], rj), layout_, step);
      if (atom->tag[i] < tag_j) count_failures(r);  // each bond once: on its lower tag's owner
      if (!in_run) ++retired_at_setup_;
    }
}

void FlatJointBond::apply(SurfacesCloseData& d, ForceData& fi, ForceData& fj_forces) {
  double* h = d.contact_history + offset_;
  const int i = d.i, j = d.j;
  const bool i_first = atom->tag[i] < atom->tag[j];
  const fj::Pair p = canonical_pair_ordered(i_first ? i : j, i_first ? j : i);
  const fj::BondParams bp = params(d.itype, d.jtype, p.r1, p.r2);
  const bool commit = d.computeflag && d.shearupdate;
  const long step = static_cast<long>(update->ntimestep);

  fj::Result r = fj::update(h, p, bp, layout_, update->dt, commit, step);
  // a bond that jumps a good part of its range in one step is integrating unstably (the first
  // step of a run may carry a displacement the deck made between runs)
  if (commit && r.motion > kBlowUpFraction * range_gap_ && update->ntimestep > update->firststep + 1)
    blow_up(i, j, r.motion);
  bool retire = false;
  if (commit && r.gap > range_gap_) {  // leaving the tracked range: whatever holds breaks
    const fj::Result b = fj::break_remaining(h, p, bp, layout_, step);
    r.new_tension += b.new_tension;
    r.released += b.released;
    r.force1 = b.force1;
    r.force2 = b.force2;
    r.torque1 = b.torque1;
    r.torque2 = b.torque2;
    retire = true;
  }
  if (!std::isfinite(r.force2.squaredNorm() + r.torque1.squaredNorm() + r.torque2.squaredNorm()))
    non_finite(i, j);

  ForceData& f1 = i_first ? fi : fj_forces;
  ForceData& f2 = i_first ? fj_forces : fi;
  for (int c = 0; c < 3; ++c) {
    f1.delta_F[c] += r.force1[c];
    f1.delta_torque[c] += r.torque1[c];
    f2.delta_F[c] += r.force2[c];
    f2.delta_torque[c] += r.torque2[c];
  }
  if (d.contact_flags) *d.contact_flags |= LIGGGHTS::ContactModels::CONTACT_COHESION_MODEL;
  if (exact_) deliver(d, fi, fj_forces, true);
  else d.has_force_update = true;

  if (commit && (r.new_tension || r.new_shear || r.friction > 0) && is_owner_copy(i, j)) count_failures(r);
  if (setup_pass_) accumulate_stiffness(i_first ? i : j, i_first ? j : i, p, bp);
  if (retire) {
    // a fully broken bond out of range is forgotten: the pair meets again, if ever, as an
    // unbonded contact of the deck's models, and LIGGGHTS drops the history at the next build
    h[fj::slot::kFlag] = 0;
    if (d.contact_flags) *d.contact_flags &= ~LIGGGHTS::ContactModels::CONTACT_COHESION_MODEL;
  }
}

}  // namespace fjl
