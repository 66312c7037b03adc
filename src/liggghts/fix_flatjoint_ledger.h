// fix flatjoint/ledger: created by "cohesion flatjoint" itself (ID FJ_LEDGER). Keeps what
// must outlive a bond and a restart: whether bonds were installed (so a restarted run never
// installs again), the element layout they were installed with, and cumulative counts and
// energies of element failures. Each rank adds the events of the pair copies it owns.
#pragma once

#include "fix.h"

namespace fjl {

// Its ID: one ledger per LAMMPS instance, created by the pair style, found by the computes.
constexpr const char* kLedgerId = "FJ_LEDGER";

class FixFlatJointLedger : public LAMMPS_NS::Fix {
public:
  // kReleased: the energy dissipated by fracture (brittle failures' release and softening), = kFractureI +
  // kFractureII; kSoftened: elements that started to soften
  enum Total { kInstalled = 0, kFailedTension, kFailedShear, kReleased, kFriction, kFractureI, kFractureII, kSoftened,
               kTotals };

  FixFlatJointLedger(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  int setmask() override { return LAMMPS_NS::FixConst::PRE_NEIGHBOR; }
  // bonds that left their range unseen are retired before each neighbour-list build
  void setup_pre_neighbor() override;
  void pre_neighbor() override;
  // The pair style that owns the bonds (a serial number, not stored in restart files): a
  // pair_style issued again after installation would drop every bond with the history.
  long owner() const { return owner_; }
  void set_owner(long serial) { owner_ = serial; }
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;

  bool installed() const { return installed_ != 0; }
  long install_step() const { return install_step_; }
  void mark_installed(long step, int n_rings, int n_sectors, double weibull_signature, bool softening);
  // Parameters of the fix flatjoint/weibull the bonds were installed with (0: none).
  double weibull_signature() const { return weibull_; }
  // Layout of the installed bonds: 0 if none installed yet.
  int rings() const { return rings_; }
  int sectors() const { return sectors_; }
  // Whether the bonds were installed with softening elements (element blocks of 5 doubles per element).
  bool softening() const { return softening_ != 0; }

  void add(Total what, double value) { local_[what] += value; }
  // Global totals (collective: every rank must call it).
  void totals(double out[kTotals]) const;

private:
  int installed_ = 0;
  long install_step_ = -1;
  int rings_ = 0, sectors_ = 0;
  double weibull_ = 0;
  int softening_ = 0;
  long owner_ = 0;
  double base_[kTotals] = {};   // from a restart file
  double local_[kTotals] = {};  // this rank, since creation
};

}  // namespace fjl
