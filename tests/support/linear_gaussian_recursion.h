#pragma once
/// log J(theta) of the linear-Gaussian problem (linear_gaussian_exact.h) by a backward recursion
/// over time instead of one Gaussian integral over the whole trajectory: O(n (ds + da)^3) instead
/// of O((n (2 ds + da))^3), some 30 times faster at n = 10, ds = 2, so that a sampler with an
/// exact log-target can run hundreds of chains in a test (pmmh_sbc_test.cpp). A second route to
/// the same closed form; linear_gaussian_recursion_test.cpp checks the two agree.
///
/// With q_t = kappa gamma^(t-1), V_{n+1}(s) = 1 and V_t(s) = E[exp(-q_t (s'Qs + a'Ca))
/// V_{t+1}(A s + B a + w)] for a = K s + sigma e, each V_t(s) = k_t exp(-s' P_t s): the step's
/// y = (a, s_{t+1}) = H_s s + H_v v, v = (e, w_std) ~ N(0, I), H_s = [K; A + B K],
/// H_v = [sigma I, 0; sigma B, L_W] (L_W L_W' = W), N = blockdiag(q_t C, P_{t+1}), and the
/// scalar identity of linear_gaussian_exact.h in matrix form gives
///
///   X = I + 2 H_v' N H_v,  P_t = q_t Q + H_s' (N - 2 N H_v X^-1 H_v' N) H_s,
///   log k_t = log k_{t+1} - 1/2 log det X;
///
/// and finally log J = log k_1 + log E[exp(-s_1' P_1 s_1)] for s_1 ~ N(m0, S0), the same identity
/// once more.

#include "support/linear_gaussian_exact.h"

namespace bps::testing {

/// The recursion for one problem at any gain: the noise factors and the step's fixed blocks are
/// computed once, and the matrices live on the stack (ds + da <= 8; fixed 3 x 3 for ds = 2,
/// da = 1), so a sampler's log-target pays only the n small steps.
class LogJRecursion {
 public:
  /// Throws std::invalid_argument for a horizon < 1 or ds + da > 8 (use ExactLogJ there).
  explicit LogJRecursion(const LinearGaussianProblem& problem);
  /// log J at the gain K (da x ds); -infinity where the recursion overflows (a gain so unstable
  /// that J underflows: no chain can accept it). Throws std::invalid_argument for a K of the
  /// wrong size.
  double LogJ(const Eigen::MatrixXd& K) const;

 private:
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 8, 8>;
  int ds_ = 0, da_ = 0, horizon_ = 0;
  double kappa_ = 0.0, gamma_ = 1.0;
  Small A_, B_, Q_, C_;
  Small m0_;  // ds x 1
  Small noise_step_;    // H_v
  Small initial_root_;  // L_0, L_0 L_0' = S0
};

/// log J(theta) at problem.K, LogJRecursion(problem).LogJ(problem.K).
double ExactLogJByRecursion(const LinearGaussianProblem& problem);

}  // namespace bps::testing
