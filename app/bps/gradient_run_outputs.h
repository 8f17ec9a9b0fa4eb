#pragma once
/// The files `bps run` leaves in its output directory for a policy-gradient experiment
/// (algorithm.type reinforce, gpomdp or enac):
///   learning.csv     iteration,theta_1..theta_d,average_return,step_size; one row per
///                    iteration k = 1..K: the theta at which batch k was collected, the mean
///                    return R of its episodes, and the step size alpha of the update that
///                    followed (doubles at %.17g). The theta after the last update is
///                    summary.json's final_theta.
///   summary.json     final_theta, final_average_return (the last batch's mean return),
///                    best_average_return, iterations, episodes, seconds, method, baseline,
///                    step_rule, parameter_names, skipped_updates, experiment, seed, complete
///   experiment.json  the experiment actually run (overrides applied), ExperimentToJson
/// Written to temporary names and renamed together only when all are complete; summary.json
/// last, so its presence marks a complete run (as for PMMH, run_outputs.h).

#include <string>
#include <vector>

#include "atomic_output_file.h"
#include "experiment/experiment.h"
#include "gradients/policy_gradient.h"

namespace bps::cli {

struct GradientRunRecord {
  const Experiment* experiment = nullptr;  ///< as run
  std::string source;                      ///< the file or "preset NAME"
  std::vector<std::string> parameter_names;
  const PolicyGradient* learner = nullptr;  ///< finished
  double seconds = 0.0;                     ///< wall time of the run
};

/// The summary.json document (pretty-printed JSON text).
std::string GradientSummaryJson(const GradientRunRecord& record);

class GradientRunOutputs {
 public:
  /// Opens the three temporary files in `directory` (which must exist) before the run.
  /// Throws std::runtime_error.
  explicit GradientRunOutputs(const std::string& directory);

  /// Writes and commits the three files; throws std::runtime_error on an I/O failure. If never
  /// called, the destructor deletes the temporary files.
  void Write(const GradientRunRecord& record);

 private:
  AtomicOutputFile learning_;
  AtomicOutputFile experiment_;
  AtomicOutputFile summary_;
};

}  // namespace bps::cli
