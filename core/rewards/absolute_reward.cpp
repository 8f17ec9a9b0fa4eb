#include "rewards/absolute_reward.h"

#include <cmath>
#include <utility>

namespace bps {

AbsoluteReward::AbsoluteReward(std::vector<double> state_weights,
                               std::vector<double> action_weights, StateBox region,
                               double failure)
    : state_weights_(std::move(state_weights)),
      action_weights_(std::move(action_weights)),
      region_(std::move(region)),
      failure_(failure) {}

double AbsoluteReward::Evaluate(const double* s, const double* a) const {
  double cost = 0.0;
  for (std::size_t k = 0; k < state_weights_.size(); ++k) cost += state_weights_[k] * std::abs(s[k]);
  for (std::size_t j = 0; j < action_weights_.size(); ++j) {
    cost += action_weights_[j] * std::abs(a[j]);
  }
  return -cost;
}

}  // namespace bps
