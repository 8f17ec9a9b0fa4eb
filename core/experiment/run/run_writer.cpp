#include "experiment/run/run_writer.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/csv_writer.h"

namespace bps {

namespace {

void WriteRecords(std::FILE* file, const ExperimentRunner& runner, std::size_t first) {
  CsvWriter csv(file);
  std::vector<std::string> header = {"iteration"};
  for (const std::string& column : runner.theta_columns()) header.push_back(column);
  for (const std::string& column : runner.value_columns()) header.push_back(column);
  header.push_back("chain");
  csv.Header(header);
  const std::vector<IterationRecord>& records = runner.records();
  for (std::size_t r = first; r < records.size(); ++r) {
    const IterationRecord& record = records[r];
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

}  // namespace

void WriteRunTable(std::FILE* file, const ExperimentRunner& runner) {
  WriteRecords(file, runner, runner.table_first_record());
}

std::string RunTableText(const ExperimentRunner& runner, std::size_t first) {
  return TextWrittenBy([&](std::FILE* file) { WriteRecords(file, runner, first); });
}

std::string TextWrittenBy(const std::function<void(std::FILE*)>& write) {
  // CsvWriter writes to a FILE*; a memory stream (POSIX 2008) gives its text.
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* file = open_memstream(&buffer, &size);
  if (file == nullptr) throw std::runtime_error("cannot open a memory stream for a table");
  try {
    write(file);
  } catch (...) {
    std::fclose(file);
    std::free(buffer);
    throw;
  }
  std::fclose(file);
  std::string text(buffer, size);
  std::free(buffer);
  return text;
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
