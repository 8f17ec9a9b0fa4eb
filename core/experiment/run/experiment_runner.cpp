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
