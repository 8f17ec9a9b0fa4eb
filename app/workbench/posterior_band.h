#pragma once
/// The posterior-predictive band of the time response (issue 12, point 4): noise-free test runs
/// (SimulateTestRun, the same start and seed as the point estimate's) of M posterior draws
/// after burn-in, and per step and signal their median and 90% band, so that a user sees how
/// sure the learned behaviour is, not only the behaviour of one theta.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "experiment/experiment.h"
#include "rollout/episode.h"
#include "run_buffer.h"
#include "test_run_simulation.h"

namespace bps::workbench {

/// Draws in a band unless the caller picks another count.
inline constexpr int kBandDraws = 50;
/// The band's quantiles: 5% and 95% (a 90% band).
inline constexpr double kBandLower = 0.05;
inline constexpr double kBandUpper = 0.95;

struct TrajectoryBand {
  int steps = 0;
  int signal_count = 0;  ///< state_dim + action_dim + 1 (the reward), TimeResponsePlot's order
  double dt = 0.0;
  int draws = 0;     ///< trajectories it is of
  /// steps x signals, row-major: quantiles over the trajectories still running at the step
  /// (a run that failed early ends there; NaN where none runs).
  std::vector<double> median;
  std::vector<double> low;
  std::vector<double> high;
};

/// The q-quantile of `values` (sorted here) by linear interpolation between order statistics
/// (Hyndman and Fan's type 7, numpy's and R's default); NaN for no values.
double Quantile(std::vector<double> values, double q);

/// The band of `runs`, which must share state_dim, action_dim and dt (else invalid_argument);
/// the band is as long as the longest run.
TrajectoryBand BandOfTrajectories(const std::vector<Trajectory>& runs,
                                  double lower = kBandLower, double upper = kBandUpper);

/// `count` thetas spread evenly over the post-burn-in rows of all chains (rows with iteration
/// >= BurnInIteration(rows, burn_in_percent)), the j-th at position floor((j + 1/2) n / count)
/// in row order; all of them when there are no more than count. Deterministic.
std::vector<Eigen::VectorXd> PosteriorDraws(const RunRows& rows, int burn_in_percent,
                                            int count = kBandDraws);

/// The band of the test runs of `thetas` (SimulateTestRun with `seed`). O(M episodes).
TrajectoryBand ComputePosteriorBand(const ExperimentModel& model,
                                    const std::vector<Eigen::VectorXd>& thetas,
                                    std::uint64_t seed = kTestRunSeed);

}  // namespace bps::workbench
