#pragma once
/// The files of one run of `bps compare` (PRESET/run_k/), exactly those `bps run` writes for
/// the same experiment (experiment_run.h): samples.csv or learning.csv, summary.json and
/// experiment.json, here from the finished ExperimentRunner that core/compare drove.

#include <memory>
#include <string>

#include "experiment/experiment.h"
#include "experiment/experiment_runner.h"

namespace bps::cli {

class CompareRunFiles {
 public:
  /// Opens the algorithm's temporary files in `directory` (which must exist) before the run,
  /// so that an unwritable directory is reported before any work. Throws std::runtime_error.
  CompareRunFiles(const std::string& directory, const Experiment& experiment);
  ~CompareRunFiles();
  CompareRunFiles(const CompareRunFiles&) = delete;
  CompareRunFiles& operator=(const CompareRunFiles&) = delete;

  /// Writes and commits the files of the finished run of `runner` (whose experiment is
  /// `experiment`, seed applied); `source` goes into summary.json, `seconds` is the run's wall
  /// time. If never called (Ctrl-C), the destructor removes the temporary files.
  void Write(const ExperimentRunner& runner, const Experiment& experiment,
             const std::string& source, double seconds);

 private:
  struct Outputs;
  std::unique_ptr<Outputs> outputs_;
};

}  // namespace bps::cli
