#include "rewards/interval_reward.h"

#include <utility>

namespace bps {

IntervalReward::IntervalReward(StateBox region, double outside)
    : region_(std::move(region)), outside_(outside) {}

double IntervalReward::Evaluate(const double* s, const double*) const {
  return region_.Contains(s) ? 0.0 : outside_;
}

}  // namespace bps
