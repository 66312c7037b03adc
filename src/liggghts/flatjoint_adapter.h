// Thin LIGGGHTS adapter of the flat-joint kernel: reads the properties, decides which
// pairs are bonded, converts LIGGGHTS' pair data to the kernel's canonical pair and back,
// keeps the ledger of failures, checks the time step and NaN.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "contact_interface.h"
#include "exact_sum.h"
#include "flatjoint.h"
#include "pointers.h"

class PropertyRegistry;
namespace LIGGGHTS {
namespace ContactModels {
class ContactModelBase;
}
}  // namespace LIGGGHTS

namespace fjl {

// Cohesion model id of "flatjoint" in LIGGGHTS' 6-bit style hash (unused by 3.8.0).
constexpr int kCohesionFlatJoint = 40;

class FixFlatJointLedger;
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

  // True when the pair is (or is now) bonded: the bond alone then owns the contact.
  bool claims(LIGGGHTS::ContactModels::SurfacesCloseData& d);
  void apply(LIGGGHTS::ContactModels::SurfacesCloseData& d,
             LIGGGHTS::ContactModels::ForceData& fi, LIGGGHTS::ContactModels::ForceData& fj);
  // An unbonded contact's forces from the deck's models, on their way to the atoms: into the
  // order-independent sums (see exact_sum.h) when they are on, else left to the pair style.
  void deliver_unbonded(LIGGGHTS::ContactModels::SurfacesCloseData& d,
                        LIGGGHTS::ContactModels::ForceData& fi, LIGGGHTS::ContactModels::ForceData& fj);
  // Before each neighbour-list build (the ledger's pre_neighbor): bonds whose partner is out of
  // the bond range, which the new list would silently drop, are retired and counted at a run's
  // setup (the deck moved atoms between runs); within a run such a jump is a blow-up and stops.
  void retire_departed(bool in_run);

  // For the computes: per-type-pair laws, layout and the history offset.
  int history_offset() const { return offset_; }
  const fj::Layout& layout() const { return layout_; }
  fj::BondParams params(int itype, int jtype, double r1, double r2) const;
  fj::Pair canonical_pair(int i, int j) const;           // lower tag first
  fj::Pair canonical_pair_ordered(int a, int b) const;   // a has the lower tag
  bool is_owner_copy(int i, int j) const;  // the one copy of a pair that counts
  double range_gap() const { return range_gap_; }
  // critical time step found at the last setup [s] (0 before the first run or with no bond)
  double critical_time_step() const { return critical_dt_; }
  bool exact_sums() const { return exact_enabled_; }
  // signature of the bond laws and layout read at the last init
  double law_signature() const { return law_signature_; }
  // bonds retired at the last setup because their pair had left the contact distance (this rank)
  int retired_at_setup() const { return retired_at_setup_; }

  // The adapter of this LAMMPS instance, or nullptr.
  static FlatJointBond* of(LAMMPS_NS::LAMMPS* lmp);

private:
  struct Law {
    fj::Material m;
    double tan_phi;
  };
  void read_properties();
  void set_contact_range();
  void fit_history_pages();
  void check_time_step();
  void report_installation();
  void accumulate_stiffness(int a, int b, const fj::Pair& p, const fj::BondParams& bp);
  [[noreturn]] void non_finite(int a, int b);
  [[noreturn]] void blow_up(int a, int b, double motion);
  [[noreturn]] void blow_up_unseen(int a, int tag_b, double gap);
  void claim_ledger();
  void set_force_scales(double rmax);
  double property_signature(int nr, int nal) const;
  void deliver(LIGGGHTS::ContactModels::SurfacesCloseData& d, LIGGGHTS::ContactModels::ForceData& fi,
               LIGGGHTS::ContactModels::ForceData& fj, bool opposite);
  void flush_sums();
  void count_failures(const fj::Result& r);

  int offset_ = -1;
  int dnum_ = 0;  // history doubles per contact (all models)
  fj::Layout layout_;
  int ntypes_ = 0;
  std::vector<Law> laws_;  // (ntypes+1)^2, 1-based
  double range_gap_ = 0;   // surface gap beyond which a bond can no longer be tracked [m]
  double critical_dt_ = 0;
  double law_signature_ = 0;
  bool scales_set_ = false;
  int retired_at_setup_ = 0;
  double safe_fraction_ = 1.0;  // accepted dt / critical dt
  FixFlatJointLedger* ledger_ = nullptr;
  FixFlatJointWeibull* weibull_ = nullptr;  // optional strength scatter, used at installation
  struct Drawn {                            // statistics of the drawn strengths, per type pair
    double n = 0, sum = 0, sum2 = 0, min = 1e300, max = -1e300;
  };
  std::vector<Drawn> drawn_;
  void find_weibull();
  void report_weibull();

  // per pass
  bool installing_ = false;
  bool setup_pass_ = false;
  long installed_here_ = 0;   // bonds installed in this pass (owner copies)
  std::vector<double> k_trans_, k_rot_;  // per owned atom, during setup passes

  // order-independent force sums (flatjointExactSums, default on)
  bool exact_enabled_ = true;
  bool exact_ = false;  // in this pass
  fj::ExactSum sums_;
  long serial_ = 0;     // which pair style this is (a re-issued pair_style gets a new one)
};

}  // namespace fjl
