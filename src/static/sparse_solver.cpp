#include "sparse_solver.h"
#include "stopwatch.h"

#include "block_jacobi.h"
#include "two_level.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <algorithm>
#ifdef FJS_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace fjs {

namespace {


const char* kNotPositive =
    "the network's stiffness is not positive definite: a mechanism (a sphere or cluster held by "
    "too few faces) or a prestress that buckles it";

template <class Factor>
Eigen::MatrixXd direct(Factor& f, const SparseMatrix& K, const Eigen::MatrixXd& F, SolveReport* r) {
  Stopwatch t0;
  f.compute(K);
  r->factor_seconds = t0.seconds();
  if (f.info() != Eigen::Success) throw StaticError(kNotPositive);
  t0.reset();
  Eigen::MatrixXd U = f.solve(F);
  r->solve_seconds = t0.seconds();
  if (f.info() != Eigen::Success || !U.allFinite()) throw StaticError(kNotPositive);
  return U;
}

template <class Cg>
Eigen::MatrixXd iterative(Cg& cg, const SparseMatrix& K, const Eigen::MatrixXd& F, const SolveOptions& o,
                          SolveReport* r) {
  Stopwatch t0;
  cg.setTolerance(o.tolerance);
  cg.setMaxIterations(o.max_iterations > 0 ? o.max_iterations : 10 * static_cast<int>(K.rows()));
  cg.compute(K);
  r->factor_seconds = t0.seconds();
  if (cg.info() != Eigen::Success) throw StaticError(kNotPositive);
  t0.reset();
  Eigen::MatrixXd U(F.rows(), F.cols());
  for (int c = 0; c < F.cols(); ++c) {
    if (F.col(c).squaredNorm() == 0) {
      U.col(c).setZero();
      continue;
    }
    U.col(c) = cg.solve(F.col(c));
    r->iterations = std::max(r->iterations, static_cast<int>(cg.iterations()));
    if (cg.info() != Eigen::Success)
      throw StaticError("conjugate gradients stopped at relative residual " + std::to_string(cg.error()) +
                        " after " + std::to_string(cg.iterations()) + " iterations (tolerance " +
                        std::to_string(o.tolerance) + ")");
  }
  r->solve_seconds = t0.seconds();
  return U;
}

}  // namespace

const char* method_name(Method m) {
  switch (m) {
    case Method::kAuto: return "auto";
    case Method::kCholmod: return "cholmod";
    case Method::kSimplicial: return "simplicial";
    case Method::kCgDiagonal: return "cg-diagonal";
    case Method::kCgBlockJacobi: return "cg";
    case Method::kCgIncompleteCholesky: return "cg-ic";
    case Method::kCgTwoLevel: return "cg-twolevel";
  }
  return "?";
}

bool cholmod_available() {
#ifdef FJS_HAVE_CHOLMOD
  return true;
#else
  return false;
#endif
}

Method resolve(Method m, int unknowns) {
  if (m == Method::kCholmod && !cholmod_available()) return Method::kSimplicial;
  if (m != Method::kAuto) return m;
  if (unknowns > kAutoDirectLimit) return Method::kCgTwoLevel;
  return cholmod_available() ? Method::kCholmod : Method::kSimplicial;
}

Eigen::MatrixXd solve(const SparseMatrix& K, const Eigen::MatrixXd& F, const SolveOptions& options,
                      SolveReport* report, const std::vector<int>& blocks, const SparseMatrix* coarse) {
  SolveReport r;
  r.used = resolve(options.method, static_cast<int>(K.rows()));
  Eigen::MatrixXd U;
  if (K.rows() == 0) {
    U.resize(0, F.cols());
  } else if (r.used == Method::kCholmod) {
#ifdef FJS_HAVE_CHOLMOD
    Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> f;
    U = direct(f, K, F, &r);
    r.factor_nonzeros = f.cholmod().lnz;
    r.peak_bytes = static_cast<double>(f.cholmod().memory_usage);
#endif
  } else if (r.used == Method::kSimplicial) {
    Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> f;
    U = direct(f, K, F, &r);
    r.factor_nonzeros = static_cast<double>(f.matrixL().nestedExpression().nonZeros());
  } else if (r.used == Method::kCgDiagonal) {
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>> cg;
    U = iterative(cg, K, F, options, &r);
  } else if (r.used == Method::kCgBlockJacobi) {
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, BlockJacobiPreconditioner> cg;
    cg.preconditioner().set_blocks(blocks);
    U = iterative(cg, K, F, options, &r);
  } else if (r.used == Method::kCgTwoLevel) {
    if (!coarse) throw StaticError("the two-level solver needs its coarse space");
    // CG's products with the lower triangle alone (selfadjoint view): half the memory traffic
    const SparseMatrix L = K.triangularView<Eigen::Lower>();
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower, TwoLevelPreconditioner> cg;
    cg.preconditioner().set_blocks(blocks);
    cg.preconditioner().set_prolongation(coarse);
    cg.preconditioner().set_matrix(&K, &L);
    U = iterative(cg, L, F, options, &r);
    r.coarse_unknowns = static_cast<int>(coarse->cols());
    r.coarse_nonzeros = cg.preconditioner().coarse_nonzeros();
    r.coarse_peak_bytes = cg.preconditioner().coarse_peak_bytes();
  } else {
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>> cg;
    U = iterative(cg, K, F, options, &r);
    r.factor_nonzeros = static_cast<double>(cg.preconditioner().matrixL().nonZeros());
  }
  for (int c = 0; c < F.cols(); ++c) {
    const double fn = F.col(c).norm();
    if (fn > 0) r.residual = std::max(r.residual, (K * U.col(c) - F.col(c)).norm() / fn);
  }
  r.matrix_nonzeros = static_cast<double>(K.nonZeros());
  if (report) *report = r;
  return U;
}

}  // namespace fjs
