#pragma once
/// The exact posterior pi(theta) ~ mu(theta) J(theta) of a two-gain linear-Gaussian problem
/// (SPEC.md 3.4: one action, two states, theta = K = (k_1, k_2)) on a 2-D grid over the
/// closed-form log J (linear_gaussian_exact.h) plus the Gaussian prior mu = N(m_mu, Sigma_mu):
/// the ground truth the samplers' tests compare chains with.
///
/// The trapezoid rule on a box with step h. The log density is smooth and, when the box is wide
/// enough, decays to nothing inside it, where the trapezoid rule converges faster than any power
/// of h (a test checks its step by comparing h with 2h). "Wide enough" is checked: the log
/// density on the box's edges must be below the peak's by 30 (a relative e^-30 ~ 1e-13), else
/// std::runtime_error("grid too narrow for the posterior").

#include <Eigen/Core>

#include "support/linear_gaussian_exact.h"

namespace bps::testing {

struct GridBox {
  Eigen::Vector2d lower;
  Eigen::Vector2d upper;
};

/// The box m_mu +- half_width_sds prior sds in each coordinate (sds from the diagonal of
/// Sigma_mu).
GridBox PriorBox(const Eigen::Vector2d& prior_mean, const Eigen::Matrix2d& prior_cov,
                 double half_width_sds);

struct GridPosterior {
  Eigen::Vector2d mean;
  Eigen::Matrix2d cov;
  /// log Z, Z = integral of mu(theta) J(theta) dtheta = E_mu[J] with mu normalised: the
  /// probability of the optimality event O = 1 when theta ~ mu (pmmh_sbc_test.cpp).
  double log_evidence = 0.0;
};

/// Mean, covariance and evidence of the exact posterior of `problem` (its K is ignored: theta
/// runs over the grid; its kappa is the posterior's temperature) on `box` with step `step`.
/// Throws std::invalid_argument unless the problem has two gains, Sigma_mu is positive definite,
/// the box is non-empty and the step positive and finite; std::runtime_error if the box is too
/// narrow (see above).
GridPosterior ExactGridPosterior(const LinearGaussianProblem& problem,
                                 const Eigen::Vector2d& prior_mean,
                                 const Eigen::Matrix2d& prior_cov, const GridBox& box,
                                 double step);

}  // namespace bps::testing
