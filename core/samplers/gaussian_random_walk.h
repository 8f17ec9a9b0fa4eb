#pragma once
/// The fixed Gaussian random walk theta' = theta + L z, z ~ N(0, I), L L^T = Sigma_q (thesis
/// Alg. 4 with a full covariance): the default proposal of MetropolisHastings. Symmetric, so
/// q cancels in the acceptance ratio.

#include <Eigen/Core>

#include "samplers/proposal.h"

namespace bps {

class GaussianRandomWalk final : public Proposal {
 public:
  /// `covariance` is Sigma_q, d x d, symmetric positive definite; throws std::invalid_argument
  /// otherwise (Cholesky fails).
  explicit GaussianRandomWalk(const Eigen::MatrixXd& covariance);

  /// d standard normals from `rng`, in order, then current + L z.
  void Propose(const Eigen::VectorXd& current, Rng& rng, Eigen::VectorXd* proposed) override;
  bool is_symmetric() const override { return true; }

  const Eigen::MatrixXd& factor() const { return factor_; }

 private:
  Eigen::MatrixXd factor_;  // L, lower triangular, stored dense
  Eigen::VectorXd noise_;   // workspace
};

}  // namespace bps
