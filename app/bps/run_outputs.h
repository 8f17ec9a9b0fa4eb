#pragma once
/// The files `bps run` leaves in its output directory, whichever the algorithm (the runner
/// names its table and fields; experiment/run/run_writer.h writes them):
///   samples.csv or learning.csv, summary.json, experiment.json
/// the runner's extra tables (ExperimentRunner::extra_tables(): a tempered SMC run's
/// stages.csv and populations.csv) beside them, and with RunFormat::kCmdStan (`--format cmdstan`, MCMC only) also output_1.csv, ... one
/// CmdStan CSV per chain (experiment/run/cmdstan_output.h).
/// All are written to temporary names first and renamed together only when every one was
/// written completely; summary.json is renamed last, so its presence marks a complete run.

#include <memory>
#include <string>
#include <vector>

#include "atomic_output_file.h"
#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"

namespace bps::cli {

/// What `bps run --format` asks for: the table alone, or the table and the CmdStan files.
enum class RunFormat { kCsv, kCmdStan };

class RunOutputs {
 public:
  /// Opens the three temporary files in `directory` (which must exist) before the run, so an
  /// unwritable directory is reported before any work is done; `table` is the runner's
  /// table_name(). The CmdStan files (one per chain, their number known only from the
  /// records) are opened in Write(). Throws std::runtime_error.
  RunOutputs(const std::string& directory, const std::string& table,
             RunFormat format = RunFormat::kCsv);

  /// Writes and commits the three files for the finished `runner`. Throws std::runtime_error
  /// on an I/O failure. If this is never called (an error or Ctrl-C), the destructor deletes
  /// the temporary files.
  void Write(const ExperimentRunner& runner, const Experiment& experiment,
             const std::string& source, double seconds);

  /// The names of the files Write() wrote, in the order `bps run` lists them ("samples.csv",
  /// "output_1.csv", "stages.csv", ..., "summary.json", "experiment.json"); empty before.
  const std::vector<std::string>& written() const { return written_; }

 private:
  std::string directory_;
  RunFormat format_;
  AtomicOutputFile table_;
  AtomicOutputFile experiment_;
  AtomicOutputFile summary_;
  std::vector<std::string> written_;
};

}  // namespace bps::cli
