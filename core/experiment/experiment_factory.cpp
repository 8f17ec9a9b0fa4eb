#include "experiment/experiment_factory.h"

#include <algorithm>
#include <stdexcept>

#include "policies/linear_gaussian_policy.h"
#include "rewards/absolute_reward.h"
#include "rewards/interval_reward.h"
#include "rewards/quadratic_reward.h"

namespace bps::internal {

int StateDim(const PlantSpec& spec) {
  if (spec.type == "cart_pole") return CartPole::kStateDim;
  if (spec.type == "linear_gaussian") return static_cast<int>(spec.linear_gaussian.A.rows());
  return 0;
}

int ActionDim(const PlantSpec& spec) {
  if (spec.type == "cart_pole") return 1;
  if (spec.type == "linear_gaussian") return static_cast<int>(spec.linear_gaussian.B.cols());
  return 0;
}

std::unique_ptr<Plant> MakePlant(const PlantSpec& spec) {
  if (spec.type == "cart_pole") return std::make_unique<CartPole>(spec.cart_pole);
  if (spec.type == "linear_gaussian") {
    return std::make_unique<LinearGaussianPlant>(spec.linear_gaussian);
  }
  throw std::invalid_argument("unknown plant type '" + spec.type + "'");
}

std::unique_ptr<Policy> MakePolicy(const PolicySpec& spec, const Plant& plant) {
  // Named gains (k_phi, k_phi_dot, ...) for CSV headers and plots.
  return std::make_unique<LinearGaussianPolicy>(plant.state_dim(), plant.action_dim(),
                                                spec.sigma, plant.state_names());
}

StateBox MakeStateBox(const std::vector<BoxBoundSpec>& box, const Plant& plant) {
  const std::vector<std::string> names = plant.state_names();
  StateBox result;
  for (const BoxBoundSpec& bound : box) {
    const auto it = std::find(names.begin(), names.end(), bound.state);
    if (it == names.end()) throw std::invalid_argument("unknown state '" + bound.state + "'");
    result.bounds.push_back({static_cast<int>(it - names.begin()), bound.lower, bound.upper});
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
