#include "gradients/episode_batch.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace bps {

namespace {

void CheckModel(const EpisodeModel& model, int episodes) {
  if (model.plant == nullptr || model.policy == nullptr || model.reward == nullptr) {
    throw std::invalid_argument("CollectEpisodes: the model needs a plant, a policy and a reward");
  }
  if (model.horizon < 1) {
    throw std::invalid_argument("CollectEpisodes: horizon must be >= 1, got " +
                                std::to_string(model.horizon));
  }
  if (episodes < 0) {
    throw std::invalid_argument("CollectEpisodes: episodes must be >= 0, got " +
                                std::to_string(episodes));
  }
  if (!(model.policy->noise_sd() > 0.0)) {
    throw std::invalid_argument("CollectEpisodes: the policy's noise_sd must be > 0 (grad log h)");
  }
}

}  // namespace

void CollectEpisodes(const EpisodeModel& model, const double* theta, int episodes, Rng& rng,
                     std::vector<GradientEpisode>& batch) {
  CheckModel(model, episodes);
  // The models and scalars in locals, as in RunEpisode: nothing is reloaded through `model`
  // after a virtual call. The draws are RunEpisode's, in its order.
  const Plant& plant = *model.plant;
  const Policy& policy = *model.policy;
  const Reward& reward = *model.reward;
  const int ds = plant.state_dim();
  const int d = policy.parameter_dim();
  const int horizon = model.horizon;
  const double gamma = model.gamma;
  const bool check_region = reward.has_region();
  const double failure_reward = reward.failure_reward();
  const bool ends_on_failure = reward.ends_on_failure();
  const std::size_t rows = static_cast<std::size_t>(horizon);
  const std::size_t width = static_cast<std::size_t>(d);

  std::vector<double> buffer(2 * ds + plant.action_dim());
  batch.resize(static_cast<std::size_t>(episodes));
  for (GradientEpisode& episode : batch) {
    // Sized for the full horizon (a no-op when reused at full length), trimmed at the end
    // (shrinking keeps the capacity): no allocation inside the step loop. The row pointer
    // walks the row-major buffer; every entry up to the trimmed length is written below.
    episode.discounted_rewards.resize(rows);
    episode.cumulative_grad_log.resize(rows * width);
    episode.discounted_return = 0.0;
    episode.failed_at = 0;
    double* rewards = episode.discounted_rewards.data();
    double* row = episode.cumulative_grad_log.data();
    const double* previous = nullptr;  // the last written row, the running sum of grad log h

    double* s = buffer.data();
    double* s_next = s + ds;
    double* a = s_next + ds;
    plant.SampleInitialState(s, rng);
    double discount = 1.0;  // gamma^(t-1)
    bool in_domain = !plant.IsFailure(s);  // thereafter from Step's return value
    int steps = horizon;
    for (int t = 1; t <= horizon; ++t) {
      bool failed = !in_domain || (check_region && reward.IsOutsideRegion(s));
      // Row t-1 starts as the running sum so far (zero at t = 1).
      if (previous == nullptr) {
        std::fill(row, row + d, 0.0);
      } else {
        std::copy(previous, previous + d, row);
      }
      double r = failure_reward;
      if (!failed) {
        policy.SampleAction(theta, s, a, rng);
        // The action was drawn: its score belongs to this step even if the step then fails on
        // its reward, because that step's (clamped) reward depends on a_t.
        policy.AccumulateGradLogDensity(theta, s, a, row);
        r = reward.Evaluate(s, a);
        failed = !(r >= failure_reward);  // as in RunEpisode: NaN or worse than failing
      }
      if (failed) {
        episode.failed_at = t;
        rewards[t - 1] = discount * failure_reward;
        if (ends_on_failure) {
          episode.discounted_return += discount * failure_reward;
          steps = t;
        } else {
          // The absorbing failure state: every remaining step earns the failure reward and
          // draws no action, so its row repeats the running sum. The return is accumulated
          // with RunEpisode's formula so that the two agree bit for bit.
          episode.discounted_return += failure_reward * DiscountSum(gamma, t, horizon);
          for (int u = t + 1; u <= horizon; ++u) {
            discount *= gamma;
            rewards[u - 1] = discount * failure_reward;
            std::copy(row, row + d, row + static_cast<std::ptrdiff_t>(u - t) * d);
          }
        }
        break;
      }
      rewards[t - 1] = discount * r;
      episode.discounted_return += discount * r;
      discount *= gamma;
      previous = row;
      row += d;
      if (t < horizon) {
        in_domain = plant.Step(s, a, s_next, rng);
        std::swap(s, s_next);
      }
    }
    episode.discounted_rewards.resize(static_cast<std::size_t>(steps));
    episode.cumulative_grad_log.resize(static_cast<std::size_t>(steps) * width);
  }
}

void EpisodeFromTrajectory(const Trajectory& trajectory, const Policy& policy,
                           const double* theta, double gamma, GradientEpisode& episode) {
  const int steps = trajectory.steps();
  const int ds = trajectory.state_dim;
  const int da = trajectory.action_dim;
  if (steps < 1 || ds != policy.state_dim() || da != policy.action_dim() ||
      trajectory.states.size() != static_cast<std::size_t>(steps) * ds ||
      trajectory.actions.size() != static_cast<std::size_t>(steps) * da) {
    throw std::invalid_argument(
        "EpisodeFromTrajectory: the trajectory needs >= 1 step and the policy's dimensions");
  }
  const int d = policy.parameter_dim();
  const std::size_t width = static_cast<std::size_t>(d);
  episode.discounted_rewards.resize(static_cast<std::size_t>(steps));
  episode.cumulative_grad_log.assign(static_cast<std::size_t>(steps) * width, 0.0);
  episode.discounted_return = trajectory.discounted_return;
  episode.failed_at = trajectory.failed_at;
  const int acted = trajectory.failed_at > 0 ? trajectory.failed_at - 1 : steps;
  double discount = 1.0;  // gamma^(t-1), the running product as in CollectEpisodes
  for (int t = 1; t <= steps; ++t) {
    episode.discounted_rewards[t - 1] = discount * trajectory.rewards[t - 1];
    discount *= gamma;
    double* row = episode.cumulative_grad_log.data() + (t - 1) * width;
    if (t > 1) std::copy(row - d, row, row);
    if (t <= acted) {
      policy.AccumulateGradLogDensity(theta, trajectory.states.data() + (t - 1) * ds,
                                      trajectory.actions.data() + (t - 1) * da, row);
    }
  }
}

int CollectEpisodes(EpisodeSource& source, const double* theta, int episodes, Rng& rng,
                    std::vector<GradientEpisode>& batch) {
  if (const EpisodeModel* model = source.simulated_model()) {
    CollectEpisodes(*model, theta, episodes, rng, batch);
    return 0;
  }
  if (episodes < 0) {
    throw std::invalid_argument("CollectEpisodes: episodes must be >= 0, got " +
                                std::to_string(episodes));
  }
  const Policy& policy = source.policy();
  if (!(policy.noise_sd() > 0.0)) {
    throw std::invalid_argument("CollectEpisodes: the policy's noise_sd must be > 0 (grad log h)");
  }
  batch.resize(static_cast<std::size_t>(episodes));
  Trajectory recording;
  int kept = 0;
  int aborted = 0;
  for (int e = 0; e < episodes; ++e) {
    const EpisodeOutcome outcome = source.Run(theta, rng, &recording);
    if (outcome.aborted()) {
      ++aborted;
      continue;
    }
    EpisodeFromTrajectory(recording, policy, theta, source.gamma(), batch[kept]);
    // The outcome is the source's word on the return and the failure step.
    batch[kept].discounted_return = outcome.discounted_return;
    batch[kept].failed_at = outcome.failed_at;
    ++kept;
  }
  batch.resize(static_cast<std::size_t>(kept));
  return aborted;
}

std::vector<GradientEpisode> CollectEpisodes(const EpisodeModel& model, const double* theta,
                                             int episodes, Rng& rng) {
  std::vector<GradientEpisode> batch;
  CollectEpisodes(model, theta, episodes, rng, batch);
  return batch;
}

}  // namespace bps
