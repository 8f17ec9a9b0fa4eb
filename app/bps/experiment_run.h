#pragma once
/// One experiment run into an output directory, whichever its algorithm: what `bps run` does,
/// shared with `bps compare` so that a comparison's runs are exactly `bps run`'s. It drives the
/// experiment's ExperimentRunner, as the workbench does, and writes what the runner names
/// (run_outputs.h): samples.csv or learning.csv, summary.json, experiment.json. The files
/// appear only when the run completed.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "experiment/experiment.h"
#include "run_outputs.h"

namespace bps {
class ExperimentRunner;
}  // namespace bps

namespace bps::cli {

/// Called with the run's runner before its Initialize(): an MPI run gives an SmcRunner its
/// particle mover here (run_command.cpp). May be empty.
using RunnerPreparation = std::function<void(ExperimentRunner&)>;

/// What the run reports after every step, for a progress line.
struct RunProgress {
  int iterations_done = 0;
  int iterations_total = 0;
  double acceptance = -1.0;  ///< MCMC: accepted / iterations; -1 for an algorithm without
  /// The runner's short figure ("average return -751.7", "mean |e| 0.24 mm"); "" when the
  /// acceptance says enough.
  std::string detail;
};
using RunObserver = std::function<void(const RunProgress&)>;

struct RunResult {
  bool complete = false;      ///< false: interrupted (SIGINT) and nothing written
  std::string algorithm;      ///< experiment.algorithm.type(): pmmh, reinforce, ...
  int iterations_done = 0;
  int iterations_total = 0;
  double seconds = 0.0;       ///< wall time of the run loop
  std::vector<std::string> parameter_names;
  /// The run's answer: MCMC the posterior mean over the last quarter of the samples (the
  /// thesis' point estimate), an optimiser the theta after the last update.
  Eigen::VectorXd point_estimate;
  /// The learning curve, one value per iteration from `curve_first_iteration` (PMMH 0, its
  /// initial state; the others 1): the runner's objective.
  std::string curve_quantity;  ///< the objective's name, "log_J_hat", "average_return", ...
  std::vector<double> curve;
  int curve_first_iteration = 0;
  /// Rollouts (episodes) per iteration: PMMH the particle count, gradient the batch size.
  int rollouts_per_iteration = 1;
  std::string report;         ///< the lines `bps run` prints on stdout (ends with '\n')
};

/// Rollouts the whole run will simulate (for progress across runs).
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
/// empty) is called after every step. `format` kCmdStan also writes the CmdStan files
/// (run_outputs.h; an MCMC experiment only, ExperimentError otherwise). `prepare` (may be
/// empty) is called with the runner before its Initialize().
RunResult RunExperiment(const Experiment& experiment, const std::string& source,
                        const std::string& directory, const RunObserver& observer,
                        RunFormat format = RunFormat::kCsv,
                        const RunnerPreparation& prepare = {});

}  // namespace bps::cli
