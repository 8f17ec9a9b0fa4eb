// ValidateExperiment: every rule an experiment must satisfy, whoever built it, reported with
// the JSON path of the field. The top-level keys are checked here, each section by its type's
// descriptor (types/registry.h).
#include <memory>
#include <stdexcept>
#include <string>

#include "experiment/experiment.h"
#include "experiment/json/json_document.h"
#include "experiment/json/value_checks.h"
#include "experiment/schema/general_options.h"
#include "experiment/types/number_fields.h"
#include "experiment/types/registry.h"
#include "rollout/plant.h"

namespace bps {

namespace {

void CheckGroups(const std::vector<std::string>& groups) {
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::string path = internal::IndexPath("groups", i);
    const std::string& group = groups[i];
    // Group names are command-line arguments (`bps compare GROUP`) and directory names.
    if (group.empty()) throw ExperimentError(path, "a group name must not be empty");
    for (const char c : group) {
      const bool allowed = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                           (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
      if (!allowed) {
        throw ExperimentError(path, "group name '" + group +
                                        "' may hold only letters, digits, '-', '_' and '.'");
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (groups[j] == group) {
        throw ExperimentError(path, "group '" + group + "' is listed twice");
      }
    }
  }
}

}  // namespace

void ValidateExperiment(const Experiment& experiment) {
  const PlantType& plant_type = internal::FindPlantType(experiment.plant.type());
  plant_type.Validate(experiment.plant);
  std::unique_ptr<Plant> plant;
  try {
    plant = plant_type.Make(experiment.plant);
  } catch (const std::invalid_argument& error) {
    // Not expected: the descriptor's checks are stricter than the plants' own guards.
    throw ExperimentError("plant", error.what());
  }
  CheckGroups(experiment.groups);
  if (experiment.reference) CheckReference(*experiment.reference);
  const PolicyType& policy_type = internal::FindPolicyType(experiment.policy.type());
  policy_type.Validate(experiment.policy, *plant);
  internal::FindRewardType(experiment.reward.type()).Validate(experiment.reward, *plant);
  // The ranges of the general option rows, which the form shows too.
  using internal::GeneralOptionRow;
  internal::CheckInRange(experiment.horizon, GeneralOptionRow("horizon"), "horizon");
  internal::CheckInRange(experiment.gamma, GeneralOptionRow("gamma"), "gamma");
  internal::CheckInRange(experiment.kappa, GeneralOptionRow("kappa"), "kappa");
  AlgorithmContext context;
  context.plant = &plant_type;
  context.policy = &policy_type;
  context.parameter_dim =
      policy_type.ParameterDim(experiment.policy, plant_type.Dimensions(experiment.plant));
  internal::FindAlgorithmType(experiment.algorithm.type())
      .Validate(experiment.algorithm, context);
}

}  // namespace bps
