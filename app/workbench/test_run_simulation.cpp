#include "test_run_simulation.h"

#include "metrics/test_run.h"

#include <stdexcept>
#include <vector>

namespace bps::workbench {

Trajectory SimulateTestRun(const ExperimentModel& model, const Eigen::VectorXd& theta,
                           std::uint64_t seed) {
  if (theta.size() != model.policy().parameter_dim()) {
    throw std::invalid_argument("test run: theta has " + std::to_string(theta.size()) +
                                " entries, the policy " +
                                std::to_string(model.policy().parameter_dim()));
  }
  // The plant's test-run start (Plant::TestRunInitialState: the cart-pole at phi = 10 deg,
  // others one draw from eta with a fixed seed), so the time response shown is the one
  // `bps compare` scores.
  const std::vector<double> initial_state = TestRunInitialState(model);
  Rng rng(seed);
  SimulateOptions options;
  options.noise_free = true;
  options.initial_state = initial_state.data();
  return SimulateEpisode(model.episode(), theta.data(), rng, options);
}

}  // namespace bps::workbench
