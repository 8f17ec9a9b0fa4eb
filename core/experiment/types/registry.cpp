// The registry: one line per type (STYLE.md, "Adding an algorithm is a fixed small change").
#include "experiment/types/registry.h"

#include "experiment/experiment.h"
#include "experiment/types/algorithms/adaptive_pd_type.h"
#include "experiment/types/algorithms/pmmh_type.h"
#include "experiment/types/algorithms/policy_gradient_type.h"
#include "experiment/types/algorithms/smc_tempered_type.h"
#include "experiment/types/plants/ballbot_type.h"
#include "experiment/types/plants/cart_pole_type.h"
#include "experiment/types/plants/linear_gaussian_type.h"
#include "experiment/types/plants/pantograph/pantograph_type.h"
#include "experiment/types/policies/fuzzy_pd_policy_type.h"
#include "experiment/types/policies/linear_gaussian_policy_type.h"
#include "experiment/types/policies/task_space_pd_policy_type.h"
#include "experiment/types/rewards/absolute_reward_type.h"
#include "experiment/types/rewards/interval_reward_type.h"
#include "experiment/types/rewards/quadratic_reward_type.h"

namespace bps::internal {

const std::vector<const PlantType*>& PlantTypes() {
  static const std::vector<const PlantType*> types = {
      &CartPolePlantType(),
      &LinearGaussianPlantType(),
      &PantographPlantType(),
      &BallbotPlantType(),
  };
  return types;
}

const std::vector<const PolicyType*>& PolicyTypes() {
  static const std::vector<const PolicyType*> types = {
      &LinearGaussianPolicyType(),
      &FuzzyPdPolicyType(),
      &TaskSpacePdPolicyType(),
  };
  return types;
}

const std::vector<const RewardType*>& RewardTypes() {
  static const std::vector<const RewardType*> types = {
      &IntervalRewardType(),
      &AbsoluteRewardType(),
      &QuadraticRewardType(),
      &BoundedQuadraticRewardType(),
  };
  return types;
}

const std::vector<const AlgorithmType*>& AlgorithmTypes() {
  static const std::vector<const AlgorithmType*> types = {
      // The order of the thesis' tables 5.3 and 5.5, which comparisons keep.
      &PmmhAlgorithmType(),
      &SmcTemperedAlgorithmType(),
      &EnacAlgorithmType(),
      &GpomdpAlgorithmType(),
      &ReinforceAlgorithmType(),
      &AdaptivePdAlgorithmType(),
  };
  return types;
}

void CheckKnownName(const std::string& name, const std::vector<std::string>& known,
                    const std::string& what, const std::string& path) {
  for (const std::string& candidate : known) {
    if (candidate == name) return;
  }
  std::string list;
  for (const std::string& candidate : known) list += (list.empty() ? "" : ", ") + candidate;
  throw ExperimentError(path, "unknown " + what + " '" + name + "' (known: " + list + ")");
}

namespace {

template <class Descriptor>
const Descriptor& Find(const std::vector<const Descriptor*>& types, const std::string& name,
                       const char* what, const std::string& path) {
  for (const Descriptor* type : types) {
    if (name == type->name()) return *type;
  }
  CheckKnownName(name, NamesOf(types), what, path);  // throws
  throw ExperimentError(path, "unknown type");       // not reached
}

}  // namespace

const PlantType& FindPlantType(const std::string& name, const std::string& path) {
  return Find(PlantTypes(), name, "plant type", path);
}

const PolicyType& FindPolicyType(const std::string& name, const std::string& path) {
  return Find(PolicyTypes(), name, "policy type", path);
}

const RewardType& FindRewardType(const std::string& name, const std::string& path) {
  return Find(RewardTypes(), name, "reward type", path);
}

const AlgorithmType& FindAlgorithmType(const std::string& name, const std::string& path) {
  return Find(AlgorithmTypes(), name, "algorithm type", path);
}

}  // namespace bps::internal
