#pragma once
/// Closed forms for the linear-Gaussian plant of SPEC.md 3.4 under the linear Gaussian policy and
/// the quadratic reward, for the tests that prove estimators and samplers right.
///
/// The model: s_1 ~ N(m0, S0), a_t = K s_t + sigma e_t, s_{t+1} = A s_t + B a_t + w_t with
/// e_t ~ N(0, I), w_t ~ N(0, W); r_t = -(s_t' Q s_t + a_t' C a_t);
/// R = sum_{t=1..n} gamma^(t-1) r_t; J = E[exp(kappa R)].
///
/// The trajectory z = (s_1, a_1, ..., s_n, a_n) is an affine map of independent standard normals,
/// z = m + G xi with xi = (xi_1, e_1, xi_w1, e_2, ..., e_n) ~ N(0, I_p), so its covariance S = G G'
/// may be singular (sigma = 0, W = 0, ...) and is never inverted. With
/// M = blockdiag(kappa gamma^(t-1) Q, kappa gamma^(t-1) C), kappa R = -z' M z and
///
///   J = E[exp(-z' M z)] = det(P)^(-1/2) exp(2 m'M G P^-1 G'M m - m'M m),  P = I_p + 2 G'M G,
///
/// from completing the square in the Gaussian integral over xi. By Sylvester's determinant identity
/// det P = det(I + 2 S M) and by Woodbury M - 2 M G P^-1 G'M = (I + 2 M S)^-1 M, so this is
/// log J = -1/2 log det(I + 2 S M) - m'(I + 2 M S)^-1 M m; P is positive definite whatever S is.
/// Scalar check: z ~ N(m, s2), J = E[exp(-c z^2)] = (1 + 2 c s2)^(-1/2) exp(-c m^2 / (1 + 2 c s2)).


#include <Eigen/Core>

#include "plants/linear_gaussian.h"
#include "policies/linear_gaussian_policy.h"
#include "rewards/quadratic_reward.h"
#include "rollout/episode.h"

namespace bps::testing {

/// Everything the closed forms need; the same numbers build the core's plant, policy, reward.
struct LinearGaussianProblem {
  Eigen::MatrixXd A;   ///< ds x ds
  Eigen::MatrixXd B;   ///< ds x da
  Eigen::MatrixXd W;   ///< ds x ds, process noise covariance
  Eigen::VectorXd m0;  ///< ds
  Eigen::MatrixXd S0;  ///< ds x ds
  Eigen::MatrixXd K;   ///< da x ds policy gain; theta = K row-major
  double sigma = 0.0;  ///< exploration noise sd
  Eigen::MatrixXd Q;   ///< ds x ds
  Eigen::MatrixXd C;   ///< da x da
  int horizon = 10;
  double gamma = 1.0;
  double kappa = 1.0;

  int state_dim() const { return static_cast<int>(A.rows()); }
  int action_dim() const { return static_cast<int>(B.cols()); }
  /// K flattened row-major, the policy parameter of LinearGaussianPolicy.
  Eigen::VectorXd theta() const;
  /// The same problem with K taken from a row-major theta.
  LinearGaussianProblem WithTheta(const Eigen::VectorXd& theta) const;
};

/// z = mean + factor * xi with xi ~ N(0, I); covariance = factor factor'.
struct GaussianFactor {
  Eigen::VectorXd mean;
  Eigen::MatrixXd factor;
  Eigen::MatrixXd Covariance() const { return factor * factor.transpose(); }
};

/// A factor L with L L' = covariance for a symmetric positive semi-definite matrix (its own
/// eigen-decomposition, independent of the core's CovarianceFactor).
Eigen::MatrixXd SymmetricSquareRoot(const Eigen::MatrixXd& covariance);

/// The joint Gaussian of z = (s_1, a_1, ..., s_n, a_n), length n (ds + da).
GaussianFactor TrajectoryDistribution(const LinearGaussianProblem& problem);

/// M = blockdiag(kappa gamma^(t-1) Q, kappa gamma^(t-1) C), t = 1..n, so kappa R = -z' M z.
Eigen::MatrixXd RewardWeight(const LinearGaussianProblem& problem);

/// log E[exp(-z' M z)] for z = mean + factor xi and a symmetric positive semi-definite M.
double LogExpectedExpNegativeQuadratic(const GaussianFactor& z, const Eigen::MatrixXd& M);

/// log J(theta) = log E[exp(kappa R)], closed form.
double ExactLogJ(const LinearGaussianProblem& problem);

/// E[R] = -sum_t gamma^(t-1) (tr(Q S_t) + m_t' Q m_t + tr(C Sa_t) + ma_t' C ma_t).
double ExactExpectedReturn(const LinearGaussianProblem& problem);

/// The core's plant, policy and reward built from a problem; model() points into this object
/// (computed on each call, so the object may be moved but must outlive the model).
class LinearGaussianRollout {
 public:
  explicit LinearGaussianRollout(const LinearGaussianProblem& problem);
  EpisodeModel model() const;
  const LinearGaussianPlant& plant() const { return plant_; }
  const LinearGaussianPolicy& policy() const { return policy_; }
  const QuadraticReward& reward() const { return reward_; }

 private:
  LinearGaussianProblem problem_;
  LinearGaussianPlant plant_;
  LinearGaussianPolicy policy_;
  QuadraticReward reward_;
};

/// The filter tests' problem: ds = 2, da = 1, a damped double integrator (A = [[1, 0.1], [0,
/// 0.95]], B = (0.005, 0.1)) with process noise diag(1e-3, 4e-3), s_1 ~ N((1, 0), diag(0.09,
/// 0.04)), under the stabilising gain K = (-2, -1.5) with sigma 0.5, Q = diag(1, 0.1), C = 0.1,
/// gamma 0.95; `horizon` steps at `kappa`.
LinearGaussianProblem DampedDoubleIntegrator(int horizon, double kappa);

/// The sampler tests' scalar problem: s_{t+1} = s_t + 0.5 u_t + w_t (w ~ N(0, 0.01)), s_1 ~
/// N(1, 0.25), u_t = theta s_t + 0.3 e_t, r = -(s^2 + 0.1 u^2), n = 10, gamma = 1, kappa = 0.5
/// (Var(log J_hat) for N = 1 near 0.8 at the posterior mean, so an N = 1 chain mixes).
LinearGaussianProblem ScalarSamplerProblem();

}  // namespace bps::testing
