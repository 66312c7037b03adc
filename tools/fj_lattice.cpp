// fj_lattice: writes a LIGGGHTS data file (atom_style granular) of a jittered FCC packing.
// Deterministic for a given seed on any machine (mt19937_64 is fully specified; doubles
// are made from its bits by hand), so atom IDs and positions do not depend on MPI ranks.
//
//   fj_lattice OUT nx ny nz R0 [jitter=0.05] [rmin=0.95] [seed=1] [inclusion_radius=0] [radius_scale=1]
//   cells nx x ny x nz of side a = 2 sqrt(2) R0 (FCC, touching spheres of radius R0);
//   each centre moved by up to +-jitter R0 per axis, each radius uniform in [rmin, 1] R0;
//   spheres whose centre lies within inclusion_radius of the box centre get type 2; all radii
//   are finally multiplied by radius_scale (> 1 makes overlapping contacts for unbonded models).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {
double unit(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }
}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    fprintf(stderr, "usage: fj_lattice OUT nx ny nz R0 [jitter=0.05] [rmin=0.95] [seed=1] [inclusion_radius=0] [radius_scale=1]\n");
    return 2;
  }
  const std::string out = argv[1];
  const int nx = std::atoi(argv[2]), ny = std::atoi(argv[3]), nz = std::atoi(argv[4]);
  const double r0 = std::atof(argv[5]);
  const double jitter = argc > 6 ? std::atof(argv[6]) : 0.05;
  const double rmin = argc > 7 ? std::atof(argv[7]) : 0.95;
  const unsigned long seed = argc > 8 ? std::strtoul(argv[8], nullptr, 10) : 1;
  const double rinc = argc > 9 ? std::atof(argv[9]) : 0.0;
  const double rscale = argc > 10 ? std::atof(argv[10]) : 1.0;
  if (nx < 1 || ny < 1 || nz < 1 || !(r0 > 0) || jitter < 0 || jitter > 0.5 || !(rmin > 0) || rmin > 1 ||
      !(rscale > 0.5 && rscale < 1.5)) {
    fprintf(stderr, "fj_lattice: need nx,ny,nz >= 1, R0 > 0, jitter in [0,0.5], rmin in (0,1], radius_scale in (0.5,1.5)\n");
    return 2;
  }
  const double a = 2.0 * std::sqrt(2.0) * r0;
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  const double lx = nx * a, ly = ny * a, lz = nz * a;
  std::mt19937_64 g(seed);
  struct Atom { double x, y, z, d; int type; };
  std::vector<Atom> atoms;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& b : basis) {
          Atom at;
          at.x = (i + b[0] + 0.25) * a + jitter * r0 * (2 * unit(g) - 1);
          at.y = (j + b[1] + 0.25) * a + jitter * r0 * (2 * unit(g) - 1);
          at.z = (k + b[2] + 0.25) * a + jitter * r0 * (2 * unit(g) - 1);
          at.d = 2 * r0 * (rmin + (1 - rmin) * unit(g)) * rscale;
          const double dx = at.x - 0.5 * lx, dy = at.y - 0.5 * ly, dz = at.z - 0.5 * lz;
          at.type = (dx * dx + dy * dy + dz * dz < rinc * rinc) ? 2 : 1;
          atoms.push_back(at);
        }
  const std::string tmp = out + ".part";
  FILE* f = fopen(tmp.c_str(), "w");
  if (!f) {
    fprintf(stderr, "fj_lattice: cannot write %s\n", tmp.c_str());
    return 1;
  }
  fprintf(f, "LIGGGHTS data file: jittered FCC %d x %d x %d, R0 %.17g, jitter %g, rmin %g, seed %lu\n\n",
          nx, ny, nz, r0, jitter, rmin, seed);
  fprintf(f, "%zu atoms\n2 atom types\n\n", atoms.size());
  fprintf(f, "0 %.17g xlo xhi\n0 %.17g ylo yhi\n0 %.17g zlo zhi\n\nAtoms\n\n", lx, ly, lz);
  for (size_t n = 0; n < atoms.size(); ++n)
    fprintf(f, "%zu %d %.17g 2500 %.17g %.17g %.17g\n", n + 1, atoms[n].type, atoms[n].d, atoms[n].x,
            atoms[n].y, atoms[n].z);
  if (fclose(f) != 0 || std::rename(tmp.c_str(), out.c_str()) != 0) {
    fprintf(stderr, "fj_lattice: could not finish %s\n", out.c_str());
    return 1;
  }
  return 0;
}
