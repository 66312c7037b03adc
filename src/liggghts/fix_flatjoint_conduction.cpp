#include "fix_flatjoint_conduction.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "atom.h"
#include "bond_loop.h"
#include "comm.h"
#include "conduction.h"
#include "domain.h"
#include "fix_property_atom.h"
#include "fix_property_global.h"
#include "fix_flatjoint_thermal.h"
#include "flatjoint_messages.h"
#include "flatjoint_timestep.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "pair_gran.h"
#include "force.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace fjl {

namespace {

constexpr const char* kMe = "fix flatjoint/conduction: ";
constexpr const char* kUsage =
    " (usage: fix ID group flatjoint/conduction timestep DT [every N] [ramp yes|no] [crack F] [gradient gx gy gz] "
    "[convection GROUP h H fluid Tf [area A]])";
constexpr double kPi = 3.14159265358979323846;

}  // namespace

FixFlatJointConduction::FixFlatJointConduction(LAMMPS* lmp, int narg, char** arg)
    : FixWithAtomColumns<2>(lmp, narg, arg, "flatjoint/conduction", 2) {
  parse(narg, arg);
  restart_global = 1;
  vector_flag = 1;
  size_vector = 8;
  global_freq = 1;
  extvector = 0;
}

void FixFlatJointConduction::parse(int narg, char** arg) {
  nevery = 1;
  bool have_dt = false;
  auto number = [&](int k, const char* keyword) {
    double v = 0;
    if (k >= narg || !parse_number(arg[k], v))
      refuse(lmp, std::string(kMe) + keyword + " " + (k < narg ? arg[k] : "(missing)") + ": not a number" + kUsage);
    return v;
  };
  int k = 3;
  while (k < narg) {
    const std::string key = arg[k];
    if (key == "timestep") {
      dt_ = number(k + 1, "timestep");
      if (dt_ <= 0) refuse(lmp, std::string(kMe) + "timestep " + arg[k + 1] + ": must be > 0 s");
      have_dt = true;
      k += 2;
    } else if (key == "every") {
      const double n = number(k + 1, "every");
      if (n < 1 || n != std::floor(n) || n > 1e9)
        refuse(lmp, std::string(kMe) + "every " + arg[k + 1] + ": must be a whole number of steps >= 1");
      nevery = static_cast<int>(n);
      k += 2;
    } else if (key == "ramp") {
      if (k + 1 >= narg || (strcmp(arg[k + 1], "yes") != 0 && strcmp(arg[k + 1], "no") != 0))
        refuse(lmp, std::string(kMe) + "ramp " + (k + 1 < narg ? arg[k + 1] : "(missing)") + ": allowed yes, no");
      ramp_ = strcmp(arg[k + 1], "yes") == 0;
      k += 2;
    } else if (key == "crack") {
      crack_ = number(k + 1, "crack");
      if (crack_ < 0 || crack_ > 1)
        refuse(lmp, std::string(kMe) + "crack " + arg[k + 1] + ": allowed [0, 1] (conductance of a closed crack / intact)");
      k += 2;
    } else if (key == "gradient") {
      for (int c = 0; c < 3; ++c) gradient_[c] = number(k + 1 + c, "gradient");
      with_gradient_ = true;
      k += 4;
    } else if (key == "convection") {
      if (k + 5 >= narg) refuse(lmp, std::string(kMe) + "convection takes GROUP h H fluid Tf" + kUsage);
      surface_name_ = arg[k + 1];
      surface_group_ = group->find(arg[k + 1]);
      if (surface_group_ < 0) refuse(lmp, std::string(kMe) + "convection group " + surface_name_ + " does not exist");
      surface_bit_ = group->bitmask[surface_group_];
      if (strcmp(arg[k + 2], "h") != 0 || strcmp(arg[k + 4], "fluid") != 0)
        refuse(lmp, std::string(kMe) + "convection takes GROUP h H fluid Tf" + kUsage);
      h_ = number(k + 3, "h");
      if (h_ < 0) refuse(lmp, std::string(kMe) + "h " + arg[k + 3] + ": must be >= 0 W/(m^2 K)");
      fluid_ = number(k + 5, "fluid");
      if (fluid_ < 0) refuse(lmp, std::string(kMe) + "fluid " + arg[k + 5] + ": must be an absolute temperature >= 0 K");
      k += 6;
      if (k < narg && strcmp(arg[k], "area") == 0) {
        area_total_ = number(k + 1, "area");
        if (area_total_ <= 0) refuse(lmp, std::string(kMe) + "area " + arg[k + 1] + ": must be > 0 m^2");
        k += 2;
      }
    } else {
      refuse(lmp, std::string(kMe) + "unknown keyword " + key +
                      ": allowed timestep, every, ramp, crack, gradient, convection" + kUsage);
    }
  }
  if (!have_dt) refuse(lmp, std::string(kMe) + "missing timestep DT (physical time per increment, s)" + kUsage);
}

int FixFlatJointConduction::setmask() {
  return FixConst::END_OF_STEP | FixConst::POST_INTEGRATE | FixConst::POST_FORCE;
}

void FixFlatJointConduction::post_integrate() {
  if (contacts_ || !ramp_ || last_increment_ < 0) return;
  const long k = update->ntimestep - last_increment_;  // 1..N after the increment
  if (k < 1 || k > nevery) return;
  const double f = static_cast<double>(k) / nevery;
  double* temp = temperatures();
  const double* from = columns_[kFrom];
  const double* to = columns_[kTo];
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit) temp[i] = k == nevery ? to[i] : from[i] + (to[i] - from[i]) * f;
}

double* FixFlatJointConduction::temperatures() const { return temp_fix_->vector_atom; }

void FixFlatJointConduction::read_capacities() {
  const int n = atom->ntypes;
  Fix* f = modify->find_fix_property("thermalCapacity", "property/global", "peratomtype", 0, 0, style, false);
  if (!f)
    refuse(lmp, std::string(kMe) + "missing property thermalCapacity (fix ID all property/global thermalCapacity "
                                   "peratomtype <one per atom type, J/(kg K)>)");
  FixPropertyGlobal* p = static_cast<FixPropertyGlobal*>(f);
  if (!p->check_fix("thermalCapacity", "peratomtype", n, 0, style, false))
    refuse(lmp, std::string(kMe) + "property thermalCapacity must be peratomtype with " + std::to_string(n) +
                    " values (one per atom type, J/(kg K))");
  capacity_.assign(n + 1, 0.0);
  for (int t = 1; t <= n; ++t) {
    capacity_[t] = p->compute_vector(t - 1);
    if (!(capacity_[t] > 0) || !std::isfinite(capacity_[t]))
      refuse(lmp, std::string(kMe) + "thermalCapacity " + num(capacity_[t]) + ": must be > 0 J/(kg K) (atom type " +
                      std::to_string(t) + ")");
  }
}

void FixFlatJointConduction::check_conductivity() const {
  if (!bond_->deck().given("flatjointThermalConductivity"))
    refuse(lmp, std::string(kMe) + "missing property flatjointThermalConductivity (fix ID all property/global "
                                   "flatjointThermalConductivity peratomtypepair " +
                    std::to_string(atom->ntypes) + " <values, W/(m K)>)");
}

// A sphere whose temperature fix flatjoint/temperature prescribes cannot also conduct: the conduction
// would move it off its prescription (a held layer drifted 400 K -> 307 K in 8 s).
void FixFlatJointConduction::refuse_held_atoms() const {
  for (int k = 0; k < modify->nfix; ++k) {
    const Fix* f = modify->fix[k];
    if (strcmp(f->style, "flatjoint/temperature") != 0) continue;
    long local = 0, both = 0;
    for (int i = 0; i < atom->nlocal; ++i)
      if ((atom->mask[i] & groupbit) && (atom->mask[i] & f->groupbit)) ++local;
    MPI_Allreduce(&local, &both, 1, MPI_LONG, MPI_SUM, world);
    if (both > 0)
      refuse(lmp, std::string(kMe) + "group " + group->names[igroup] + " and the group " + group->names[f->igroup] +
                      " whose temperatures fix " + f->id + " flatjoint/temperature prescribes share " +
                      std::to_string(both) + " atoms: a prescribed temperature is held, not conducted; give the "
                      "conduction the other atoms (group free subtract " + group->names[igroup] + " " +
                      group->names[f->igroup] + ")");
  }
}

void FixFlatJointConduction::init() {
  bond_ = require_flatjoint(lmp, "fix flatjoint/conduction");
  if (!atom->rmass_flag) refuse(lmp, std::string(kMe) + "needs per-atom masses (atom_style granular)");
  temp_fix_ = modify->find_fix_property("Temp", "property/atom", "scalar", 0, 0, style, false);
  if (!temp_fix_)
    refuse(lmp, std::string(kMe) + "needs a temperature per atom: fix flatjoint/temperature, or "
                                   "'fix Temp all property/atom Temp scalar yes yes no T0' before it");
  refuse_held_atoms();
  read_capacities();
  Fix* contact_fix = HeatGranContacts::find(lmp);
  contacts_.reset(contact_fix ? new HeatGranContacts(lmp, contact_fix) : nullptr);
  if (with_gradient_)
    for (int c = 0; c < 3; ++c)
      if (gradient_[c] != 0 && !domain->periodicity[c])
        refuse(lmp, std::string(kMe) + "gradient " + num(gradient_[c]) + " along " + "xyz"[c] +
                        ": a macroscopic gradient needs a periodic box in that direction");
  if (surface_group_ >= 0) {  // exposed area per sphere: pi R^2, scaled to `area` if given
    double local = 0;
    for (int i = 0; i < atom->nlocal; ++i)
      if (atom->mask[i] & surface_bit_) local += kPi * atom->radius[i] * atom->radius[i];
    double sum = 0;
    MPI_Allreduce(&local, &sum, 1, MPI_DOUBLE, MPI_SUM, world);
    if (sum <= 0) refuse(lmp, std::string(kMe) + "convection group " + surface_name_ + " has no atoms");
    area_scale_ = area_total_ > 0 ? area_total_ / sum : 1.0;
  }
}

double FixFlatJointConduction::convective_area(int i) const {
  if (surface_group_ < 0 || !(atom->mask[i] & surface_bit_)) return 0.0;
  return area_scale_ * kPi * atom->radius[i] * atom->radius[i];
}

void FixFlatJointConduction::check_one_clock() const {
  if (!contacts_) return;
  const double dt = update->dt;
  if (nevery != 1 || std::fabs(dt_ - dt) > 1e-9 * dt)
    refuse(lmp, std::string(kMe) + "timestep " + num(dt_) + " every " + std::to_string(nevery) + ": with fix " +
                    contacts_->id() + " heat/gran/conduction in the deck LIGGGHTS integrates the temperatures every step "
                    "with the deck's time step, so the bonds must too: use timestep " + num(dt) +
                    " every 1 (one clock for contacts and bonds), or leave fix heat/gran/conduction out for "
                    "increments of DT every N through the bonds alone");
}

void FixFlatJointConduction::setup(int) {
  check_conductivity();  // the pair style's properties are read by now
  check_one_clock();
  stable_ = stable_increment();
  if (stable_ > 0 && dt_ > stable_)
    refuse(lmp, std::string(kMe) + "timestep " + num(dt_) + " s is above the stable increment " + num(stable_) +
                    " s (min over spheres of m c / (sum of bond conductances + h A)): use timestep <= " +
                    TimeStepCheck::accepted_step(stable_));
  say(lmp, "fix flatjoint/conduction: increment " + num(dt_) + " s every " + std::to_string(nevery) +
               " steps, stable increment " + num(stable_) + " s");
}

FixFlatJointConduction::Conductor FixFlatJointConduction::conductor(int i, int j) const {
  const int* tag = atom->tag;
  const int* type = atom->type;
  Conductor c;
  c.first = tag[i] < tag[j] ? i : j;  // canonical: the lower tag is body 1
  c.second = c.first == i ? j : i;
  c.p = bond_->canonical_pair_ordered(c.first, c.second);
  c.bp = bond_->params(type[c.first], type[c.second], c.p.r1, c.p.r2);
  c.conductivity = bond_->deck().laws.at(type[c.first], type[c.second]).m.conductivity;
  return c;
}

void FixFlatJointConduction::collect_flows(std::vector<Flow>& flows, double* flux_sum) {
  flows.clear();
  const double* temp = temperatures();
  const int nlocal = atom->nlocal;
  const int* tag = atom->tag;
  for_each_bond_entry(lmp, *bond_, [&](int i, int j, const fj::ConstBondView& b) {
    const Conductor c = conductor(i, j);
    const double area = fj::conducting_area(b, c.p, c.bp, bond_->layout(), crack_);
    if (area <= 0) return;
    const fj::Vec3 d = c.p.x2 - c.p.x1;
    const double g = fj::bond_conductance(c.conductivity, area, d.norm());
    double drop = temp[c.second] - temp[c.first];  // T2 - T1, plus the macroscopic gradient across the branch
    if (with_gradient_) drop += gradient_[0] * d.x() + gradient_[1] * d.y() + gradient_[2] * d.z();
    const double q = g * drop;  // heat from 2 to 1 [W]
    if (i < nlocal) flows.push_back({i, tag[j], i == c.first ? q : -q});
    if (j < nlocal) flows.push_back({j, tag[i], j == c.first ? q : -q});
    if (bond_->is_owner_copy(i, j))  // mean flux -(1/V) sum Q_12 d_12 with Q_12 = -q the heat 1 -> 2
      for (int m = 0; m < 3; ++m) flux_sum[m] += q * d[m];
  });
  // the sum over each sphere's partners in the order of their tags: independent of the ranks
  std::sort(flows.begin(), flows.end(), [](const Flow& l, const Flow& r) {
    return l.atom != r.atom ? l.atom < r.atom : l.partner_tag < r.partner_tag;
  });
}

double FixFlatJointConduction::stable_increment() {
  const int nlocal = atom->nlocal;
  std::vector<double> g(nlocal, 0.0);
  const int* type = atom->type;
  for_each_bond_entry(lmp, *bond_, [&](int i, int j, const fj::ConstBondView&) {
    const Conductor c = conductor(i, j);
    // the intact area: a crack closing later cannot make the increment unstable
    const double gij = fj::bond_conductance(c.conductivity, c.bp.rb * c.bp.rb * bond_->layout().area(), (c.p.x2 - c.p.x1).norm());
    if (i < nlocal) g[i] += gij;
    if (j < nlocal) g[j] += gij;
  });
  add_contact_conductances(g);
  double local = 0;  // 0: no sphere limits the increment
  for (int i = 0; i < nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double s = fj::stable_thermal_increment(atom->rmass[i] * capacity_[type[i]], g[i] + h_ * convective_area(i));
    if (s > 0 && (local == 0 || s < local)) local = s;
  }
  double big = local > 0 ? local : 1e300, result = 0;
  MPI_Allreduce(&big, &result, 1, MPI_DOUBLE, MPI_MIN, world);
  return result >= 1e300 ? 0.0 : result;
}

void FixFlatJointConduction::advance() {
  static_cast<FixPropertyAtom*>(temp_fix_)->do_forward_comm();  // ghosts' temperatures now
  double flux_sum[3] = {0, 0, 0};
  collect_flows(flows_, flux_sum);
  double* temp = temperatures();
  const int nlocal = atom->nlocal;
  std::vector<double> heat(nlocal, 0.0);
  for (const Flow& f : flows_) heat[f.atom] += f.watts;
  double convected = 0, tsum = 0, count = 0;
  for (int i = 0; i < nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double qc = h_ * convective_area(i) * (fluid_ - temp[i]);  // Newton's law of cooling
    convected += qc * dt_;
    // forward Euler: C dT/dt = sum_j G_ij (T_j - T_i) + h A (T_f - T_i)
    const double next = temp[i] + dt_ * (heat[i] + qc) / (atom->rmass[i] * capacity_[atom->type[i]]);
    columns_[kFrom][i] = temp[i];
    columns_[kTo][i] = next;
    if (!ramp_ || nevery == 1) temp[i] = next;  // else reached over the next N steps (post_integrate)
    tsum += next;
    count += 1;
  }
  double local[5] = {flux_sum[0], flux_sum[1], flux_sum[2], convected, tsum}, global[5];
  MPI_Allreduce(local, global, 5, MPI_DOUBLE, MPI_SUM, world);
  double n = 0;
  MPI_Allreduce(&count, &n, 1, MPI_DOUBLE, MPI_SUM, world);
  const double volume = domain->xprd * domain->yprd * domain->zprd;
  for (int m = 0; m < 3; ++m) flux_[m] = -global[m] / volume;
  convected_ += global[3];
  mean_ = n > 0 ? global[4] / n : 0;
  time_ += dt_;
  ++increments_;
  last_increment_ = update->ntimestep;
}

void FixFlatJointConduction::add_contact_conductances(std::vector<double>& g) const {
  if (!contacts_) return;  // LIGGGHTS' unbonded contacts, as it conducts them now
  const int nlocal = atom->nlocal;
  int** touch = static_cast<PairGran*>(force->pair)->listgranhistory->firstneigh;
  for_each_neighbour_entry(lmp, *bond_, [&](int i, int j, int jj, bool bonded, const fj::ConstBondView&) {
    if (bonded || !touch[i][jj]) return;
    const double gij = contacts_->conductance(i, j);
    if (i < nlocal) g[i] += gij;
    if (j < nlocal) g[j] += gij;
  });
}

void FixFlatJointConduction::take_bonded_pairs_out_of_contacts(double* q, double** qd) const {
  // what fix heat/gran/conduction added for a touching bonded pair this step, taken back: a bond
  // conducts through its elements alone (newton off: j's share only when j is owned)
  const double* temp = temperatures();
  const int nlocal = atom->nlocal;
  int** touch = static_cast<PairGran*>(force->pair)->listgranhistory->firstneigh;
  double** x = atom->x;
  for_each_neighbour_entry(lmp, *bond_, [&](int i, int j, int jj, bool bonded, const fj::ConstBondView&) {
    if (!bonded || !touch[i][jj]) return;
    const double hc = contacts_->conductance(i, j);
    if (hc == 0) return;
    const double flow = (temp[j] - temp[i]) * hc;
    q[i] -= flow;
    if (j < nlocal) q[j] += flow;
    for (int m = 0; m < 3; ++m) {
      const double d = 0.5 * flow * (x[i][m] - x[j][m]);
      qd[i][m] -= d;
      if (j < nlocal) qd[j][m] -= d;
    }
  });
}

void FixFlatJointConduction::add_to_contact_flow() {
  static_cast<FixPropertyAtom*>(temp_fix_)->do_forward_comm();  // ghosts' temperatures now
  double flux_sum[3] = {0, 0, 0};
  collect_flows(flows_, flux_sum);
  double* q = contacts_->heat_flow();
  const double* temp = temperatures();
  const int nlocal = atom->nlocal;
  std::vector<double> heat(nlocal, 0.0);
  for (const Flow& f : flows_) heat[f.atom] += f.watts;
  double convected = 0;
  for (int i = 0; i < nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double qc = h_ * convective_area(i) * (fluid_ - temp[i]);  // Newton's law of cooling
    convected += qc * dt_;
    q[i] += heat[i] + qc;  // LIGGGHTS integrates C dT/dt = q after the forces
  }
  take_bonded_pairs_out_of_contacts(q, contacts_->directional_flow());
  double local[4] = {flux_sum[0], flux_sum[1], flux_sum[2], convected}, global[4];
  MPI_Allreduce(local, global, 4, MPI_DOUBLE, MPI_SUM, world);
  const double volume = domain->xprd * domain->yprd * domain->zprd;
  for (int m = 0; m < 3; ++m) flux_[m] = -global[m] / volume;
  convected_ += global[3];
}

void FixFlatJointConduction::post_force(int) {
  if (contacts_) add_to_contact_flow();
}

void FixFlatJointConduction::end_of_step() {
  if (contacts_) {  // LIGGGHTS has integrated this step's temperatures
    const double* temp = temperatures();
    double local[2] = {0, 0}, global[2];
    for (int i = 0; i < atom->nlocal; ++i)
      if (atom->mask[i] & groupbit) local[0] += temp[i], local[1] += 1;
    MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
    mean_ = global[1] > 0 ? global[0] / global[1] : 0;
    time_ += dt_;
    ++increments_;
  } else {
    if (ramp_ && last_increment_ >= 0 && update->ntimestep - last_increment_ < nevery) return;  // (a new run's first steps)
    advance();
  }
  // radii follow the new temperatures now, not at the next force computation: the next step's
  // integration (moments of inertia) then sees what a restart written here would give it
  const int t = modify->find_fix(kThermalId);
  if (t >= 0) static_cast<FixFlatJointThermal*>(modify->fix[t])->refresh();
}

double FixFlatJointConduction::compute_vector(int n) {
  switch (n) {
    case 0: return time_;
    case 1: return static_cast<double>(increments_);
    case 2: return stable_;
    case 3: case 4: case 5: return flux_[n - 3];
    case 6: return convected_;
    default: return mean_;
  }
}

void FixFlatJointConduction::write_restart(FILE* fp) {
  if (comm->me != 0) return;
  const double list[5] = {4, time_, static_cast<double>(increments_), convected_, static_cast<double>(last_increment_)};
  const int size = sizeof(list);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 5, fp);
}

void FixFlatJointConduction::restart(char* buf) {
  const double* list = reinterpret_cast<const double*>(buf);
  time_ = list[1];
  increments_ = static_cast<long>(list[2]);
  convected_ = list[3];
  last_increment_ = static_cast<long>(list[4]);
}

}  // namespace fjl
