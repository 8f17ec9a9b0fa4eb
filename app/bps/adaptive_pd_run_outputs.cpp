#include "adaptive_pd_run_outputs.h"

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "csv_writer.h"

namespace bps::cli {

namespace {

std::string PathIn(const std::string& directory, const char* name) {
  return (std::filesystem::path(directory) / name).string();
}

std::vector<double> ToVector(const Eigen::VectorXd& vector) {
  return std::vector<double>(vector.data(), vector.data() + vector.size());
}

void WriteLearning(std::FILE* file, const AdaptivePdRunRecord& record) {
  CsvWriter csv(file);
  std::vector<std::string> header = {"iteration"};
  header.insert(header.end(), record.parameter_names.begin(), record.parameter_names.end());
  header.insert(header.end(),
                {"cost_mm2s", "mean_abs_error_mm", "discounted_return", "failed_at"});
  csv.Header(header);
  for (const AdaptivePdIterate& iterate : record.algorithm->history()) {
    csv.Int(iterate.iteration);
    for (Eigen::Index k = 0; k < iterate.theta.size(); ++k) csv.Double(iterate.theta[k]);
    csv.Double(iterate.cost).Double(iterate.mean_abs_error).Double(iterate.discounted_return);
    csv.Int(iterate.failed_at);
    csv.EndRow();
  }
}

}  // namespace

std::string AdaptivePdSummaryJson(const AdaptivePdRunRecord& record) {
  const AdaptivePd& algorithm = *record.algorithm;
  const AdaptivePdOptions& options = algorithm.options();
  const Experiment& experiment = *record.experiment;
  const AdaptivePdIterate& last = algorithm.history().back();
  const nlohmann::json json = {
      {"complete", true},
      {"experiment", experiment.name},
      {"source", record.source},
      {"seed", experiment.seed},
      {"method", "adaptive_pd"},
      {"stop_reason", AdaptivePdStopName(algorithm.stop_reason())},
      {"iterations", algorithm.iterations_done()},
      {"max_iterations", options.max_iterations},
      {"eta", options.eta},
      {"error_unit", options.error_unit},
      {"epsilon", options.epsilon},
      {"delta", options.delta},
      {"gain_floor", options.gain_floor},
      {"parameter_names", record.parameter_names},
      {"initial_theta", ToVector(options.initial_theta)},
      {"final_theta", ToVector(algorithm.theta())},
      {"final_cost_mm2s", last.cost},
      {"final_mean_abs_error_mm", last.mean_abs_error},
      {"final_discounted_return", last.discounted_return},
      {"seconds", record.seconds},
  };
  return json.dump(2) + "\n";
}

AdaptivePdRunOutputs::AdaptivePdRunOutputs(const std::string& directory)
    : learning_(PathIn(directory, "learning.csv")),
      experiment_(PathIn(directory, "experiment.json")),
      summary_(PathIn(directory, "summary.json")) {}

void AdaptivePdRunOutputs::Write(const AdaptivePdRunRecord& record) {
  WriteLearning(learning_.file(), record);
  std::string experiment_text = ExperimentToJson(*record.experiment);
  if (experiment_text.empty() || experiment_text.back() != '\n') experiment_text += '\n';
  experiment_.Write(experiment_text);
  summary_.Write(AdaptivePdSummaryJson(record));
  learning_.Commit();
  experiment_.Commit();
  summary_.Commit();  // last: its presence marks a complete run
}

}  // namespace bps::cli
