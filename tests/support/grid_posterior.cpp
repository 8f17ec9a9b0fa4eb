#include "support/grid_posterior.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace bps::testing {

GridBox PriorBox(const Eigen::Vector2d& prior_mean, const Eigen::Matrix2d& prior_cov,
                 double half_width_sds) {
  const Eigen::Vector2d half = half_width_sds * prior_cov.diagonal().cwiseSqrt();
  return GridBox{prior_mean - half, prior_mean + half};
}

GridPosterior ExactGridPosterior(const LinearGaussianProblem& problem,
                                 const Eigen::Vector2d& prior_mean,
                                 const Eigen::Matrix2d& prior_cov, const GridBox& box,
                                 double step) {
  if (problem.action_dim() * problem.state_dim() != 2) {
    throw std::invalid_argument("grid posterior: the problem must have two gains");
  }
  const Eigen::LLT<Eigen::Matrix2d> prior(prior_cov);
  if (prior.info() != Eigen::Success) {
    throw std::invalid_argument("grid posterior: the prior covariance is not positive definite");
  }
  if (!(step > 0.0) || !std::isfinite(step) || !(box.upper.array() > box.lower.array()).all()) {
    throw std::invalid_argument("grid posterior: needs a positive step and a non-empty box");
  }
  const Eigen::Vector2i n = ((box.upper - box.lower) / step).array().round().cast<int>();
  const Eigen::Matrix2d precision = prior_cov.inverse();
  const auto point = [&](int i, int j) {
    return Eigen::Vector2d(box.lower[0] + i * step, box.lower[1] + j * step);
  };
  // log mu (without its constant) + log J on the grid, then weights relative to the peak.
  std::vector<double> log_density((n[0] + 1) * (n[1] + 1));
  double largest = -std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n[0]; ++i) {
    for (int j = 0; j <= n[1]; ++j) {
      const Eigen::Vector2d k = point(i, j);
      const Eigen::Vector2d d = k - prior_mean;
      const double value =
          -0.5 * d.dot(precision * d) + ExactLogJ(problem.WithTheta(Eigen::VectorXd(k)));
      log_density[i * (n[1] + 1) + j] = value;
      largest = std::max(largest, value);
    }
  }
  double edge = -std::numeric_limits<double>::infinity();
  double mass = 0.0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (int i = 0; i <= n[0]; ++i) {
    for (int j = 0; j <= n[1]; ++j) {
      const bool on_i_edge = i == 0 || i == n[0], on_j_edge = j == 0 || j == n[1];
      const double value = log_density[i * (n[1] + 1) + j];
      if (on_i_edge || on_j_edge) edge = std::max(edge, value);
      const double weight = (on_i_edge ? 0.5 : 1.0) * (on_j_edge ? 0.5 : 1.0) *
                            std::exp(value - largest);
      const Eigen::Vector2d k = point(i, j);
      mass += weight;
      first += weight * k;
      second += weight * k * k.transpose();
    }
  }
  if (edge - largest > -30.0) throw std::runtime_error("grid too narrow for the posterior");
  GridPosterior posterior;
  posterior.mean = first / mass;
  posterior.cov = second / mass - posterior.mean * posterior.mean.transpose();
  // Z = h^2 sum w exp(value) / (2 pi sqrt(det Sigma_mu)); log det from the Cholesky factor.
  const double log_det = 2.0 * prior.matrixLLT().diagonal().array().log().sum();
  posterior.log_evidence = std::log(mass) + largest + 2.0 * std::log(step) -
                           std::log(2.0 * std::numbers::pi) - 0.5 * log_det;
  return posterior;
}

}  // namespace bps::testing
