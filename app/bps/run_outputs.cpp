#include "run_outputs.h"

#include <filesystem>

#include "experiment/run/run_writer.h"

namespace bps::cli {

namespace {

std::string PathIn(const std::string& directory, const std::string& name) {
  return (std::filesystem::path(directory) / name).string();
}

}  // namespace

RunOutputs::RunOutputs(const std::string& directory, const std::string& table)
    : table_(PathIn(directory, table)),
      experiment_(PathIn(directory, "experiment.json")),
      summary_(PathIn(directory, "summary.json")) {}

void RunOutputs::Write(const ExperimentRunner& runner, const Experiment& experiment,
                       const std::string& source, double seconds) {
  WriteRunTable(table_.file(), runner);
  std::string experiment_text = ExperimentToJson(experiment);
  if (experiment_text.empty() || experiment_text.back() != '\n') experiment_text += '\n';
  experiment_.Write(experiment_text);
  summary_.Write(RunSummaryJson(runner, experiment, source, seconds));
  // summary.json last: its presence marks a complete run.
  table_.Commit();
  experiment_.Commit();
  summary_.Commit();
}

}  // namespace bps::cli
