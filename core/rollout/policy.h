#pragma once
/// The policy interface: a stochastic parameterised policy h_theta(a | s), a deterministic part
/// plus Gaussian exploration noise, a = Mean(theta, s) + sigma * N(0, I) (SPEC.md 2 and 4).
///
/// Immutable: theta is passed to every call rather than stored, so one policy object serves
/// many chains and threads at once.

#include <string>
#include <vector>

#include "rollout/random.h"

namespace bps {

class Policy {
 public:
  virtual ~Policy() = default;

  virtual int parameter_dim() const = 0;
  virtual int state_dim() const = 0;
  virtual int action_dim() const = 0;
  /// One name per parameter, e.g. "k_phi"; used in CSV headers and plots.
  virtual std::vector<std::string> parameter_names() const;
  /// One unit per parameter, for the axes of trace plots and histograms (issue 14): a gain
  /// from a state in `state_units` to an action in `action_units` has the unit action/state,
  /// "N/rad", "N s/m". The default is "" for each (a number, or a unit the policy cannot say).
  virtual std::vector<std::string> parameter_units(
      const std::vector<std::string>& state_units,
      const std::vector<std::string>& action_units) const;

  /// Standard deviation of the exploration noise on every action component (plant units).
  virtual double noise_sd() const = 0;

  /// The deterministic part of the action: a_mean = m_theta(s).
  virtual void Mean(const double* theta, const double* s, double* a_mean) const = 0;

  /// Mean for `count` particles, structure-of-arrays as in Plant::StepBatch. The default loops.
  virtual void MeanBatch(const double* theta, const double* s, int count, double* a_mean) const;

  /// Adds grad_theta log h_theta(a | s) to `grad` (length parameter_dim()); for policy-gradient
  /// methods. Needs noise_sd() > 0.
  virtual void AccumulateGradLogDensity(const double* theta, const double* s, const double* a,
                                        double* grad) const = 0;

  /// Draws a ~ h_theta(. | s); with `noise_free` returns the mean (the thesis' test runs).
  /// The default is Mean plus noise_sd() times a standard normal per component; policies
  /// override it to save the calls on the rollout's hot path.
  virtual void SampleAction(const double* theta, const double* s, double* a, Rng& rng,
                            bool noise_free = false) const;
};

}  // namespace bps
