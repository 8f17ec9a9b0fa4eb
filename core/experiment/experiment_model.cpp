#include "experiment/experiment.h"
#include "experiment/experiment_factory.h"

namespace bps {

ExperimentModel::ExperimentModel(const Experiment& experiment) : experiment_(experiment) {
  ValidateExperiment(experiment_);
  plant_ = internal::MakePlant(experiment_.plant);
  policy_ = internal::MakePolicy(experiment_.policy, *plant_);
  reward_ = internal::MakeReward(experiment_.reward, *plant_);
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

}  // namespace bps
