#include "experiment/experiment_factory.h"

#include <algorithm>
#include <stdexcept>

#include "experiment/experiment_defaults.h"

#include "policies/fuzzy_pd_policy.h"
#include "policies/linear_gaussian_policy.h"
#include "policies/task_space_pd_policy.h"
#include "rewards/absolute_reward.h"
#include "rewards/interval_reward.h"
#include "rewards/quadratic_reward.h"

namespace bps::internal {

int StateDim(const PlantSpec& spec) {
  if (spec.type == "cart_pole") return CartPole::kStateDim;
  if (spec.type == "linear_gaussian") return static_cast<int>(spec.linear_gaussian.A.rows());
  if (spec.type == "pantograph") return PantographPlant::kStateDim;
  return 0;
}

int ActionDim(const PlantSpec& spec) {
  if (spec.type == "cart_pole") return 1;
  if (spec.type == "linear_gaussian") return static_cast<int>(spec.linear_gaussian.B.cols());
  if (spec.type == "pantograph") return PantographPlant::kActionDim;
  return 0;
}

int ParameterDim(const PlantSpec& plant, const PolicySpec& policy) {
  if (policy.type == "fuzzy_pd") return 2;
  if (policy.type == "task_space_pd") return 4;
  return StateDim(plant) * ActionDim(plant);
}

int StateIndex(const Plant& plant, const std::string& name) {
  const std::vector<std::string> names = plant.state_names();
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::unique_ptr<Plant> MakePlant(const PlantSpec& spec) {
  if (spec.type == "cart_pole") return std::make_unique<CartPole>(spec.cart_pole);
  if (spec.type == "linear_gaussian") {
    return std::make_unique<LinearGaussianPlant>(spec.linear_gaussian);
  }
  if (spec.type == "pantograph") return std::make_unique<PantographPlant>(spec.pantograph);
  throw std::invalid_argument("unknown plant type '" + spec.type + "'");
}

std::unique_ptr<Policy> MakePolicy(const PolicySpec& spec, const Plant& plant) {
  if (spec.type == "fuzzy_pd") {
    FuzzyPdParameters parameters;
    parameters.state_dim = plant.state_dim();
    parameters.action_dim = plant.action_dim();
    parameters.error_index = StateIndex(plant, spec.error_state);
    parameters.rate_index = StateIndex(plant, spec.rate_state);
    if (parameters.error_index < 0 || parameters.rate_index < 0) {
      throw std::invalid_argument("unknown state '" +
                                  (parameters.error_index < 0 ? spec.error_state
                                                              : spec.rate_state) +
                                  "'");
    }
    parameters.sigma = spec.sigma;
    parameters.error_universe = spec.error_universe;
    parameters.rate_universe = spec.rate_universe;
    parameters.consequent = spec.consequent;
    return std::make_unique<FuzzyPdPolicy>(parameters);
  }
  if (spec.type == "task_space_pd") {
    TaskSpacePdParameters parameters;
    parameters.state_dim = plant.state_dim();
    parameters.sigma = spec.sigma;
    for (std::size_t k = 0; k < internal::kTaskSpaceErrorStates.size(); ++k) {
      const int index = StateIndex(plant, internal::kTaskSpaceErrorStates[k]);
      if (index < 0) {
        throw std::invalid_argument("unknown state '" + internal::kTaskSpaceErrorStates[k] + "'");
      }
      parameters.error_indices[k] = index;
    }
    return std::make_unique<TaskSpacePdPolicy>(parameters);
  }
  if (spec.type == "linear_gaussian") {
    // Named gains (k_phi, k_phi_dot, ...) for CSV headers and plots.
    return std::make_unique<LinearGaussianPolicy>(plant.state_dim(), plant.action_dim(),
                                                  spec.sigma, plant.state_names());
  }
  throw std::invalid_argument("unknown policy type '" + spec.type + "'");
}

StateBox MakeStateBox(const std::vector<BoxBoundSpec>& box, const Plant& plant) {
  StateBox result;
  for (const BoxBoundSpec& bound : box) {
    const int index = StateIndex(plant, bound.state);
    if (index < 0) throw std::invalid_argument("unknown state '" + bound.state + "'");
    result.bounds.push_back({index, bound.lower, bound.upper});
  }
  return result;
}

std::unique_ptr<Reward> MakeReward(const RewardSpec& spec, const Plant& plant) {
  const StateBox box = MakeStateBox(spec.box, plant);
  if (spec.type == "interval") return std::make_unique<IntervalReward>(box, spec.outside);
  if (spec.type == "absolute") {
    return std::make_unique<AbsoluteReward>(spec.state_weights, spec.action_weights, box,
                                            spec.failure);
  }
  if (spec.type == "quadratic") {
    return std::make_unique<QuadraticReward>(spec.Q, spec.C, StateBox{}, spec.failure);
  }
  if (spec.type == "bounded_quadratic") {
    return std::make_unique<QuadraticReward>(spec.Q, spec.C, box, spec.failure);
  }
  throw std::invalid_argument("unknown reward type '" + spec.type + "'");
}

}  // namespace bps::internal
