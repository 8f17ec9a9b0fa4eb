#pragma once
/// The workbench's "test run" (thesis 5.2: the learnt policy run without exploration noise):
/// one episode of the experiment's plant under the policy mean at `theta`, from a fixed initial
/// state, so that test runs of different iterations, runs and seeds are comparable.

#include <cstdint>

#include <Eigen/Core>

#include "experiment/experiment.h"
#include "rollout/episode.h"

namespace bps::workbench {

/// The seed of the test run's generator unless the caller picks another.
inline constexpr std::uint64_t kTestRunSeed = 20240521;

/// Starts at bps::TestRunInitialState(model) (metrics/test_run.h: the state `bps compare`
/// scores from); a generator seeded with `seed` draws any process noise of the plant, so the
/// same (model, theta, seed) always gives the same trajectory.
/// Actions are the policy mean (SimulateOptions::noise_free). theta: parameter_dim entries.
Trajectory SimulateTestRun(const ExperimentModel& model, const Eigen::VectorXd& theta,
                           std::uint64_t seed = kTestRunSeed);

}  // namespace bps::workbench
