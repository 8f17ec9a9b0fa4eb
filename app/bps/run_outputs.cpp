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
  std::vector<std::string> names = {std::filesystem::path(table_.path()).filename().string()};
  WriteRunTable(table_.file(), runner);
  std::vector<std::unique_ptr<AtomicOutputFile>> others;  // CmdStan files, then extra tables
  if (format_ == RunFormat::kCmdStan) {
    const CmdStanConfig config = PmmhCmdStanConfig(experiment, seconds);
    for (const CmdStanChain& chain : PmmhCmdStanChains(runner)) {
      names.push_back(CmdStanFileName(chain.id));
      others.push_back(std::make_unique<AtomicOutputFile>(PathIn(directory_, names.back())));
      WriteCmdStanCsv(others.back()->file(), config, chain);
    }
  }
  for (const RunTable& table : runner.extra_tables()) {
    names.push_back(table.name);
    others.push_back(std::make_unique<AtomicOutputFile>(PathIn(directory_, table.name)));
    others.back()->Write(table.csv);
  }
  std::string experiment_text = ExperimentToJson(experiment);
  if (experiment_text.empty() || experiment_text.back() != '\n') experiment_text += '\n';
  experiment_.Write(experiment_text);
  summary_.Write(RunSummaryJson(runner, experiment, source, seconds));
  // summary.json last: its presence marks a complete run.
  table_.Commit();
  for (const std::unique_ptr<AtomicOutputFile>& file : others) file->Commit();
  experiment_.Commit();
  summary_.Commit();
  names.push_back("summary.json");
  names.push_back("experiment.json");
  written_ = std::move(names);
}

}  // namespace bps::cli
