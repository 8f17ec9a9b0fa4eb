#include "policies/linear_gaussian_policy.h"

#include <utility>

#include "math/unit_ratio.h"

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

std::vector<std::string> LinearGaussianPolicy::parameter_units(
    const std::vector<std::string>& state_units,
    const std::vector<std::string>& action_units) const {
  std::vector<std::string> units;
  for (int j = 0; j < action_dim_; ++j) {
    const std::string action = j < static_cast<int>(action_units.size()) ? action_units[j] : "";
    for (int k = 0; k < state_dim_; ++k) {
      const std::string state = k < static_cast<int>(state_units.size()) ? state_units[k] : "";
      units.push_back(UnitRatio(action, state));
    }
  }
  return units;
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
  // One pass over the particles, the gains in registers: the particle filter calls this every
  // step. The sums run over k in order from 0.0, as Mean's do, so both give the same bits.
  if (state_dim_ == 4) {
    for (int j = 0; j < action_dim_; ++j) {
      const double* row = theta + j * state_dim_;
      const double k0 = row[0], k1 = row[1], k2 = row[2], k3 = row[3];
      double* out = a_mean + j * count;
      for (int i = 0; i < count; ++i) {
        double sum = 0.0;
        sum += k0 * s[i];
        sum += k1 * s[count + i];
        sum += k2 * s[2 * count + i];
        sum += k3 * s[3 * count + i];
        out[i] = sum;
      }
    }
    return;
  }
  for (int j = 0; j < action_dim_; ++j) {
    const double* row = theta + j * state_dim_;
    double* out = a_mean + j * count;
    for (int i = 0; i < count; ++i) {
      double sum = 0.0;
      for (int k = 0; k < state_dim_; ++k) sum += row[k] * s[k * count + i];
      out[i] = sum;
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
