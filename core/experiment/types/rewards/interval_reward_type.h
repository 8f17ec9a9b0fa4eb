#pragma once
/// The interval reward in an experiment file (eq. 5.12, SPEC.md 5): "reward": {"type":
/// "interval", "box", "outside"}: 0 inside the box, `outside` (default -10) elsewhere, no
/// termination. The box defaults to the plant's task region (cart-pole: |phi| <= 12 deg, |p|
/// <= 1.5 m) and is required where the plant has none.

#include <vector>

#include "experiment/types/rewards/box_spec.h"

namespace bps {

class RewardType;
const RewardType& IntervalRewardType();

struct IntervalRewardSpec {
  std::vector<BoxBoundSpec> box;  ///< at least one bound
  double outside = -10.0;         ///< reward outside the box
};

}  // namespace bps
