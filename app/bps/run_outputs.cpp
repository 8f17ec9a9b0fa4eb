#include "run_outputs.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "csv_writer.h"

namespace bps::cli {

namespace {

std::string PathIn(const std::string& directory, const char* name) {
  return (std::filesystem::path(directory) / name).string();
}

// nlohmann writes a non-finite double as null, which is what a reader should see for an
// undefined ESS or mean.
std::vector<double> ToVector(const Eigen::VectorXd& vector) {
  return std::vector<double>(vector.data(), vector.data() + vector.size());
}

nlohmann::json WindowJson(const ChainSummary& window, int rows) {
  return {{"burn_in", window.burn_in},
          {"samples", rows - window.burn_in},
          {"posterior_mean", ToVector(window.posterior_mean)},
          {"posterior_sd", ToVector(window.posterior_sd)},
          {"ess", ToVector(window.ess)}};
}

void WriteSamples(std::FILE* file, const RunRecord& record) {
  CsvWriter csv(file);
  const int d = record.sampler->options().dimension();
  std::vector<std::string> header = {"iteration"};
  for (int k = 1; k <= d; ++k) header.push_back("theta_" + std::to_string(k));
  header.insert(header.end(), {"log_J_hat", "log_prior", "accepted"});
  csv.Header(header);
  for (const ChainSample& sample : record.sampler->samples()) {
    csv.Int(sample.iteration);
    for (int k = 0; k < d; ++k) csv.Double(sample.theta[k]);
    csv.Double(sample.log_j_hat).Double(sample.log_prior).Int(sample.accepted ? 1 : 0);
    csv.EndRow();
  }
}

}  // namespace

std::string SummaryJson(const RunRecord& record) {
  const ChainSummary& summary = record.summary;
  const MetropolisHastings& sampler = *record.sampler;
  const Experiment& experiment = *record.experiment;
  nlohmann::json json = {
      {"complete", true},
      {"experiment", experiment.name},
      {"source", record.source},
      {"seed", experiment.seed},
      {"iterations", summary.iterations},
      {"particles", experiment.algorithm.filter.particles},
      {"kappa", experiment.kappa},
      {"parameter_names", record.parameter_names},
      {"acceptance_rate", summary.acceptance_rate},
      {"accepted", sampler.accepted_count()},
      {"nan_count", sampler.nan_count()},
      {"burn_in", summary.burn_in},
      {"posterior_mean", ToVector(summary.posterior_mean)},
      {"posterior_sd", ToVector(summary.posterior_sd)},
      {"ess", ToVector(summary.ess)},
      {"seconds", summary.seconds},
      {"brief_report", summary.BriefReport()},
  };
  // Other burn-in choices (SPEC.md 6): no burn-in and the last half, besides the thesis' last
  // quarter above. Rows include iteration 0.
  const std::vector<ChainSample>& samples = sampler.samples();
  const int rows = static_cast<int>(samples.size());
  Eigen::MatrixXd draws(rows, sampler.options().dimension());
  for (int i = 0; i < rows; ++i) draws.row(i) = samples[i].theta.transpose();
  json["other_windows"] = nlohmann::json::array();
  for (const int burn_in : {0, rows / 2}) {
    json["other_windows"].push_back(WindowJson(SummarizeDraws(draws, burn_in), rows));
  }
  return json.dump(2) + "\n";
}

RunOutputs::RunOutputs(const std::string& directory)
    : samples_(PathIn(directory, "samples.csv")),
      experiment_(PathIn(directory, "experiment.json")),
      summary_(PathIn(directory, "summary.json")) {}

void RunOutputs::Write(const RunRecord& record) {
  WriteSamples(samples_.file(), record);
  std::string experiment_text = ExperimentToJson(*record.experiment);
  if (experiment_text.empty() || experiment_text.back() != '\n') experiment_text += '\n';
  experiment_.Write(experiment_text);
  summary_.Write(SummaryJson(record));
  // summary.json last: its presence marks a complete run.
  samples_.Commit();
  experiment_.Commit();
  summary_.Commit();
}

}  // namespace bps::cli
