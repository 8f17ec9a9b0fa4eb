#include "gradient_run_outputs.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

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

const char* StepRuleName(StepRule rule) {
  return rule == StepRule::kFixed ? "fixed" : "normalised";
}

void WriteLearning(std::FILE* file, const PolicyGradient& learner) {
  CsvWriter csv(file);
  const int d = static_cast<int>(learner.options().initial_theta.size());
  std::vector<std::string> header = {"iteration"};
  for (int k = 1; k <= d; ++k) header.push_back("theta_" + std::to_string(k));
  header.insert(header.end(), {"average_return", "step_size"});
  csv.Header(header);
  for (const GradientIterate& iterate : learner.history()) {
    csv.Int(iterate.iteration);
    for (int k = 0; k < d; ++k) csv.Double(iterate.theta[k]);
    csv.Double(iterate.average_return).Double(iterate.step_size);
    csv.EndRow();
  }
}

}  // namespace

std::string GradientSummaryJson(const GradientRunRecord& record) {
  const PolicyGradient& learner = *record.learner;
  const PolicyGradientOptions& options = learner.options();
  const Experiment& experiment = *record.experiment;
  const std::vector<GradientIterate>& history = learner.history();
  // nlohmann writes NaN as null: what a reader should see for an undefined value.
  double final_return = std::numeric_limits<double>::quiet_NaN();
  double best_return = std::numeric_limits<double>::quiet_NaN();
  int best_iteration = 0;
  for (const GradientIterate& iterate : history) {
    final_return = iterate.average_return;
    if (best_iteration == 0 || iterate.average_return > best_return) {
      best_return = iterate.average_return;
      best_iteration = iterate.iteration;
    }
  }
  const nlohmann::json json = {
      {"complete", true},
      {"experiment", experiment.name},
      {"source", record.source},
      {"seed", experiment.seed},
      {"method", experiment.algorithm.type},
      {"baseline", BaselineName(options.baseline)},
      {"step_rule", StepRuleName(options.step_rule)},
      {"learning_rate", options.learning_rate},
      {"eps", options.eps},
      {"iterations", learner.iterations_done()},
      {"episodes", options.episodes},
      {"parameter_names", record.parameter_names},
      {"initial_theta", ToVector(options.initial_theta)},
      {"final_theta", ToVector(learner.theta())},
      {"final_average_return", final_return},
      {"best_average_return", best_return},
      {"best_iteration", best_iteration},
      {"skipped_updates", learner.skipped_updates()},
      {"seconds", record.seconds},
  };
  return json.dump(2) + "\n";
}

GradientRunOutputs::GradientRunOutputs(const std::string& directory)
    : learning_(PathIn(directory, "learning.csv")),
      experiment_(PathIn(directory, "experiment.json")),
      summary_(PathIn(directory, "summary.json")) {}

void GradientRunOutputs::Write(const GradientRunRecord& record) {
  WriteLearning(learning_.file(), *record.learner);
  std::string experiment_text = ExperimentToJson(*record.experiment);
  if (experiment_text.empty() || experiment_text.back() != '\n') experiment_text += '\n';
  experiment_.Write(experiment_text);
  summary_.Write(GradientSummaryJson(record));
  // summary.json last: its presence marks a complete run.
  learning_.Commit();
  experiment_.Commit();
  summary_.Commit();
}

}  // namespace bps::cli
