#include "metrics/balance_rate.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "metrics/test_run.h"
#include "rollout/episode.h"
#include "rollout/random.h"

namespace bps {

BalanceRate MeasureBalanceRate(const ExperimentModel& model, const Eigen::VectorXd& theta,
                               int starts, std::uint64_t seed) {
  if (theta.size() != model.policy().parameter_dim()) {
    throw std::invalid_argument("balance rate: expected a theta of " +
                                std::to_string(model.policy().parameter_dim()) +
                                " entries, got " + std::to_string(theta.size()));
  }
  if (starts < 0) throw std::invalid_argument("balance rate: starts must be >= 0");
  BalanceRate result;
  if (!theta.allFinite()) return result;
  // Always the simulated plant, never the model's episode source: a device would run every
  // start on the robot. The starts come from a generator of their own, so the plant's
  // noise (none for the cart-pole) and the starts do not share numbers.
  const EpisodeModel episode = model.episode();
  Rng start_rng(seed);
  Rng plant_rng(seed + 1);
  std::vector<double> initial(model.plant().state_dim());
  SimulateOptions options;
  options.noise_free = true;
  options.initial_state = initial.data();
  for (int run = 0; run < starts; ++run) {
    model.plant().SampleInitialState(initial.data(), start_rng);
    const Trajectory trajectory = SimulateEpisode(episode, theta.data(), plant_rng, options);
    ++result.starts;
    if (TestRunSucceeded(model.plant().task(), trajectory, model.experiment().horizon)) {
      ++result.balanced;
    }
  }
  return result;
}

}  // namespace bps
