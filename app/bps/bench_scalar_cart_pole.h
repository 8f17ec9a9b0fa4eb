#pragma once
/// The hand-written reference of `bps bench`: one episode of the thesis' cart-pole (n = 1000,
/// dt = 0.01 s, RK4) under the linear Gaussian policy (sigma = 2 N) with the quadratic reward
/// Q = diag(12, 1.25, 2, 0.25), C = 0.01, gamma = 0.99, written as one scalar loop with the
/// equations inlined: no virtual calls, no odeint, no heap. The rollout code must come within
/// 10% of its speed (issue 2, Performance).

#include "rollout/random.h"

namespace bps::cli {

struct ScalarEpisodeResult {
  double discounted_return = 0.0;  ///< R = sum_t gamma^(t-1) r_t
  int steps = 0;                   ///< steps run (1000 unless the state became non-finite)
};

/// The episode's constants, shared with the bench's model built from the project's classes.
inline constexpr int kScalarHorizon = 1000;
inline constexpr double kScalarDt = 0.01;        ///< s
inline constexpr double kScalarSigma = 2.0;      ///< N, exploration noise sd
inline constexpr double kScalarGamma = 0.99;
inline constexpr double kScalarFailure = -1e8;   ///< reward of a non-finite state

/// Runs one episode with gains theta = (k_phi, k_phi_dot, k_p, k_p_dot). Draws from `rng` in
/// the same order as the project's rollout (4 uniforms for s_1, one normal per step), so the
/// same seed gives the same episode up to rounding.
ScalarEpisodeResult ScalarCartPoleEpisode(const double* theta, Rng& rng);

}  // namespace bps::cli
