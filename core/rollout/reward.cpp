#include "rollout/reward.h"

#include <vector>

namespace bps {

bool Reward::IsOutsideRegion(const double*) const { return false; }

void Reward::EvaluateBatch(const double* s, int ds, const double* a, int da, int count,
                           double* r) const {
  std::vector<double> one_s(ds), one_a(da);
  for (int i = 0; i < count; ++i) {
    for (int k = 0; k < ds; ++k) one_s[k] = s[k * count + i];
    for (int j = 0; j < da; ++j) one_a[j] = a[j * count + i];
    r[i] = Evaluate(one_s.data(), one_a.data());
  }
}

}  // namespace bps
