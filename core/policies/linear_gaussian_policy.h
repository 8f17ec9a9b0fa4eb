#pragma once
/// The linear Gaussian policy a ~ N(K s, sigma^2 I) (SPEC.md 2; thesis eq. 5.11), theta = K
/// flattened row-major (da x ds). For da = 1 this is the thesis' a = theta^T s + noise.
///
/// grad_theta log h = vec((a - K s) s^T) / sigma^2 (row-major, like theta).

#include "rollout/policy.h"

namespace bps {

class LinearGaussianPolicy final : public Policy {
 public:
  /// `state_names` name the gains ("k_phi", ...) when da = 1; may be empty.
  LinearGaussianPolicy(int state_dim, int action_dim, double sigma,
                       std::vector<std::string> state_names = {});

  int parameter_dim() const override { return state_dim_ * action_dim_; }
  int state_dim() const override { return state_dim_; }
  int action_dim() const override { return action_dim_; }
  std::vector<std::string> parameter_names() const override;
  /// K_jk maps state k to action j: UnitRatio(action_units[j], state_units[k]), "N/rad" for
  /// the cart-pole's k_phi, "N s/m" for k_p_dot; "" where a unit is missing on both sides.
  std::vector<std::string> parameter_units(
      const std::vector<std::string>& state_units,
      const std::vector<std::string>& action_units) const override;
  double noise_sd() const override { return sigma_; }

  void Mean(const double* theta, const double* s, double* a_mean) const override;
  void MeanBatch(const double* theta, const double* s, int count, double* a_mean) const override;
  void SampleAction(const double* theta, const double* s, double* a, Rng& rng,
                    bool noise_free = false) const override;
  void AccumulateGradLogDensity(const double* theta, const double* s, const double* a,
                                double* grad) const override;

 private:
  int state_dim_;
  int action_dim_;
  double sigma_;
  std::vector<std::string> state_names_;
};

}  // namespace bps
