// Phases of a periodic cell for homogenisation (seed section 3.2.2, Fig. 7-8): spherical
// inclusions on a face-centred cubic arrangement, and pores as removed spheres (no LIGGGHTS types).
#pragma once

#include <cstdint>
#include <string>

#include "packing.h"

namespace fj::pack {

struct InclusionReport {
  int inclusions = 0;           // inclusion centres in the cell (4 per FCC unit cell)
  double radius = 0;            // inclusion radius [m]
  int spheres = 0;              // spheres given type 2
  double fraction = 0;          // solid volume of type 2 over the whole solid volume
};

// Largest inclusion fraction of touching FCC spheres: pi / (3 sqrt 2).
constexpr double kFccMaxFraction = 0.74048048969306104;

// Message naming the value and its range, or "" when `fraction` and `cells` are usable on `p`
// (a cubic box periodic on all axes, 0 <= fraction < kFccMaxFraction, cells >= 1).
std::string validate_inclusions(const Spec& spec, double fraction, int cells);

// Inclusion radius for a volume fraction f of 4 n^3 spheres in a cubic cell of edge L:
// f = 4 n^3 (4/3) pi R^3 / L^3.
double fcc_inclusion_radius(double fraction, double edge, int cells);

// Gives type 2 to every sphere whose centre lies inside one of the FCC inclusions (minimum image),
// the inclusions centred at the FCC sites (0 0 0, 0 1/2 1/2, 1/2 0 1/2, 1/2 1/2 0) a of `cells`^3 unit cells
// of edge a = L / cells; inclusions at the faces continue through the periodic images.
InclusionReport assign_fcc_inclusions(Packing& p, double fraction, int cells);

struct PoreReport {
  int removed = 0;        // spheres removed
  double porosity = 0;    // removed solid volume over the solid volume before removal
};

// Removes spheres in a seeded random order until their volume reaches `fraction` of the solid
// volume (the last one chosen to land closest to it); 0 <= fraction < 0.5.
PoreReport remove_pores(Packing& p, double fraction, std::uint64_t seed);

}  // namespace fj::pack
