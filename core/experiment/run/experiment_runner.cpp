#include "experiment/run/experiment_runner.h"

#include <stdexcept>

#include "experiment/types/registry.h"

namespace bps {

std::vector<std::string> ExperimentRunner::theta_columns() const {
  std::vector<std::string> columns;
  for (std::size_t k = 1; k <= parameter_names_.size(); ++k) {
    columns.push_back("theta_" + std::to_string(k));
  }
  return columns;
}

std::vector<double> ExperimentRunner::LearningCurve() const {
  std::vector<double> curve;
  curve.reserve(records().size());
  for (const IterationRecord& record : records()) curve.push_back(record.objective);
  return curve;
}

int ExperimentRunner::learning_curve_first_iteration() const {
  return records().empty() ? 0 : records().front().iteration;
}

std::string ExperimentRunner::SaveCheckpoint() const {
  throw std::logic_error("this algorithm's runs cannot be checkpointed");
}

void ExperimentRunner::RestoreCheckpoint(const std::string& /*checkpoint*/) {
  throw std::invalid_argument("this algorithm's runs cannot be checkpointed");
}

std::unique_ptr<ExperimentRunner> ExperimentRunner::Make(
    const ExperimentModel& model, std::optional<std::uint64_t> seed_override) {
  return internal::FindAlgorithmType(model.experiment().algorithm.type())
      .MakeRunner(model, seed_override);
}

}  // namespace bps
