#pragma once
/// One episode of a plant under a policy: the rollout model of the thesis (eq. 3.1-3.3) and the
/// single-trajectory estimate of J (Alg. 11).
///
/// Conventions (SPEC.md 2): t = 1..n, R = sum_t gamma^(t-1) r_t, J(theta) = E[exp(kappa R)].
/// At step t the policy acts on s_t, the reward is r(s_t, a_t), then the plant steps to s_{t+1}
/// (not computed after the last step).

#include <vector>

#include "rollout/plant.h"
#include "rollout/policy.h"
#include "rollout/random.h"
#include "rollout/reward.h"

namespace bps {

/// What one episode needs; references to immutable models, cheap to copy.
struct EpisodeModel {
  const Plant* plant = nullptr;
  const Policy* policy = nullptr;
  const Reward* reward = nullptr;
  int horizon = 1000;   ///< n, steps per episode
  double gamma = 0.99;  ///< discount, in (0, 1]
  double kappa = 1.0;   ///< inverse temperature of the posterior, > 0 (SPEC.md 2)
};

/// sum_{t=first}^{last} gamma^(t-1), the discount weight of steps first..last (1-based).
double DiscountSum(double gamma, int first, int last);

/// The result of one episode without its time series.
struct EpisodeReturn {
  double discounted_return = 0.0;  ///< R = sum_t gamma^(t-1) r_t, failure rewards included
  int failed_at = 0;               ///< 1-based step of the first failure, 0 if none
};

/// Runs one episode from a sampled initial state with exploration noise; the N = 1 estimate of
/// the thesis is exp(kappa R), so log J_hat = kappa * discounted_return.
EpisodeReturn RunEpisode(const EpisodeModel& model, const double* theta, Rng& rng);

/// The same episode with its random numbers given as standard normals (the correlated
/// pseudo-marginal sampler's u, issue 12): initial_state_normals() for s_1, then for each
/// step t = 1..n the action_dim() exploration normals (a = Mean + sigma z) and the
/// process_noise_normals() of the step after it, EpisodeNoiseDimension(model) in all. The same
/// distribution as RunEpisode's for z ~ N(0, I). Throws std::logic_error when the plant cannot
/// take given normals.
EpisodeReturn RunEpisode(const EpisodeModel& model, const double* theta, const double* normals);
/// How many normals that takes; -1 when the plant cannot take them.
int EpisodeNoiseDimension(const EpisodeModel& model);

/// A whole episode's time series, for `bps simulate`, plots and policy gradients.
struct Trajectory {
  int state_dim = 0;
  int action_dim = 0;
  double dt = 0.0;
  std::vector<double> states;   ///< steps x state_dim, row-major; s_1..s_T
  std::vector<double> actions;  ///< steps x action_dim, row-major; a_1..a_T
  std::vector<double> rewards;  ///< r_1..r_T (failure reward on a failed step)
  double discounted_return = 0.0;
  int failed_at = 0;            ///< as in EpisodeReturn
  int steps() const { return static_cast<int>(rewards.size()); }
};

struct SimulateOptions {
  bool noise_free = false;                ///< act with the policy mean (the thesis' test runs)
  const double* initial_state = nullptr;  ///< if set, s_1; otherwise drawn from eta
};

/// Runs one episode and records it. Steps after a terminating failure are not recorded; after a
/// non-terminating one they are recorded with the frozen state.
Trajectory SimulateEpisode(const EpisodeModel& model, const double* theta, Rng& rng,
                           const SimulateOptions& options = {});

}  // namespace bps
