// fj_lattice: writes a LIGGGHTS data file (atom_style granular) of a jittered FCC packing.
// Deterministic for a given seed on any machine (mt19937_64 is fully specified; doubles
// are made from its bits by hand), so atom IDs and positions do not depend on MPI ranks.
//
//   fj_lattice OUT nx ny nz R0 [jitter=0.05] [rmin=0.95] [seed=1] [inclusion_radius=0] [radius_scale=1]
//   cells nx x ny x nz of side a = 2 sqrt(2) R0 (FCC, touching spheres of radius R0);
//   each centre moved by up to +-jitter R0 per axis, each radius uniform in [rmin, 1] R0;
//   spheres whose centre lies within inclusion_radius of the box centre get type 2; all radii
//   are finally multiplied by radius_scale (> 1 makes overlapping contacts for unbonded models).
// The file is written whole or not at all (post/lib/output.h).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "cli.h"
#include "output.h"
#include "packing.h"

namespace {

struct Lattice {
  std::string out;
  int nx = 0, ny = 0, nz = 0;
  double r0 = 0, jitter = 0.05, rmin = 0.95, rinc = 0, rscale = 1;
  unsigned long seed = 1;
};

struct Atom {
  double x, y, z, d;
  int type;
};

// The positional command line: OUT nx ny nz R0, then the optional ones in order.
void add_arguments(CLI::App& app, Lattice& l) {
  using fj::post::cli::finite;
  using fj::post::cli::whole;
  constexpr double inf = std::numeric_limits<double>::infinity();
  app.add_option("OUT", l.out, "data file to write")->required();
  app.add_option("nx", l.nx, "FCC cells along x")->required()->check(whole(1, 10000));
  app.add_option("ny", l.ny, "FCC cells along y")->required()->check(whole(1, 10000));
  app.add_option("nz", l.nz, "FCC cells along z")->required()->check(whole(1, 10000));
  app.add_option("R0", l.r0, "radius of the touching spheres [m]")->required()->check(finite(0, inf, true, true, "m"));
  app.add_option("jitter", l.jitter, "largest move of a centre per axis, over R0")->capture_default_str()->check(finite(0, 0.5));
  app.add_option("rmin", l.rmin, "smallest radius over R0 (radii uniform in [rmin, 1] R0)")
      ->capture_default_str()->check(finite(0, 1, true));
  app.add_option("seed", l.seed, "random seed")->capture_default_str()
      ->check(whole(0, std::numeric_limits<long long>::max()));
  app.add_option("inclusion_radius", l.rinc, "spheres within it of the box centre get type 2 [m]")
      ->capture_default_str()->check(finite(0, inf, false, true, "m"));
  app.add_option("radius_scale", l.rscale, "factor on every radius")->capture_default_str()->check(finite(0.5, 1.5, true, true));
}

// Cells of side a = 2 sqrt(2) R0 with the four FCC sites, jittered, radii drawn per sphere.
std::vector<Atom> jittered_fcc(const Lattice& l) {
  const double a = 2.0 * std::sqrt(2.0) * l.r0;
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  const double lx = l.nx * a, ly = l.ny * a, lz = l.nz * a;
  std::mt19937_64 g(l.seed);
  const auto unit = [&g] { return fj::pack::unit_random(g); };
  std::vector<Atom> atoms;
  for (int k = 0; k < l.nz; ++k)
    for (int j = 0; j < l.ny; ++j)
      for (int i = 0; i < l.nx; ++i)
        for (const auto& b : basis) {
          Atom at;
          at.x = (i + b[0] + 0.25) * a + l.jitter * l.r0 * (2 * unit() - 1);
          at.y = (j + b[1] + 0.25) * a + l.jitter * l.r0 * (2 * unit() - 1);
          at.z = (k + b[2] + 0.25) * a + l.jitter * l.r0 * (2 * unit() - 1);
          at.d = 2 * l.r0 * (l.rmin + (1 - l.rmin) * unit()) * l.rscale;
          const double dx = at.x - 0.5 * lx, dy = at.y - 0.5 * ly, dz = at.z - 0.5 * lz;
          at.type = (dx * dx + dy * dy + dz * dz < l.rinc * l.rinc) ? 2 : 1;
          atoms.push_back(at);
        }
  return atoms;
}

void write_data(const Lattice& l, const std::vector<Atom>& atoms) {
  const double a = 2.0 * std::sqrt(2.0) * l.r0;
  fj::post::WholeFile f(l.out);
  f.print("LIGGGHTS data file: jittered FCC %d x %d x %d, R0 %.17g, jitter %g, rmin %g, seed %lu\n\n", l.nx, l.ny, l.nz,
          l.r0, l.jitter, l.rmin, l.seed);
  f.print("%zu atoms\n2 atom types\n\n", atoms.size());
  f.print("0 %.17g xlo xhi\n0 %.17g ylo yhi\n0 %.17g zlo zhi\n\nAtoms\n\n", l.nx * a, l.ny * a, l.nz * a);
  for (size_t n = 0; n < atoms.size(); ++n)
    f.print("%zu %d %.17g 2500 %.17g %.17g %.17g\n", n + 1, atoms[n].type, atoms[n].d, atoms[n].x, atoms[n].y, atoms[n].z);
  f.commit();
}

}  // namespace

int main(int argc, char** argv) {
  fj::post::ignore_file_size_signal();
  CLI::App app{"fj_lattice: a jittered FCC packing as a LIGGGHTS data file (atom_style granular)"};
  Lattice l;
  add_arguments(app, l);
  if (const int status = fj::post::cli::parse(app, argc, argv, "fj_lattice"); status >= 0) return status;
  try {
    write_data(l, jittered_fcc(l));
  } catch (const fj::post::WriteError& e) {
    std::fprintf(stderr, "fj_lattice: %s\n", e.what());
    return 1;
  }
  return 0;
}
