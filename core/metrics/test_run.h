#pragma once
/// The test run that scores a learned policy (thesis 5.2, 5.3; SPEC.md 5): one noise-free
/// episode of the point estimate from a fixed initial state, and its integral absolute errors.
/// `bps compare` and the workbench's comparison view report the same figures from here.
///
/// IAE = sum_t |x_t| dt per named signal (s times the signal's unit), the thesis' eq. (5.14) with
/// the reference at zero. The thesis' IAE magnitudes (hundreds for 10 s cart-pole runs at
/// dt = 0.01) suggest it summed |x_t| over steps without dt, so that sum is kept too.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "experiment/experiment.h"
#include "rollout/episode.h"

namespace bps {

struct SignalIae {
  std::string name;
  double iae = 0.0;       ///< sum_t |x_t| dt
  double step_sum = 0.0;  ///< sum_t |x_t|, without dt
};

/// One entry per state, then per action, in the trajectory's order.
std::vector<SignalIae> ComputeIae(const Trajectory& trajectory,
                                  const std::vector<std::string>& state_names,
                                  const std::vector<std::string>& action_names);

/// The sum of the named entries (e.g. "phi", "p", "a": the thesis' combined cart-pole figure of
/// table 5.3), named "phi+p+a"; names not found are skipped.
SignalIae CombinedIae(const std::vector<SignalIae>& all, const std::vector<std::string>& names);

/// Largest |x_t| of state component `index` over the trajectory; NaN if the state diverged.
double MaxAbsState(const Trajectory& trajectory, int index);

/// s_1 of the test run, as the plant says (Plant::TestRunInitialState: the cart-pole at
/// phi = 10 deg, others one draw from eta with a fixed seed, the pantograph at home).
std::vector<double> TestRunInitialState(const ExperimentModel& model);

/// The signals a comparison reports, as the plant's task says (PlantTask::reported_signals:
/// phi, p, a for the cart-pole, table 5.3; e_x, e_y for the pantograph, table 5.5); every
/// state and action when it names none.
std::vector<std::string> ReportedSignals(const ExperimentModel& model);

/// The task's success test of a test run: the whole horizon without a failure, every state
/// within task.success_bounds (the cart-pole: |phi| <= 12 deg).
bool TestRunSucceeded(const PlantTask& task, const Trajectory& trajectory, int horizon);

struct TestRunScore {
  Trajectory trajectory;
  std::vector<SignalIae> figures;  ///< the reported signals, then their total (last)
  bool balanced = false;   ///< TestRunSucceeded (cart-pole: |phi| <= 12 deg throughout)
  bool diverged = false;   ///< a non-finite figure: the state or action blew up
  /// The episode source gave no run (a device's run was aborted): no trajectory, no figures.
  bool aborted = false;
};

/// Runs the test episode of `theta` from TestRunInitialState(model) and scores it.
TestRunScore ScoreTestRun(const ExperimentModel& model, const Eigen::VectorXd& theta);
/// The same from the state `initial_state`; std::invalid_argument unless it has state_dim and
/// theta parameter_dim entries.
TestRunScore ScoreTestRun(const ExperimentModel& model, const Eigen::VectorXd& theta,
                          const std::vector<double>& initial_state);

}  // namespace bps
