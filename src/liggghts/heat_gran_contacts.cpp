#include "heat_gran_contacts.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "atom.h"
#include "fix_heat_gran_conduction.h"
#include "fix_property_atom.h"
#include "modify.h"

using namespace LAMMPS_NS;

namespace fjl {

namespace {

constexpr double kPi = 3.14159265358979323846;
// fix_heat_gran_conduction.cpp's contact_area modes (LIGGGHTS 3.8: overlap, constant, projection)
enum { kOverlap = 0, kConstant = 1, kProjection = 2 };

// The settings fix heat/gran/conduction keeps protected (LIGGGHTS 3.8 fix_heat_gran_conduction.h),
// read through a derived class's member pointers.
struct Settings : FixHeatGranCond {
  static const double* conductivity(const FixHeatGranCond& f) { return f.*(&Settings::conductivity_); }
  static int area_mode(const FixHeatGranCond& f) { return f.*(&Settings::area_calculation_mode_); }
  static double fixed_area(const FixHeatGranCond& f) { return f.*(&Settings::fixed_contact_area_); }
  static int area_correction(const FixHeatGranCond& f) { return f.*(&Settings::area_correction_flag_); }
  static double const* const* deltan_ratio(const FixHeatGranCond& f) { return f.*(&Settings::deltan_ratio_); }
};

FixPropertyAtom* property(LAMMPS* lmp, const char* name, const char* kind) {
  return static_cast<FixPropertyAtom*>(lmp->modify->find_fix_property(name, "property/atom", kind, 0, 0, "flatjoint/conduction"));
}

}  // namespace

Fix* HeatGranContacts::find(LAMMPS* lmp) {
  for (int k = 0; k < lmp->modify->nfix; ++k) {
    const char* s = lmp->modify->fix[k]->style;
    if (strcmp(s, "heat/gran/conduction") == 0 || strcmp(s, "heat/gran") == 0) return lmp->modify->fix[k];
  }
  return nullptr;
}

HeatGranContacts::HeatGranContacts(LAMMPS* lmp, Fix* fix) : lmp_(lmp), fix_(static_cast<FixHeatGranCond*>(fix)) {}

const char* HeatGranContacts::id() const { return fix_->id; }

double HeatGranContacts::conductance(int i, int j) const {
  const Atom& a = *lmp_->atom;
  if (!(a.mask[i] & fix_->groupbit) && !(a.mask[j] & fix_->groupbit)) return 0.0;
  const double dx = a.x[i][0] - a.x[j][0], dy = a.x[i][1] - a.x[j][1], dz = a.x[i][2] - a.x[j][2];
  const double ri = a.radius[i], rj = a.radius[j], radsum = ri + rj, rsq = dx * dx + dy * dy + dz * dz;
  if (rsq >= radsum * radsum) return 0.0;
  const int ti = a.type[i] - 1, tj = a.type[j] - 1;
  double area = 0;
  switch (Settings::area_mode(*fix_)) {
    case kOverlap: {
      double r = std::sqrt(rsq);
      if (Settings::area_correction(*fix_)) r = radsum - (radsum - r) * Settings::deltan_ratio(*fix_)[ti][tj];
      // the lens of the two spheres' intersection, or the smaller sphere's section when one is inside
      area = r < std::max(ri, rj) ? kPi * std::min(ri, rj) * std::min(ri, rj)
                                  : -kPi / 4 * ((r - ri - rj) * (r + ri - rj) * (r - ri + rj) * (r + ri + rj)) / (r * r);
      break;
    }
    case kConstant: area = Settings::fixed_area(*fix_); break;
    default: area = kPi * std::max(ri, rj) * std::max(ri, rj); break;
  }
  const double ki = Settings::conductivity(*fix_)[ti], kj = Settings::conductivity(*fix_)[tj];
  if (ki < SMALL_FIX_HEAT_GRAN || kj < SMALL_FIX_HEAT_GRAN) return 0.0;
  return 4 * ki * kj / (ki + kj) * std::sqrt(area);  // LIGGGHTS' hc (fix_heat_gran_conduction.cpp)
}

double* HeatGranContacts::heat_flow() const { return property(lmp_, "heatFlux", "scalar")->vector_atom; }

double** HeatGranContacts::directional_flow() const {
  return property(lmp_, "directionalHeatFlux", "vector")->array_atom;
}

}  // namespace fjl
