// Bounds on the elastic moduli of an isotropic two-phase composite (docs/formulas.md, elastic
// homogenisation): Voigt, Reuss and Hashin-Shtrikman (Hashin & Shtrikman, J. Mech. Phys. Solids
// 11, 127, 1963). A phase of zero moduli is a pore.
#pragma once

namespace fj::post {

struct Moduli {
  double K = 0, G = 0;  // bulk and shear modulus [Pa]
};

Moduli from_youngs_poisson(double E, double nu);
double youngs(const Moduli& m);   // 9 K G / (3 K + G); 0 for a void
double poisson(const Moduli& m);  // (3 K - 2 G) / (2 (3 K + G))

struct Bounds {
  Moduli hs_lower, hs_upper, voigt, reuss;
};

// Bounds for phase 1 with volume fraction 1 - f2 and phase 2 with f2 (0 <= f2 <= 1). The HS
// bounds of docs/formulas.md, the softer phase as reference for the lower bound and the stiffer for
// the upper, chosen per modulus. They are rigorous bounds for well-ordered phases (one phase has
// both the larger K and the larger G, as glass / alumina and pores); for other phases Walpole's
// form would be needed and these values are estimates.
Bounds composite_bounds(const Moduli& phase1, const Moduli& phase2, double f2);

}  // namespace fj::post
