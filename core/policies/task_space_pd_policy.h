#pragma once
/// Task-space PD law of the pantograph (SPEC.md 3.2 and 4; thesis 5.3 and chapter 6) as a
/// stochastic policy: theta = (kp_x, kp_y, kd_x, kd_y) and
///
///   a = (kp_x e_x + kd_x e_x_dot,  kp_y e_y + kd_y e_y_dot) + sigma N(0, I_2)
///
/// where e = reference - actual is read from the state at four configurable indices (the
/// pantograph's state starts with (e_x, e_y, e_x_dot, e_y_dot), the default 0, 1, 2, 3). What a
/// means is the plant's business: with computed torque it is the commanded feedback
/// acceleration (m/s^2, gains in 1/s^2 and 1/s), with plain PD the task force (N, gains in N/m
/// and N s/m); the law is the same, so one policy serves both (PantographControlLaw).
///
/// grad_theta log h = ((a_x - m_x) e_x, (a_y - m_y) e_y, (a_x - m_x) e_x_dot,
/// (a_y - m_y) e_y_dot) / sigma^2, m the mean. The mean is linear in theta, so du/dtheta is
/// the error itself (ActionSensitivity), which adaptive PD uses for its MIT rule.

#include <array>

#include "rollout/policy.h"

namespace bps {

struct TaskSpacePdParameters {
  int state_dim = 9;  ///< of the plant (the pantograph's is 9)
  /// State components holding e_x, e_y, e_x_dot, e_y_dot (reference - actual, m and m/s).
  std::array<int, 4> error_indices = {0, 1, 2, 3};
  /// Exploration noise sd on each action component, in the action's unit (m/s^2 with computed
  /// torque, N with plain PD); > 0.
  double sigma = 1.0;
};

class TaskSpacePdPolicy final : public Policy {
 public:
  /// Parameter order, also the index into theta.
  enum Parameter { kKpX = 0, kKpY = 1, kKdX = 2, kKdY = 3 };

  /// Throws std::invalid_argument naming the field and its allowed range unless state_dim >= 1,
  /// every error index is in [0, state_dim) and distinct from the others, and sigma is finite
  /// and > 0.
  explicit TaskSpacePdPolicy(const TaskSpacePdParameters& parameters);

  int parameter_dim() const override { return 4; }
  int state_dim() const override { return parameters_.state_dim; }
  int action_dim() const override { return 2; }
  /// "kp_x", "kp_y", "kd_x", "kd_y".
  std::vector<std::string> parameter_names() const override;
  /// Each gain maps one error to one action: kp_x UnitRatio(a_x, e_x), kd_x UnitRatio(a_x,
  /// e_x_dot), the same in y. With computed torque (a in m/s^2) "1/s^2" and "1/s", with plain
  /// PD (a in N) "N/m" and "N s/m".
  std::vector<std::string> parameter_units(
      const std::vector<std::string>& state_units,
      const std::vector<std::string>& action_units) const override;
  double noise_sd() const override { return parameters_.sigma; }

  void Mean(const double* theta, const double* s, double* a_mean) const override;
  void MeanBatch(const double* theta, const double* s, int count, double* a_mean) const override;
  void SampleAction(const double* theta, const double* s, double* a, Rng& rng,
                    bool noise_free = false) const override;
  void AccumulateGradLogDensity(const double* theta, const double* s, const double* a,
                                double* grad) const override;

  /// The error (e_x, e_y, e_x_dot, e_y_dot) read from state `s`.
  std::array<double, 4> Error(const double* s) const;
  /// d a_mean_i / d theta_k at state `s` as a 2x4 row-major array: row x is (e_x, 0, e_x_dot,
  /// 0), row y is (0, e_y, 0, e_y_dot). Independent of theta (the law is linear in it).
  std::array<double, 8> ActionSensitivity(const double* s) const;

  const TaskSpacePdParameters& parameters() const { return parameters_; }

 private:
  TaskSpacePdParameters parameters_;
};

}  // namespace bps
