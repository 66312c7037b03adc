// fj_bounds: Voigt, Reuss and Hashin-Shtrikman bounds of a two-phase composite against the
// volume fraction of phase 2 (post/lib/bounds.h), as a table for plots and reports.
//   fj_bounds E1 nu1 E2 nu2 [--from 0 --to 1 --steps 20]     (E2 = 0: pores)
#include <CLI/CLI.hpp>

#include <cstdio>

#include "bounds.h"
#include "cli.h"
#include "output.h"

int main(int argc, char** argv) {
  fj::post::ignore_file_size_signal();
  CLI::App app{"fj_bounds: Voigt, Reuss and Hashin-Shtrikman bounds of E and nu against the fraction of phase 2"};
  double e1 = 0, nu1 = 0, e2 = 0, nu2 = 0, from = 0, to = 1;
  int steps = 20;
  using fj::post::cli::finite;
  app.add_option("E1", e1, "Young's modulus of phase 1 (matrix) [Pa]")->required()->check(finite(0, 1e15, true, false, "Pa"));
  app.add_option("nu1", nu1, "Poisson's ratio of phase 1")->required()->check(finite(-1, 0.5, true, true));
  app.add_option("E2", e2, "Young's modulus of phase 2 (0: pores) [Pa]")->required()->check(finite(0, 1e15, false, false, "Pa"));
  app.add_option("nu2", nu2, "Poisson's ratio of phase 2")->required()->check(finite(-1, 0.5, true, true));
  app.add_option("--from", from, "first fraction of phase 2")->check(finite(0, 1))->capture_default_str();
  app.add_option("--to", to, "last fraction of phase 2")->check(finite(0, 1))->capture_default_str();
  app.add_option("--steps", steps, "intervals between them")->check(CLI::Range(1, 1000000))->capture_default_str();
  if (const int status = fj::post::cli::parse(app, argc, argv, "fj_bounds"); status >= 0) return status;
  if (!(from <= to)) return std::fprintf(stderr, "fj_bounds: --from %g --to %g: need from <= to\n", from, to), 2;
  using namespace fj::post;
  const Moduli m1 = from_youngs_poisson(e1, nu1), m2 = e2 > 0 ? from_youngs_poisson(e2, nu2) : Moduli{0, 0};
  std::printf("# bounds fraction E_HS_lower E_HS_upper nu_HS_lower nu_HS_upper E_voigt E_reuss\n");
  for (int i = 0; i <= steps; ++i) {
    const double f = from + (to - from) * i / steps;
    const Bounds b = composite_bounds(m1, m2, f);
    std::printf("%.6g %.8g %.8g %.8g %.8g %.8g %.8g\n", f, youngs(b.hs_lower), youngs(b.hs_upper), poisson(b.hs_lower),
                poisson(b.hs_upper), youngs(b.voigt), youngs(b.reuss));
  }
  return finish("fj_bounds", 0);
}
