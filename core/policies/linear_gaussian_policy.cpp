#include "policies/linear_gaussian_policy.h"

#include <utility>

namespace bps {

LinearGaussianPolicy::LinearGaussianPolicy(int state_dim, int action_dim, double sigma,
                                           std::vector<std::string> state_names)
    : state_dim_(state_dim),
      action_dim_(action_dim),
      sigma_(sigma),
      state_names_(std::move(state_names)) {}

std::vector<std::string> LinearGaussianPolicy::parameter_names() const {
  if (static_cast<int>(state_names_.size()) != state_dim_) return Policy::parameter_names();
  std::vector<std::string> names;
  for (int j = 0; j < action_dim_; ++j) {
    for (int k = 0; k < state_dim_; ++k) {
      std::string name = "k_" + state_names_[k];
      if (action_dim_ > 1) name = "k" + std::to_string(j + 1) + "_" + state_names_[k];
      names.push_back(name);
    }
  }
  return names;
}

void LinearGaussianPolicy::Mean(const double* theta, const double* s, double* a_mean) const {
  for (int j = 0; j < action_dim_; ++j) {
    const double* row = theta + j * state_dim_;
    double sum = 0.0;
    for (int k = 0; k < state_dim_; ++k) sum += row[k] * s[k];
    a_mean[j] = sum;
  }
}

void LinearGaussianPolicy::SampleAction(const double* theta, const double* s, double* a,
                                        Rng& rng, bool noise_free) const {
  for (int j = 0; j < action_dim_; ++j) {
    const double* row = theta + j * state_dim_;
    double sum = 0.0;
    for (int k = 0; k < state_dim_; ++k) sum += row[k] * s[k];
    a[j] = noise_free ? sum : sum + sigma_ * StandardNormal(rng);
  }
}

void LinearGaussianPolicy::MeanBatch(const double* theta, const double* s, int count,
                                     double* a_mean) const {
  for (int j = 0; j < action_dim_; ++j) {
    double* out = a_mean + j * count;
    for (int i = 0; i < count; ++i) out[i] = 0.0;
    for (int k = 0; k < state_dim_; ++k) {
      const double gain = theta[j * state_dim_ + k];
      const double* component = s + k * count;
      for (int i = 0; i < count; ++i) out[i] += gain * component[i];
    }
  }
}

void LinearGaussianPolicy::AccumulateGradLogDensity(const double* theta, const double* s,
                                                    const double* a, double* grad) const {
  const double inverse_variance = 1.0 / (sigma_ * sigma_);
  for (int j = 0; j < action_dim_; ++j) {
    const double* row = theta + j * state_dim_;
    double mean = 0.0;
    for (int k = 0; k < state_dim_; ++k) mean += row[k] * s[k];
    const double residual = (a[j] - mean) * inverse_variance;
    for (int k = 0; k < state_dim_; ++k) grad[j * state_dim_ + k] += residual * s[k];
  }
}

}  // namespace bps
