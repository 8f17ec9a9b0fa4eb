#pragma once
/// The files `bps run` leaves in its output directory for an adaptive-PD experiment
/// (algorithm.type adaptive_pd, thesis Alg. 9):
///   learning.csv     iteration,kp_x,kp_y,kd_x,kd_y,cost_mm2s,mean_abs_error_mm,
///                    discounted_return,failed_at; one row per run k = 1..K: the gains at the
///                    run's end (they start run k + 1), J = 1/2 sum |e|^2 dt (mm^2 s), the
///                    mean |e| (mm), the run's return under the experiment's reward, and the
///                    failed step (0: none). Doubles at %.17g.
///   summary.json     final_theta, stop_reason, iterations, max_iterations, final_cost_mm2s,
///                    final_mean_abs_error_mm, eta, error_unit, epsilon, delta, gain_floor,
///                    initial_theta, parameter_names, experiment, seed, seconds, complete
///   experiment.json  the experiment actually run (overrides applied), ExperimentToJson
/// Written to temporary names and renamed together when all are complete, summary.json last.

#include <string>
#include <vector>

#include "algorithms/adaptive_pd.h"
#include "atomic_output_file.h"
#include "experiment/experiment.h"

namespace bps::cli {

struct AdaptivePdRunRecord {
  const Experiment* experiment = nullptr;  ///< as run
  std::string source;                      ///< the file or "preset NAME"
  std::vector<std::string> parameter_names;
  const AdaptivePd* algorithm = nullptr;   ///< finished
  double seconds = 0.0;                    ///< wall time of the run
};

/// The summary.json document (pretty-printed JSON text).
std::string AdaptivePdSummaryJson(const AdaptivePdRunRecord& record);

class AdaptivePdRunOutputs {
 public:
  /// Opens the three temporary files in `directory` (which must exist). Throws
  /// std::runtime_error.
  explicit AdaptivePdRunOutputs(const std::string& directory);

  /// Writes and commits the three files; throws std::runtime_error on an I/O failure. If never
  /// called, the destructor deletes the temporary files.
  void Write(const AdaptivePdRunRecord& record);

 private:
  AtomicOutputFile learning_;
  AtomicOutputFile experiment_;
  AtomicOutputFile summary_;
};

}  // namespace bps::cli
