#pragma once
/// The absolute-value reward (thesis eq. 5.9): r = -(sum_k w_k |s_k| + sum_j c_j |a_j|), with
/// the thesis' weights w_phi = 3, w_phi_dot = 0.85, w_a = 0.1 for the cart-pole. Leaving the
/// accepted region is a failure: `failure` (default -1000) and the episode stops.

#include <vector>

#include "rewards/state_box.h"
#include "rollout/reward.h"

namespace bps {

class AbsoluteReward final : public Reward {
 public:
  AbsoluteReward(std::vector<double> state_weights, std::vector<double> action_weights,
                 StateBox region, double failure = -1000.0);

  double Evaluate(const double* s, const double* a) const override;
  bool IsOutsideRegion(const double* s) const override { return !region_.Contains(s); }
  bool has_region() const override { return !region_.bounds.empty(); }
  double failure_reward() const override { return failure_; }
  bool ends_on_failure() const override { return true; }
  std::string name() const override { return "absolute"; }

 private:
  std::vector<double> state_weights_;
  std::vector<double> action_weights_;
  StateBox region_;
  double failure_;
};

}  // namespace bps
