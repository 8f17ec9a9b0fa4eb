#pragma once
/// A batch of episodes with the bookkeeping the policy-gradient estimators need: per step the
/// discounted reward gamma^(t-1) r_t and the running sum of grad_theta log h over the steps so
/// far (thesis Alg. 1-3). Collected with the rollout conventions of rollout/episode.h.

#include <vector>

#include "rollout/episode.h"
#include "rollout/episode_source.h"
#include "rollout/random.h"

namespace bps {

/// One episode, as the estimators see it. d = parameter dimension, T = steps actually run
/// (< horizon after a terminating failure; always >= 1 for a collected episode).
struct GradientEpisode {
  /// gamma^(t-1) r_t for t = 1..T (a failure step carries its failure reward; after a
  /// non-terminating failure the remaining steps carry it too, as in RunEpisode).
  std::vector<double> discounted_rewards;
  /// T x d row-major: row t-1 is sum_{tau <= t} grad_theta log h(a_tau | s_tau) (the frozen
  /// steps after a failure add nothing: no action was drawn).
  std::vector<double> cumulative_grad_log;
  /// R = sum of discounted_rewards, accumulated exactly as RunEpisode does (after a
  /// non-terminating failure via DiscountSum, so it may differ from the sum in the last bits).
  double discounted_return = 0.0;
  int failed_at = 0;               ///< 1-based step of the first failure, 0 if none
  int steps() const { return static_cast<int>(discounted_rewards.size()); }
  /// sum_t grad log h over the whole episode (the last row of cumulative_grad_log), length d.
  const double* total_grad_log(int d) const {
    return cumulative_grad_log.data() + (steps() - 1) * d;
  }
};

/// Runs `episodes` independent episodes of `model` under theta with exploration noise.
/// The policy's noise_sd() must be > 0 (grad log h needs it); throws std::invalid_argument
/// otherwise, or for a horizon < 1 or episodes < 0.
///
/// The draws are RunEpisode's, in its order (s_1, then per acting step the action and the
/// plant's noise), so the same seed gives the same returns, bit for bit, as `episodes`
/// successive RunEpisode calls. grad log h is accumulated for every action drawn, including
/// that of a step which then fails on its reward (that step's reward depends on the action).
std::vector<GradientEpisode> CollectEpisodes(const EpisodeModel& model, const double* theta,
                                             int episodes, Rng& rng);

/// The same, refilling `batch` (resized to `episodes`) and reusing its episodes' storage: in a
/// learning loop nothing is allocated after the first batch. Prefer it wherever batches repeat:
/// a fresh batch of the thesis' cart-pole (100 x 1000 steps, d = 4) is 4 MB of new memory,
/// whose first-touch page faults cost more than the rollouts on some machines (measured on the
/// project's VM: 0.41 of plain RunEpisode's rate fresh, against 0.97-0.99 reused).
void CollectEpisodes(const EpisodeModel& model, const double* theta, int episodes, Rng& rng,
                     std::vector<GradientEpisode>& batch);

/// The GradientEpisode of a recorded trajectory (a device's, or SimulateEpisode's) under the
/// policy that acted with parameters `theta`, discount `gamma`: gamma^(t-1) r_t per step and the
/// running sum of grad log h(a_t | s_t) over the steps that acted (t < failed_at, or all when
/// failed_at == 0; Trajectory records no action on the failure step and after it, so a step
/// that failed on its reward adds no score here, unlike CollectEpisodes). Without a failure it
/// equals CollectEpisodes' episode for the same draws, bit for bit. `trajectory` must have
/// at least one step and the policy's dimensions; throws std::invalid_argument otherwise.
void EpisodeFromTrajectory(const Trajectory& trajectory, const Policy& policy,
                           const double* theta, double gamma, GradientEpisode& episode);

/// `episodes` episodes from `source` into `batch`. A simulated source runs CollectEpisodes on
/// its model (same seed, same numbers, no per-episode virtual call); any other source runs each
/// episode with a recording and converts it with EpisodeFromTrajectory. Aborted episodes carry
/// no return and are left out: `batch` holds the completed and failed ones, in order, and the
/// number aborted is returned (0 for a simulator). Throws as CollectEpisodes does.
int CollectEpisodes(EpisodeSource& source, const double* theta, int episodes, Rng& rng,
                    std::vector<GradientEpisode>& batch);

}  // namespace bps
