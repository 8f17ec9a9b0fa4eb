#include "rollout/policy.h"

#include <vector>

namespace bps {

std::vector<std::string> Policy::parameter_names() const {
  std::vector<std::string> names;
  for (int i = 0; i < parameter_dim(); ++i) names.push_back("theta_" + std::to_string(i + 1));
  return names;
}

std::vector<std::string> Policy::parameter_units(const std::vector<std::string>&,
                                                 const std::vector<std::string>&) const {
  return std::vector<std::string>(static_cast<std::size_t>(parameter_dim()));
}

void Policy::MeanBatch(const double* theta, const double* s, int count, double* a_mean) const {
  const int ds = state_dim();
  const int da = action_dim();
  std::vector<double> one_s(ds), one_a(da);
  for (int i = 0; i < count; ++i) {
    for (int k = 0; k < ds; ++k) one_s[k] = s[k * count + i];
    Mean(theta, one_s.data(), one_a.data());
    for (int j = 0; j < da; ++j) a_mean[j * count + i] = one_a[j];
  }
}

void Policy::SampleAction(const double* theta, const double* s, double* a, Rng& rng,
                          bool noise_free) const {
  Mean(theta, s, a);
  if (noise_free) return;
  const double sigma = noise_sd();
  for (int j = 0; j < action_dim(); ++j) a[j] += sigma * StandardNormal(rng);
}

}  // namespace bps
