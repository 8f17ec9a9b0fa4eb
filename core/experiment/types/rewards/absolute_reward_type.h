#pragma once
/// The absolute-value reward in an experiment file (eq. 5.9, SPEC.md 5): "reward": {"type":
/// "absolute", "state_weights", "action_weights", "box", "failure"}: r = -(sum_i w_i |s_i| +
/// sum_j v_j |a_j|); leaving the box ends the episode with `failure` (default -1000). Weights
/// default to the plant's task weights (cart-pole: (3, 0.85, 0, 0) and (0.1)) and are required
/// where the plant has none; the box defaults to the plant's absolute region, or none.

#include <vector>

#include "experiment/types/rewards/box_spec.h"

namespace bps {

class RewardType;
const RewardType& AbsoluteRewardType();

struct AbsoluteRewardSpec {
  std::vector<double> state_weights;   ///< one per state, >= 0
  std::vector<double> action_weights;  ///< one per action, >= 0
  std::vector<BoxBoundSpec> box;       ///< may be empty: only plant failures end an episode
  double failure = -1000.0;
};

}  // namespace bps
