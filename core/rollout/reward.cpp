#include "rollout/reward.h"

namespace bps {

bool Reward::IsOutsideRegion(const double*) const { return false; }

}  // namespace bps
