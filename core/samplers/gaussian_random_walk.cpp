#include "samplers/gaussian_random_walk.h"

#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

namespace bps {

GaussianRandomWalk::GaussianRandomWalk(const Eigen::MatrixXd& covariance) {
  const Eigen::LLT<Eigen::MatrixXd> llt(covariance);
  if (covariance.rows() < 1 || covariance.rows() != covariance.cols() ||
      llt.info() != Eigen::Success) {
    throw std::invalid_argument("GaussianRandomWalk: the covariance must be symmetric positive "
                                "definite");
  }
  factor_ = llt.matrixL();
  noise_.resize(covariance.rows());
}

void GaussianRandomWalk::Propose(const Eigen::VectorXd& current, Rng& rng,
                                 Eigen::VectorXd* proposed) {
  const int d = static_cast<int>(factor_.rows());
  if (current.size() != d) {
    throw std::invalid_argument("GaussianRandomWalk: expected a state of " + std::to_string(d) +
                                " entries, got " + std::to_string(current.size()));
  }
  for (int k = 0; k < d; ++k) noise_[k] = StandardNormal(rng);
  // The dense product, as the sampler computed it before proposals were pluggable: same bits.
  *proposed = current + factor_ * noise_;
}

}  // namespace bps
