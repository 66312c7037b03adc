// Two-level preconditioner for Eigen's ConjugateGradient on the bonded network's stiffness:
// a smoother (the block-Jacobi inverse of each sphere's 6 x 6 block, damped) and a coarse
// correction in the span of the rigid-body motions of spatial aggregates of spheres (the
// columns of a prolongation P, network.h rigid_aggregates), the coarse matrix P^T K P
// factorised by CHOLMOD (Eigen's simplicial LL^T without it). Block Jacobi alone needs
// iterations growing as the cell's edge in spheres; the coarse space of the motions that
// strain no bond takes the smooth error away, so the iterations stay about constant.
// Symmetric multiplicative cycle (pre-smooth, coarse, post-smooth; K P stored so that the cycle
// costs one product with K): positive definite for a
// damping w with w lambda_max(D^-1 K) < 2; lambda_max is estimated by power iteration.
#pragma once

#include <Eigen/SparseCholesky>
#include <cmath>

#include "block_jacobi.h"
#include "network.h"
#ifdef FJS_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace fjs {

class TwoLevelPreconditioner {
public:
  using Scalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };

  void set_blocks(std::vector<int> starts) { smoother_.set_blocks(std::move(starts)); }
  void set_prolongation(const SparseMatrix* P) { P_ = P; }
  // the matrix itself (Eigen's CG hands compute() a Ref to it, which may be a temporary), whole,
  // and its lower triangle, with which the cycle's products are taken (half the memory traffic)
  void set_matrix(const SparseMatrix* K, const SparseMatrix* lower) { K_ = K, L_ = lower; }

  Eigen::Index rows() const { return K_ ? K_->rows() : 0; }
  Eigen::Index cols() const { return K_ ? K_->cols() : 0; }

  template <typename M>
  TwoLevelPreconditioner& analyzePattern(const M&) { return *this; }
  template <typename M>
  TwoLevelPreconditioner& factorize(const M&) {
    const SparseMatrix& K = *K_;
    info_ = Eigen::Success;
    smoother_.factorize(K);
    if (smoother_.info() != Eigen::Success) info_ = Eigen::NumericalIssue;
    damping_ = 1.4 / lambda_max(K);
    if (P_ && P_->cols() > 0) {
      KP_ = K * (*P_);
      const SparseMatrix Kc = SparseMatrix(P_->transpose()) * KP_;
      coarse_nonzeros_ = static_cast<double>(Kc.nonZeros());
      coarse_.compute(Kc);
      if (coarse_.info() != Eigen::Success) info_ = Eigen::NumericalIssue;
    }
    return *this;
  }
  template <typename M>
  TwoLevelPreconditioner& compute(const M& K) { return factorize(K); }

  template <typename Rhs, typename Dest>
  void _solve_impl(const Rhs& b, Dest& x) const {
    Eigen::VectorXd z = damping_ * smoother_.solve(b);  // pre-smooth
    Eigen::VectorXd r = b - L_->selfadjointView<Eigen::Lower>() * z;
    if (P_ && P_->cols() > 0) {  // coarse correction; its residual from K P, stored (a third of K)
      const Eigen::VectorXd ec = coarse_.solve(Eigen::VectorXd(P_->transpose() * r));
      z += (*P_) * ec;
      r -= KP_ * ec;
    }
    x = z + damping_ * smoother_.solve(r);  // post-smooth
  }

  template <typename Rhs>
  const Eigen::Solve<TwoLevelPreconditioner, Rhs> solve(const Eigen::MatrixBase<Rhs>& b) const {
    return Eigen::Solve<TwoLevelPreconditioner, Rhs>(*this, b.derived());
  }

  Eigen::ComputationInfo info() const { return info_; }
  double coarse_nonzeros() const { return coarse_nonzeros_; }
  double damping() const { return damping_; }
  double coarse_peak_bytes() const {
#ifdef FJS_HAVE_CHOLMOD
    return static_cast<double>(const_cast<decltype(coarse_)&>(coarse_).cholmod().memory_usage);
#else
    return 0;
#endif
  }

private:
  // largest eigenvalue of D^-1 K (D the block diagonal) by power iteration, a lower bound
  // raised by 10 % (20 iterations reach within a few per cent on these networks)
  double lambda_max(const SparseMatrix& K) const {
    Eigen::VectorXd v = Eigen::VectorXd::Ones(K.rows());
    for (Eigen::Index k = 0; k < v.size(); ++k) v[k] += 0.5 * std::sin(1.7 * static_cast<double>(k));
    double lambda = 1;
    for (int it = 0; it < 20; ++it) {
      v /= v.norm();
      Eigen::VectorXd w = smoother_.solve(Eigen::VectorXd(K * v));
      lambda = w.norm();
      v = w;
    }
    return 1.1 * lambda;
  }

#ifdef FJS_HAVE_CHOLMOD
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> coarse_;
#else
  Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> coarse_;
#endif
  BlockJacobiPreconditioner smoother_;
  const SparseMatrix* K_ = nullptr;
  const SparseMatrix* L_ = nullptr;
  const SparseMatrix* P_ = nullptr;
  SparseMatrix KP_;
  double damping_ = 1, coarse_nonzeros_ = 0;
  Eigen::ComputationInfo info_ = Eigen::Success;
};

}  // namespace fjs
