#include "link/host/telemetry_return.h"

#include <algorithm>
#include <array>

#include "plants/pantograph/pantograph.h"
#include "rollout/reward.h"

namespace bps::link {

namespace {

using State = std::array<double, PantographPlant::kStateDim>;

State StateAt(const PantographPlant& plant, int t, const EpisodeTick& tick) {
  State s{};
  plant.MakeState(tick.q1, tick.q2, tick.q1_dot, tick.q2_dot, (t - 1) * plant.dt(), s.data());
  return s;
}

// As RunEpisode: the state's failure, or a reward worse than failing (NaN included).
bool FailsAt(const PantographPlant& plant, const Reward& reward, const State& s,
             const double* a, double* r) {
  if (plant.IsFailure(s.data()) || (reward.has_region() && reward.IsOutsideRegion(s.data()))) {
    return true;
  }
  *r = reward.Evaluate(s.data(), a);
  return !(*r >= reward.failure_reward());
}

}  // namespace

EpisodeTick ToTick(const TelemetrySample& sample) {
  return {sample.q1, sample.q2, sample.q1_dot, sample.q2_dot, sample.a_x, sample.a_y};
}

bool IsFailureTick(const PantographPlant& plant, const Reward& reward, int t,
                   const EpisodeTick& tick) {
  const State s = StateAt(plant, t, tick);
  const double a[2] = {tick.a_x, tick.a_y};
  double r = 0.0;
  return FailsAt(plant, reward, s, a, &r);
}

TelemetryReturn ReturnFromTelemetry(const PantographPlant& plant, const Reward& reward,
                                    double gamma, int horizon,
                                    const std::vector<EpisodeTick>& ticks,
                                    Trajectory* recording) {
  if (recording != nullptr) {
    *recording = Trajectory{};
    recording->state_dim = PantographPlant::kStateDim;
    recording->action_dim = PantographPlant::kActionDim;
    recording->dt = plant.dt();
  }
  const auto record = [recording](const State& s, double a_x, double a_y, double r) {
    if (recording == nullptr) return;
    recording->states.insert(recording->states.end(), s.begin(), s.end());
    recording->actions.push_back(a_x);
    recording->actions.push_back(a_y);
    recording->rewards.push_back(r);
  };
  TelemetryReturn result;
  const int count = std::min<int>(horizon, static_cast<int>(ticks.size()));
  const double failure_reward = reward.failure_reward();
  double discount = 1.0;  // gamma^(t-1)
  for (int t = 1; t <= count; ++t) {
    const EpisodeTick& tick = ticks[t - 1];
    const State s = StateAt(plant, t, tick);
    const double a[2] = {tick.a_x, tick.a_y};
    double r = 0.0;
    if (FailsAt(plant, reward, s, a, &r)) {
      // rollout/episode.cpp's FailureReturn: one step if the episode ends here, otherwise the
      // failure reward for every remaining step.
      result.episode.discounted_return += reward.ends_on_failure()
                                              ? discount * failure_reward
                                              : failure_reward * DiscountSum(gamma, t, horizon);
      result.episode.failed_at = t;
      result.complete = true;
      record(s, 0.0, 0.0, failure_reward);
      if (!reward.ends_on_failure()) {
        for (int k = t + 1; k <= horizon; ++k) record(s, 0.0, 0.0, failure_reward);
      }
      if (recording != nullptr) {
        recording->discounted_return = result.episode.discounted_return;
        recording->failed_at = t;
      }
      return result;
    }
    result.episode.discounted_return += discount * r;
    discount *= gamma;
    record(s, tick.a_x, tick.a_y, r);
  }
  result.complete = count == horizon;
  if (recording != nullptr) recording->discounted_return = result.episode.discounted_return;
  return result;
}

}  // namespace bps::link
