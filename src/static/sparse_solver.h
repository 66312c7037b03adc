// The sparse symmetric positive definite solves of the static problems: a direct Cholesky
// (SuiteSparse CHOLMOD when built with it, else Eigen's simplicial LL^T) or Eigen's
// preconditioned conjugate gradients. Which is used by default was chosen by measurement
// (bench/README.md, "Static homogenisation").
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

#include "network.h"

namespace fjs {

enum class Method { kAuto, kCholmod, kSimplicial, kCgDiagonal, kCgBlockJacobi, kCgIncompleteCholesky, kCgTwoLevel };

// "auto", "cholmod", "simplicial", "cg-diagonal", "cg" (block Jacobi), "cg-ic", "cg-twolevel".
const char* method_name(Method m);
bool cholmod_available();
// Above this many free unknowns kAuto takes the two-level CG: on periodic random cells it is
// faster than CHOLMOD from a few hundred spheres on (bench/README.md).
constexpr int kAutoDirectLimit = 1000;

struct SolveOptions {
  Method method = Method::kAuto;
  double tolerance = 1e-8;   // iterative: relative residual |K u - f| / |f| (C to ~1e-10, bench/README.md)
  int max_iterations = 0;    // iterative: 0 = 10 x unknowns
  double aggregate = 0;      // two-level: spheres per aggregate of the coarse space; 0 = auto_aggregate()
};

struct SolveReport {
  Method used = Method::kAuto;
  double factor_seconds = 0, solve_seconds = 0;
  int iterations = 0;        // most over the right-hand sides (iterative)
  double residual = 0;       // largest relative residual over the right-hand sides
  double matrix_nonzeros = 0;  // stored entries of K (both triangles)
  double factor_nonzeros = 0;  // entries of the Cholesky factor L (direct) or the preconditioner (cg-ic)
  double peak_bytes = 0;       // CHOLMOD's peak memory (cholmod_common.memory_usage); 0 otherwise
  int coarse_unknowns = 0;     // two-level: columns of the coarse space (6 per aggregate)
  double coarse_nonzeros = 0;  // two-level: entries of P^T K P
  double coarse_peak_bytes = 0;  // two-level: CHOLMOD's peak memory for the coarse factor
};

// Solves K U = F for every column of F. Throws StaticError when K is not positive definite
// (a mechanism the cluster check cannot see, or a prestress that buckles the network) or the
// iterative solver does not reach the tolerance.
// blocks: first unknown of each sphere's block, then K.rows() (the block-Jacobi preconditioner).
// coarse: the prolongation of the two-level preconditioner (rigid_aggregates), needed by kCgTwoLevel.
Eigen::MatrixXd solve(const SparseMatrix& K, const Eigen::MatrixXd& F, const SolveOptions& options,
                      SolveReport* report, const std::vector<int>& blocks = {}, const SparseMatrix* coarse = nullptr);

Method resolve(Method m, int unknowns);

// The default size of the two-level solver's aggregates: 64 spheres, more above 102,400 spheres so
// that the coarse problem stays at about 9,600 unknowns (its CHOLMOD factor costs as its size
// squared; bench/README.md).
inline double auto_aggregate(int spheres) { return std::max(64.0, spheres / 1600.0); }

}  // namespace fjs
