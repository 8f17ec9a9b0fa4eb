#include "run_outputs.h"

#include <filesystem>

#include "experiment/run/cmdstan_output.h"
#include "experiment/run/run_writer.h"
#include "io/cmdstan_csv.h"

namespace bps::cli {

namespace {

std::string PathIn(const std::string& directory, const std::string& name) {
  return (std::filesystem::path(directory) / name).string();
}

}  // namespace

RunOutputs::RunOutputs(const std::string& directory, const std::string& table, RunFormat format)
    : directory_(directory),
      format_(format),
      table_(PathIn(directory, table)),
      experiment_(PathIn(directory, "experiment.json")),
      summary_(PathIn(directory, "summary.json")) {}

void RunOutputs::Write(const ExperimentRunner& runner, const Experiment& experiment,
                       const std::string& source, double seconds) {
  WriteRunTable(table_.file(), runner);
  std::vector<std::unique_ptr<AtomicOutputFile>> cmdstan;
  if (format_ == RunFormat::kCmdStan) {
    const CmdStanConfig config = PmmhCmdStanConfig(experiment, seconds);
    for (const CmdStanChain& chain : PmmhCmdStanChains(runner)) {
      cmdstan.push_back(
          std::make_unique<AtomicOutputFile>(PathIn(directory_, CmdStanFileName(chain.id))));
      WriteCmdStanCsv(cmdstan.back()->file(), config, chain);
    }
  }
  std::string experiment_text = ExperimentToJson(experiment);
  if (experiment_text.empty() || experiment_text.back() != '\n') experiment_text += '\n';
  experiment_.Write(experiment_text);
  summary_.Write(RunSummaryJson(runner, experiment, source, seconds));
  // summary.json last: its presence marks a complete run.
  table_.Commit();
  for (const std::unique_ptr<AtomicOutputFile>& file : cmdstan) file->Commit();
  experiment_.Commit();
  summary_.Commit();
}

}  // namespace bps::cli
