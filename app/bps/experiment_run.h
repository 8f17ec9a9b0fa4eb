#pragma once
/// One experiment run into an output directory, whichever its algorithm: what `bps run` does,
/// shared with `bps compare` so that a comparison's runs are exactly `bps run`'s.
///
/// PMMH (algorithm.type "pmmh"): samples.csv, summary.json, experiment.json (run_outputs.h).
/// Policy gradient ("reinforce", "gpomdp", "enac"): learning.csv, summary.json,
/// experiment.json (gradient_run_outputs.h). Adaptive PD ("adaptive_pd"): the same three
/// (adaptive_pd_run_outputs.h). The files appear only when the run completed.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "experiment/experiment.h"

namespace bps::cli {

/// What the run reports after every step, for a progress line.
struct RunProgress {
  int iterations_done = 0;
  int iterations_total = 0;
  double acceptance = -1.0;      ///< PMMH: accepted / iterations; -1 for a gradient run
  double average_return = 0.0;   ///< gradient: the last batch's mean return; 0 for PMMH
  double mean_abs_error_mm = 0.0;  ///< adaptive_pd: the last run's mean |e| (mm)
  bool is_gradient = false;
  bool is_adaptive_pd = false;
};
using RunObserver = std::function<void(const RunProgress&)>;

struct RunResult {
  bool complete = false;      ///< false: interrupted (SIGINT) and nothing written
  std::string algorithm;      ///< experiment.algorithm.type: pmmh, reinforce, gpomdp, enac
  int iterations_done = 0;
  int iterations_total = 0;
  double seconds = 0.0;       ///< wall time of the run loop
  std::vector<std::string> parameter_names;
  /// The run's answer: PMMH the posterior mean over the last quarter of the samples (the
  /// thesis' point estimate), gradient the theta after the last update.
  Eigen::VectorXd point_estimate;
  /// The learning curve, one value per iteration: PMMH log_J_hat of the chain's state at
  /// iterations 0..K (0 the initial state), gradient the batch's average return at
  /// iterations 1..K, adaptive PD the run's mean |e| in mm at iterations 1..K.
  /// `curve_first_iteration` is 0 or 1 accordingly.
  std::string curve_quantity;  ///< "log_J_hat", "average_return" or "mean_abs_error_mm"
  std::vector<double> curve;
  int curve_first_iteration = 0;
  /// Rollouts (episodes) per iteration: PMMH the particle count, gradient the batch size.
  int rollouts_per_iteration = 1;
  std::string report;         ///< the lines `bps run` prints on stdout (ends with '\n')
};

/// Rollouts the whole run will simulate (for progress across runs): PMMH (K + 1) N, gradient
/// K x episodes, adaptive PD at most K (it may stop earlier).
long long PlannedRollouts(const Experiment& experiment);
/// Iterations the run will take (adaptive PD: at most).
int PlannedIterations(const Experiment& experiment);
/// Rollouts of one iteration: PMMH N, gradient episodes, adaptive PD 1.
int RolloutsPerIteration(const Experiment& experiment);

/// Applies `--iterations` to whichever algorithm the experiment has.
void SetIterations(Experiment& experiment, int iterations);

/// Runs `experiment` (validated here: ExperimentError for a bad one) and writes its files
/// into `directory`, which must exist; `source` ("preset NAME" or the file) goes into
/// summary.json. Checks InterruptRequested() between steps (the caller installs the handler):
/// if set, stops and returns complete = false having written nothing. `observer` (may be
/// empty) is called after every step.
RunResult RunExperiment(const Experiment& experiment, const std::string& source,
                        const std::string& directory, const RunObserver& observer);

}  // namespace bps::cli
