// fj_bounds: Voigt, Reuss and Hashin-Shtrikman bounds of a two-phase composite against the
// volume fraction of phase 2 (post/lib/bounds.h), as a table for plots and reports.
//   fj_bounds E1 nu1 E2 nu2 [--from 0 --to 1 --steps 20]     (E2 = 0: pores)
#include <CLI/CLI.hpp>

#include <cstdio>

#include "bounds.h"

int main(int argc, char** argv) {
  CLI::App app{"fj_bounds: Voigt, Reuss and Hashin-Shtrikman bounds of E and nu against the fraction of phase 2"};
  double e1 = 0, nu1 = 0, e2 = 0, nu2 = 0, from = 0, to = 1;
  int steps = 20;
  app.add_option("E1", e1, "Young's modulus of phase 1 (matrix) [Pa]")->required();
  app.add_option("nu1", nu1, "Poisson's ratio of phase 1")->required();
  app.add_option("E2", e2, "Young's modulus of phase 2 (0: pores) [Pa]")->required();
  app.add_option("nu2", nu2, "Poisson's ratio of phase 2")->required();
  app.add_option("--from", from, "first fraction of phase 2")->capture_default_str();
  app.add_option("--to", to, "last fraction of phase 2")->capture_default_str();
  app.add_option("--steps", steps, "intervals between them")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (!(e1 > 0) || !(e2 >= 0)) return std::fprintf(stderr, "fj_bounds: E1 %g must be > 0 and E2 %g >= 0\n", e1, e2), 2;
  for (double nu : {nu1, nu2})
    if (!(nu > -1 && nu < 0.5)) return std::fprintf(stderr, "fj_bounds: nu %g: allowed (-1, 0.5)\n", nu), 2;
  if (!(from >= 0 && to <= 1 && from <= to) || steps < 1)
    return std::fprintf(stderr, "fj_bounds: --from %g --to %g --steps %d: need 0 <= from <= to <= 1, steps >= 1\n", from, to, steps), 2;
  using namespace fj::post;
  const Moduli m1 = from_youngs_poisson(e1, nu1), m2 = e2 > 0 ? from_youngs_poisson(e2, nu2) : Moduli{0, 0};
  std::printf("# bounds fraction E_HS_lower E_HS_upper nu_HS_lower nu_HS_upper E_voigt E_reuss\n");
  for (int i = 0; i <= steps; ++i) {
    const double f = from + (to - from) * i / steps;
    const Bounds b = composite_bounds(m1, m2, f);
    std::printf("%.6g %.8g %.8g %.8g %.8g %.8g %.8g\n", f, youngs(b.hs_lower), youngs(b.hs_upper), poisson(b.hs_lower),
                poisson(b.hs_upper), youngs(b.voigt), youngs(b.reuss));
  }
  return 0;
}
