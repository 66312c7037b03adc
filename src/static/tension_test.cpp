#include "tension_test.h"
#include "stopwatch.h"

#include <limits>
#include <sstream>

namespace fjs {

namespace {

// every cluster must contain a gripped sphere, else it floats
void check_held(const Cell& cell, const Network& net, const std::vector<bool>& gripped) {
  int count = 0;
  const std::vector<int> id = clusters(cell, net, &count);
  std::vector<bool> held(count, false);
  for (size_t s = 0; s < cell.spheres.size(); ++s)
    if (net.node[s] >= 0 && gripped[s]) held[id[net.node[s]]] = true;
  std::vector<int> size(count, 0);
  for (int n = 0; n < net.nodes; ++n) ++size[id[n]];
  int worst = -1;
  for (int c = 0; c < count; ++c)
    if (!held[c] && (worst < 0 || size[c] < size[worst])) worst = c;
  if (worst < 0) return;
  std::ostringstream tags;
  int listed = 0;
  for (size_t s = 0; s < cell.spheres.size() && listed < 20; ++s)
    if (net.node[s] >= 0 && id[net.node[s]] == worst) tags << (listed++ ? " " : "") << cell.spheres[s].tag;
  throw StaticError("a cluster of " + std::to_string(size[worst]) +
                    " sphere(s) is bonded to neither grip group (singular stiffness): " + tags.str() +
                    (size[worst] > listed ? " ..." : ""));
}
}  // namespace

TensionResult tension_test(const Cell& cell, const TensionOptions& o) {
  const int ns = static_cast<int>(cell.spheres.size());
  if (static_cast<int>(o.held.size()) != ns || static_cast<int>(o.moved.size()) != ns)
    throw StaticError("the grip groups must flag every sphere");
  if (o.axis < 0 || o.axis > 2) throw StaticError("axis must be 0, 1 or 2");
  if (cell.bonds.empty()) throw StaticError("the specimen has no bonds");
  int n_held = 0, n_moved = 0;
  for (int s = 0; s < ns; ++s) {
    if (o.held[s] && o.moved[s]) throw StaticError("sphere " + std::to_string(cell.spheres[s].tag) + " is in both grip groups");
    n_held += o.held[s];
    n_moved += o.moved[s];
  }
  if (n_held == 0 || n_moved == 0) throw StaticError("both grip groups need at least one sphere");
  Stopwatch t0;
  const Network net = linearise(cell);
  if (net.nodes == 0) throw StaticError("no bond of the specimen carries load");
  std::vector<bool> gripped(ns);
  for (int s = 0; s < ns; ++s) gripped[s] = o.held[s] || o.moved[s];
  check_held(cell, net, gripped);

  std::vector<bool> fixed(net.nodes, false);
  Eigen::VectorXd prescribed = Eigen::VectorXd::Zero(6 * net.nodes);  // translations of the grips
  for (int s = 0; s < ns; ++s) {
    const int n = net.node[s];
    if (n < 0 || !gripped[s]) continue;
    fixed[n] = true;
    if (o.moved[s]) prescribed[6 * n + o.axis] = o.displacement;
  }
  const Dofs dofs = number_dofs(net.nodes, fixed);
  const SparseMatrix K = assemble(cell, net, dofs);
  const SolveOptions& so = o.solver;
  SparseMatrix coarse;
  if (resolve(so.method, dofs.free) == Method::kCgTwoLevel) coarse = rigid_aggregates(cell, net, dofs, so.aggregate > 0 ? so.aggregate : auto_aggregate(net.nodes));
  const SparseMatrix* coarse_ptr = resolve(so.method, dofs.free) == Method::kCgTwoLevel ? &coarse : nullptr;
  const int nb = static_cast<int>(cell.bonds.size());
  auto bond_motion = [&](int b, const Eigen::VectorXd* u) {
    Vector12 q;
    const int ni = net.node[cell.bonds[b].i], nj = net.node[cell.bonds[b].j];
    for (int k = 0; k < 6; ++k) {
      q[k] = dofs.of(ni, k) >= 0 ? (u ? (*u)[dofs.of(ni, k)] : 0.0) : prescribed[6 * ni + k];
      q[6 + k] = dofs.of(nj, k) >= 0 ? (u ? (*u)[dofs.of(nj, k)] : 0.0) : prescribed[6 * nj + k];
    }
    return q;
  };
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(dofs.free, 1);  // -K_fp u_p
  for (int b = 0; b < nb; ++b) {
    if (!net.stiff[b]) continue;
    const Vector12 load = -net.tangents[b].stiffness * bond_motion(b, nullptr);
    const std::array<int, 12> g = bond_dofs(cell, net, dofs, b);
    for (int r = 0; r < 12; ++r)
      if (g[r] >= 0) F(g[r], 0) += load[r];
  }
  TensionResult out;
  out.assembly_seconds = t0.seconds();
  const Eigen::VectorXd u = solve(K, F, o.solver, &out.solve, block_starts(dofs), coarse_ptr).col(0);

  // reaction: minus the bond forces on the moved spheres, along the axis
  for (int b = 0; b < nb; ++b) {
    if (!net.stiff[b]) continue;
    const Vector12 f = -net.tangents[b].stiffness * bond_motion(b, &u);
    if (o.moved[cell.bonds[b].i]) out.force -= f[o.axis];
    if (o.moved[cell.bonds[b].j]) out.force -= f[6 + o.axis];
  }
  out.stiffness = out.force / o.displacement;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo, c_held = Vec3::Zero(), c_moved = Vec3::Zero();
  for (int s = 0; s < ns; ++s) {
    const Sphere& sp = cell.spheres[s];
    lo = lo.cwiseMin(sp.x - Vec3::Constant(sp.radius));
    hi = hi.cwiseMax(sp.x + Vec3::Constant(sp.radius));
    if (o.held[s]) c_held += sp.x / n_held;
    if (o.moved[s]) c_moved += sp.x / n_moved;
  }
  const Vec3 extent = hi - lo;
  out.length = std::fabs(c_moved[o.axis] - c_held[o.axis]);
  out.area = extent[(o.axis + 1) % 3] * extent[(o.axis + 2) % 3];
  out.apparent_E = out.stiffness * out.length / out.area;
  out.loaded_spheres = net.nodes;
  for (int b = 0; b < nb; ++b) out.stiff_bonds += net.stiff[b];
  out.unknowns = dofs.free;
  out.unbonded_tags = net.unbonded_tags;
  return out;
}

}  // namespace fjs
