#pragma once
/// Tiny deterministic models for tests of the episode and failure bookkeeping.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "rollout/plant.h"

namespace bps::testing {

/// A deterministic plant whose state becomes non-finite at a given step, so that the default
/// Plant::IsFailure (a non-finite component) fires there. State s = (x, t): x_{t+1} = decay x_t +
/// gain a_t, and t counts the steps from s_1 = (x0, 1). The state of step `nan_step` (1-based)
/// and of every later step has x = NaN; 0 means never.
class NanAfterPlant final : public Plant {
 public:
  NanAfterPlant(double x0, double decay, double gain, int nan_step)
      : x0_(x0), decay_(decay), gain_(gain), nan_step_(nan_step) {}

  int state_dim() const override { return 2; }
  int action_dim() const override { return 1; }
  double dt() const override { return 0.1; }
  std::vector<std::string> state_names() const override { return {"x", "t"}; }

  bool Step(const double* s, const double* a, double* s_next, Rng&) const override {
    s_next[1] = s[1] + 1.0;
    s_next[0] = decay_ * s[0] + gain_ * a[0];
    if (nan_step_ > 0 && s_next[1] >= nan_step_) {
      s_next[0] = std::numeric_limits<double>::quiet_NaN();
    }
    return !IsFailure(s_next);
  }
  void SampleInitialState(double* s, Rng&) const override {
    s[0] = x0_;
    s[1] = 1.0;
    if (nan_step_ == 1) s[0] = std::numeric_limits<double>::quiet_NaN();
  }

  /// x_t for t < nan_step under a zero action (the policy gain on x is zero in the tests).
  double FreeState(int t) const { return x0_ * std::pow(decay_, t - 1); }

 private:
  double x0_;
  double decay_;
  double gain_;
  int nan_step_;
};

}  // namespace bps::testing
