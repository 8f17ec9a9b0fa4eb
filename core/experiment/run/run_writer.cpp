#include "experiment/run/run_writer.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "io/csv_writer.h"

namespace bps {

void WriteRunTable(std::FILE* file, const ExperimentRunner& runner) {
  CsvWriter csv(file);
  std::vector<std::string> header = {"iteration"};
  for (const std::string& column : runner.theta_columns()) header.push_back(column);
  for (const std::string& column : runner.value_columns()) header.push_back(column);
  header.push_back("chain");
  csv.Header(header);
  for (const IterationRecord& record : runner.records()) {
    csv.Int(record.iteration);
    for (Eigen::Index k = 0; k < record.theta.size(); ++k) csv.Double(record.theta[k]);
    for (const double value : record.values) {
      // Flags and counts (accepted, failed_at) as integers, as a reader expects them.
      if (std::isfinite(value) && value == std::floor(value) && std::abs(value) < 1e15) {
        csv.Int(static_cast<long long>(value));
      } else {
        csv.Double(value);
      }
    }
    csv.Int(record.chain);
    csv.EndRow();
  }
}

std::string RunSummaryJson(const ExperimentRunner& runner, const Experiment& experiment,
                           const std::string& source, double seconds) {
  nlohmann::json json = nlohmann::json::parse(runner.SummaryFields(seconds));
  json["complete"] = true;
  json["experiment"] = experiment.name;
  json["source"] = source;
  json["seed"] = experiment.seed;
  json["parameter_names"] = runner.parameter_names();
  json["seconds"] = seconds;
  return json.dump(2) + "\n";
}

}  // namespace bps
