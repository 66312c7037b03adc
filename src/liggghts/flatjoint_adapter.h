// Thin LIGGGHTS adapter of the flat-joint kernel: decides which pairs are bonded, converts
// LIGGGHTS' pair data to the kernel's canonical pair and back, delivers the forces, keeps the
// ledger of failures and stops on NaN or a blow-up. Properties are read by
// flatjoint_properties, the time step is checked by flatjoint_timestep, the drawn strengths
// are reported by the Weibull fix.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "contact_interface.h"
#include "exact_sum.h"
#include "flatjoint.h"
#include "flatjoint_properties.h"
#include "flatjoint_snap_back.h"
#include "flatjoint_timestep.h"
#include "pointers.h"

class PropertyRegistry;
namespace LAMMPS_NS {
class PairGran;
}
namespace LIGGGHTS {
namespace ContactModels {
class ContactModelBase;
}
}  // namespace LIGGGHTS

namespace fjl {

// Cohesion model id of "flatjoint" in LIGGGHTS' 6-bit style hash (unused by 3.8.0).
constexpr int kCohesionFlatJoint = 40;

class FixFlatJointBonds;
class FixFlatJointLedger;
class FixFlatJointThermal;
class FixFlatJointWeibull;

class FlatJointBond : protected LAMMPS_NS::Pointers {
public:
  FlatJointBond(LAMMPS_NS::LAMMPS* lmp, LIGGGHTS::IContactHistorySetup* hsetup,
                LIGGGHTS::ContactModels::ContactModelBase* cmb);
  ~FlatJointBond();

  // init: properties, layout, contact range; every error before the first step.
  void connectToProperties(PropertyRegistry& registry);
  void beginPass(LIGGGHTS::ContactModels::SurfacesIntersectData& sidata);
  void endPass(LIGGGHTS::ContactModels::SurfacesIntersectData& sidata);

  // True when the pair is bonded, or becomes so now: in the installation pass a pair within
  // the installation gap gets a bond (its strengths drawn). The bond alone then owns the contact.
  bool bonded_or_installed(LIGGGHTS::ContactModels::SurfacesCloseData& d);
  // The bond's forces for this step (advancing its state in time-stepping passes).
  void apply_bond(LIGGGHTS::ContactModels::SurfacesCloseData& d,
                  LIGGGHTS::ContactModels::ForceData& fi, LIGGGHTS::ContactModels::ForceData& fj);
  // An unbonded contact's forces from the deck's models, on their way to the atoms: into the
  // order-independent sums (see exact_sum.h) when they are on, else left to the pair style.
  void deliver_unbonded(LIGGGHTS::ContactModels::SurfacesCloseData& d,
                        LIGGGHTS::ContactModels::ForceData& fi, LIGGGHTS::ContactModels::ForceData& fj);
  // Before each neighbour-list build (the ledger's pre_neighbor): bonds whose partner is out of
  // the bond range, which the new list would silently drop, are retired and counted at a run's
  // setup (the deck moved atoms between runs); within a run such a jump is a blow-up and stops.
  void retire_departed(bool in_run);

  // For the computes: per-type-pair laws, layout and the history offset (of the bond's handle).
  int history_offset() const { return offset_; }
  // The bond table, re-made in the neighbour list's order after each build (ensure_rebuilt).
  FixFlatJointBonds* bonds() const { return bonds_; }
  void ensure_rebuilt() const;
  const fj::Layout& layout() const { return layout_; }
  fj::BondParams params(int itype, int jtype, double r1, double r2) const;
  fj::Pair canonical_pair(int i, int j) const;           // lower tag first
  fj::Pair canonical_pair_ordered(int a, int b) const;   // a has the lower tag
  void canonical_pair_into(int a, int b, fj::Pair& p) const;
  bool is_owner_copy(int i, int j) const;  // the one copy of a pair that counts
  double range_gap() const { return range_gap_; }
  // the thermal strains (flatjointThermalExpansion), or nullptr
  const FixFlatJointThermal* thermal() const { return thermal_; }
  // critical time step found at the last setup [s] (0 before the first run or with no bond)
  double critical_time_step() const { return critical_dt_; }
  bool exact_sums() const { return deck_.settings.exact_sums; }
  // whether a type pair's elements soften (their bonds' element blocks hold the damage)
  bool softening() const { return softening_; }
  const DeckProperties& deck() const { return deck_; }  // the properties read at the last init
  // signature of the bond laws and layout read at the last init
  double law_signature() const { return law_signature_; }
  // bonds retired at the last setup because their pair had left the contact distance (this rank)
  int retired_at_setup() const { return retired_at_setup_; }

  // The adapter of this LAMMPS instance, or nullptr.
  static FlatJointBond* of(LAMMPS_NS::LAMMPS* lmp);

private:
  void refuse_units_other_than_si();
  void attach_ledger();
  void attach_thermal();
  void claim_ledger();
  void find_weibull();
  void set_contact_range();
  void fit_history_pages();
  void set_force_scales(double rmax);
  void install_bond(LIGGGHTS::ContactModels::SurfacesCloseData& d, double* h);
  void report_installation();
  int installation_candidates() const;
  // Stops the run on the rank that found it: non-finite forces, or a blow-up of the bond
  // between atoms a and tag_b (what: "moved by X m in one step, more than ..." or "left ...").
  [[noreturn]] void non_finite(int a, int b);
  [[noreturn]] void blow_up(int a, int tag_b, const std::string& what);
  [[noreturn]] void snapped_back(int a, int b);  // a softening law snapped back within a run
  void deliver_forces(int i, int j, const double* fi, const double* ti, const double* fj, const double* tj,
                      const double* delta, bool computeflag, bool opposite);
  void take_forces(LIGGGHTS::ContactModels::SurfacesCloseData& d, LIGGGHTS::ContactModels::ForceData& fi,
                   LIGGGHTS::ContactModels::ForceData& fj, bool opposite);
  void forget_contact(double* history, int* flags);
  void flush_sums();
  void count_failures(const fj::Result& r);
  struct BondStep {
    fj::Result r;          // forces in the canonical orientation (1: the lower tag)
    bool i_first = false;  // atom i is body 1
    bool retire = false;   // left its range: fully broken and forgotten
  };
  BondStep step_bond(int rec, int i, int j, bool commit);
  void finish_step(int rec, int i, int j, bool commit, const fj::Pair& p, const fj::BondParams& bp, BondStep& s);
  static constexpr double kBlowUpFraction = 0.5;  // of the bond range in one step: a blow-up beyond
  bool nothing_to_check(const fj::Result& r) const;
  bool own_loop_allowed() const;
  friend class OwnLoop;  // the bonds' own loop (flatjoint_own_loop.h)

  int offset_ = -1;
  DeckProperties deck_;
  fj::Layout layout_;
  double range_gap_ = 0;   // surface gap beyond which a bond can no longer be tracked [m]
  double critical_dt_ = 0;
  double law_signature_ = 0;
  bool scales_set_ = false;
  int retired_at_setup_ = 0;
  TimeStepCheck timestep_;
  SnapBackCheck snap_back_;
  bool softening_ = false;  // a type pair's elements soften (flatjointFractureEnergy)
  FixFlatJointLedger* ledger_ = nullptr;
  FixFlatJointBonds* bonds_ = nullptr;  // the bond table (created with the ledger)
  FixFlatJointWeibull* weibull_ = nullptr;  // optional strength scatter, used at installation
  FixFlatJointThermal* thermal_ = nullptr;  // thermal strains (flatjointThermalExpansion), else none

  // per pass
  bool installing_ = false;
  int current_ = -1;  // record of the pair bonded_or_installed() just found
  bool setup_pass_ = false;
  long installed_here_ = 0;   // bonds installed in this pass (owner copies)
  bool exact_ = false;        // order-independent force sums in this pass
  bool own_loop_ = false;     // the bonds were advanced outside the pair style's loop in this pass
  LAMMPS_NS::PairGran* pair_ = nullptr;  // the pair style of this pass
  fj::ExactSum sums_;
  long serial_ = 0;     // which pair style this is (a re-issued pair_style gets a new one)
};

}  // namespace fjl
