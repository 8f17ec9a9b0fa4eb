#pragma once
/// Internal to the experiment layer: the models an experiment describes. The specs must be valid
/// (ValidateExperiment); these only build.

#include <memory>

#include "experiment/experiment.h"
#include "rewards/state_box.h"

namespace bps::internal {

/// ds and da of the plant a spec describes (0 when the spec is too broken to say).
int StateDim(const PlantSpec& spec);
int ActionDim(const PlantSpec& spec);
/// d, the length of theta: state_dim * action_dim for the linear policy, 2 for fuzzy_pd.
int ParameterDim(const PlantSpec& plant, const PolicySpec& policy);
/// The index of state `name` in `plant`'s state names, or -1.
int StateIndex(const Plant& plant, const std::string& name);

std::unique_ptr<Plant> MakePlant(const PlantSpec& spec);
std::unique_ptr<Policy> MakePolicy(const PolicySpec& spec, const Plant& plant);
std::unique_ptr<Reward> MakeReward(const RewardSpec& spec, const Plant& plant);

/// The box with state names mapped to the plant's indices.
StateBox MakeStateBox(const std::vector<BoxBoundSpec>& box, const Plant& plant);

}  // namespace bps::internal
