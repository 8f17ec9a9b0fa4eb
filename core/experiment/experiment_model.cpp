#include "experiment/experiment.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "experiment/types/registry.h"
#include "rollout/plant.h"
#include "rollout/policy.h"
#include "rollout/reward.h"
#include "rollout/simulated_episode_source.h"

namespace bps {

ExperimentModel::ExperimentModel(const Experiment& experiment,
                                 std::unique_ptr<EpisodeSource> source)
    : experiment_(experiment), source_(std::move(source)) {
  ValidateExperiment(experiment_);
  plant_ = internal::FindPlantType(experiment_.plant.type()).Make(experiment_.plant);
  policy_ = internal::FindPolicyType(experiment_.policy.type()).Make(experiment_.policy, *plant_);
  reward_ = internal::FindRewardType(experiment_.reward.type()).Make(experiment_.reward, *plant_);
  if (!source_) source_ = std::make_unique<SimulatedEpisodeSource>(episode());
}

ExperimentModel::ExperimentModel(const Experiment& experiment, const SourceFactory& factory)
    : ExperimentModel(experiment) {
  // The delegated constructor built the simulator as a placeholder; the factory's source
  // replaces it before anyone can have used it.
  std::unique_ptr<EpisodeSource> source = factory ? factory(*this) : nullptr;
  if (!source) throw std::invalid_argument("ExperimentModel: the source factory returned null");
  source_ = std::move(source);
}

ExperimentModel::~ExperimentModel() = default;

EpisodeModel ExperimentModel::episode() const {
  EpisodeModel model;
  model.plant = plant_.get();
  model.policy = policy_.get();
  model.reward = reward_.get();
  model.horizon = experiment_.horizon;
  model.gamma = experiment_.gamma;
  model.kappa = experiment_.kappa;
  return model;
}

AlgorithmFacts DescribeAlgorithm(const Experiment& experiment) {
  const AlgorithmType& type = internal::FindAlgorithmType(experiment.algorithm.type());
  AlgorithmFacts facts;
  facts.table_name = type.table_name();
  facts.iterations = type.iterations(experiment.algorithm);
  facts.rollouts_per_iteration = type.rollouts_per_iteration(experiment.algorithm);
  facts.evaluates_initial_state = type.evaluates_initial_state();
  facts.initial_rollouts = type.initial_rollouts(experiment.algorithm);
  facts.uses_kappa = type.uses_kappa();
  return facts;
}

bool SetAlgorithmCount(Experiment& experiment, const std::string& key, int value) {
  return internal::FindAlgorithmType(experiment.algorithm.type())
      .SetCount(experiment.algorithm, key, value);
}

std::vector<std::string> AlgorithmTypesWithCount(const std::string& key) {
  std::vector<std::string> names;
  for (const AlgorithmType* type : internal::AlgorithmTypes()) {
    for (const std::string& count : type->counts()) {
      if (count == key) names.push_back(type->name());
    }
  }
  return names;
}

std::vector<std::string> AlgorithmTypesUsingKappa() {
  std::vector<std::string> names;
  for (const AlgorithmType* type : internal::AlgorithmTypes()) {
    if (type->uses_kappa()) names.push_back(type->name());
  }
  return names;
}

namespace {

bool HasOption(const AlgorithmType& type, const std::string& key) {
  const std::string path = "algorithm." + key;
  for (const OptionEntry& entry : type.options()) {
    if (entry.path == path) return true;
  }
  return false;
}

}  // namespace

bool SetAlgorithmNumber(Experiment& experiment, const std::string& key, double value) {
  if (!HasOption(internal::FindAlgorithmType(experiment.algorithm.type()), key)) return false;
  nlohmann::json json = nlohmann::json::parse(ExperimentToJson(experiment));
  json["algorithm"][key] = value;
  experiment = ParseExperiment(json.dump());  // validates: a refused value changes nothing
  return true;
}

std::vector<std::string> AlgorithmTypesWithOption(const std::string& key) {
  std::vector<std::string> names;
  for (const AlgorithmType* type : internal::AlgorithmTypes()) {
    if (HasOption(*type, key)) names.push_back(type->name());
  }
  return names;
}

int AlgorithmOrder(const std::string& type) {
  const std::vector<const AlgorithmType*>& types = internal::AlgorithmTypes();
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (type == types[i]->name()) return static_cast<int>(i);
  }
  return static_cast<int>(types.size());
}

std::vector<BoxBoundSpec> RewardBox(const Experiment& experiment) {
  RewardSpec reward = experiment.reward;
  const std::vector<BoxBoundSpec>* box =
      internal::FindRewardType(reward.type()).box(reward);
  return box == nullptr ? std::vector<BoxBoundSpec>{} : *box;
}

int ParameterDim(const Experiment& experiment) {
  const PlantType& plant = internal::FindPlantType(experiment.plant.type());
  return internal::FindPolicyType(experiment.policy.type())
      .ParameterDim(experiment.policy, plant.Dimensions(experiment.plant));
}

}  // namespace bps
