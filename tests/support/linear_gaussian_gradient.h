#pragma once
/// The gradient of E[R] with respect to theta for the linear-Gaussian problem of
/// linear_gaussian_exact.h (SPEC.md 3.4), and the best stationary linear gain: the ground truth
/// of the policy-gradient tests.
///
/// Computed by a route independent of linear_gaussian_exact.cpp's trajectory factor: the first
/// two moments of s_t are propagated, m_{t+1} = (A + B K) m_t, S_{t+1} = (A + B K) S_t (A + B K)'
/// + sigma^2 B B' + W, with a_t ~ N(K m_t, K S_t K' + sigma^2 I), so
///   E[R] = -sum_t gamma^(t-1) (tr(Q S_t) + m_t'Q m_t + tr(C Sa_t) + ma_t'C ma_t),
/// and each parameter's tangent (dK = the unit matrix of one gain) is propagated alongside
/// (forward-mode differentiation of the same recursion, exact up to rounding).

#include <Eigen/Core>

#include "support/linear_gaussian_exact.h"

namespace bps::testing {

struct ExpectedReturnGradient {
  double value = 0.0;        ///< E[R]
  Eigen::VectorXd gradient;  ///< dE[R]/dtheta, theta = K row-major
};

/// E[R] and its exact gradient at problem.K.
ExpectedReturnGradient ExpectedReturnAndGradient(const LinearGaussianProblem& problem);

struct ExpectedReturnMaximum {
  Eigen::VectorXd theta;  ///< the maximiser of E[R] over K (sigma fixed)
  double value = 0.0;     ///< E[R] there
  double gradient_norm = 0.0;  ///< |dE[R]/dtheta| there, a convergence certificate
  int iterations = 0;
};

/// Maximises the closed-form E[R] over theta by damped Newton steps (the Hessian from central
/// differences of the exact gradient) with a backtracking line search, from problem.K. Falls
/// back to a gradient step where the Hessian is not negative definite. Finds the local maximum
/// nearest the start: start from a stabilising gain.
ExpectedReturnMaximum MaximiseExpectedReturn(const LinearGaussianProblem& problem,
                                             int max_iterations = 100);

}  // namespace bps::testing
