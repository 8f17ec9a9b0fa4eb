#pragma once
/// The files `bps run` leaves in its output directory:
///   samples.csv      iteration,theta_1..theta_d,log_J_hat,log_prior,accepted (one row per
///                    iteration, 0 being the initial state; doubles at %.17g; accepted 0/1)
///   summary.json     acceptance_rate, posterior_mean, posterior_sd, ess (arrays over the
///                    parameters, last-quarter window), seconds, iterations, burn_in,
///                    parameter_names, experiment, seed, nan_count, other windows, complete
///   experiment.json  the experiment actually run (overrides applied), ExperimentToJson
/// All three are written to temporary names first and renamed together only when every one was
/// written completely; summary.json is renamed last, so its presence marks a complete run.

#include <string>
#include <vector>

#include "atomic_output_file.h"
#include "experiment/experiment.h"
#include "samplers/metropolis_hastings.h"

namespace bps::cli {

struct RunRecord {
  const Experiment* experiment = nullptr;  ///< as run
  std::string source;                      ///< the file or "preset NAME"
  std::vector<std::string> parameter_names;
  const MetropolisHastings* sampler = nullptr;  ///< finished
  ChainSummary summary;                    ///< sampler->Summarize(seconds)
};

/// The summary.json document (pretty-printed JSON text).
std::string SummaryJson(const RunRecord& record);

class RunOutputs {
 public:
  /// Opens the three temporary files in `directory` (which must exist) before the run, so an
  /// unwritable directory is reported before any work is done. Throws std::runtime_error.
  explicit RunOutputs(const std::string& directory);

  /// Writes and commits the three files. Throws std::runtime_error on an I/O failure. If this
  /// is never called (an error or Ctrl-C), the destructor deletes the temporary files.
  void Write(const RunRecord& record);

 private:
  AtomicOutputFile samples_;
  AtomicOutputFile experiment_;
  AtomicOutputFile summary_;
};

}  // namespace bps::cli
