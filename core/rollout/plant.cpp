#include "rollout/plant.h"

#include <cmath>

namespace bps {

std::vector<std::string> Plant::action_names() const {
  const int da = action_dim();
  if (da == 1) return {"a"};
  std::vector<std::string> names;
  for (int j = 0; j < da; ++j) names.push_back("a" + std::to_string(j + 1));
  return names;
}

void Plant::StepBatch(const double* s, const double* a, int count, double* s_next,
                      Rng& rng) const {
  const int ds = state_dim();
  const int da = action_dim();
  std::vector<double> one_s(ds), one_a(da), one_next(ds);
  for (int i = 0; i < count; ++i) {
    for (int k = 0; k < ds; ++k) one_s[k] = s[k * count + i];
    for (int j = 0; j < da; ++j) one_a[j] = a[j * count + i];
    Step(one_s.data(), one_a.data(), one_next.data(), rng);
    for (int k = 0; k < ds; ++k) s_next[k * count + i] = one_next[k];
  }
}

void Plant::IsFailureBatch(const double* s, int count, char* failed) const {
  const int ds = state_dim();
  std::vector<double> one_s(ds);
  for (int i = 0; i < count; ++i) {
    for (int k = 0; k < ds; ++k) one_s[k] = s[k * count + i];
    failed[i] = IsFailure(one_s.data()) ? 1 : 0;
  }
}

bool Plant::IsFailure(const double* s) const {
  const int ds = state_dim();
  for (int k = 0; k < ds; ++k) {
    if (!std::isfinite(s[k])) return true;
  }
  return false;
}

}  // namespace bps
