#pragma once
/// The files `bps run` leaves in its output directory, whichever the algorithm (the runner
/// names its table and fields; experiment/run/run_writer.h writes them):
///   samples.csv or learning.csv, summary.json, experiment.json
/// All three are written to temporary names first and renamed together only when every one was
/// written completely; summary.json is renamed last, so its presence marks a complete run.

#include <string>

#include "atomic_output_file.h"
#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"

namespace bps::cli {

class RunOutputs {
 public:
  /// Opens the three temporary files in `directory` (which must exist) before the run, so an
  /// unwritable directory is reported before any work is done; `table` is the runner's
  /// table_name(). Throws std::runtime_error.
  RunOutputs(const std::string& directory, const std::string& table);

  /// Writes and commits the three files for the finished `runner`. Throws std::runtime_error
  /// on an I/O failure. If this is never called (an error or Ctrl-C), the destructor deletes
  /// the temporary files.
  void Write(const ExperimentRunner& runner, const Experiment& experiment,
             const std::string& source, double seconds);

 private:
  AtomicOutputFile table_;
  AtomicOutputFile experiment_;
  AtomicOutputFile summary_;
};

}  // namespace bps::cli
