#pragma once
/// The interval-based reward (thesis eq. 5.8 and 5.12): 0 inside the allowed region, `outside`
/// (default -10) outside it. A delayed reward without termination: leaving the region is not a
/// failure. A plant failure (e.g. a non-finite state) earns `outside` for every remaining step.

#include "rewards/state_box.h"
#include "rollout/reward.h"

namespace bps {

class IntervalReward final : public Reward {
 public:
  IntervalReward(StateBox region, double outside = -10.0);

  double Evaluate(const double* s, const double* a) const override;
  double failure_reward() const override { return outside_; }
  bool ends_on_failure() const override { return false; }
  std::string name() const override { return "interval"; }

 private:
  StateBox region_;
  double outside_;
};

}  // namespace bps
