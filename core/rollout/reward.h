#pragma once
/// The reward interface: r_t = r(s_t, a_t), plus what happens on failure (SPEC.md 5).
///
/// A step is a failure when the plant says so (Plant::IsFailure) or the state leaves the
/// reward's allowed region (IsOutsideRegion, for the rewards that have one). The step then earns
/// failure_reward(); if ends_on_failure() the episode stops there, otherwise the state is frozen
/// and every remaining step earns failure_reward() too (an absorbing failure state).
///
/// A step whose reward would be below failure_reward() (a diverging state whose quadratic cost
/// exceeds the failure penalty) is a failure too: failing is the worst that can happen, so
/// the failure reward bounds every step's reward from below.

#include <string>

namespace bps {

class Reward {
 public:
  virtual ~Reward() = default;

  /// The per-step reward inside the allowed region (larger is better, usually <= 0).
  virtual double Evaluate(const double* s, const double* a) const = 0;
  /// Evaluate for `count` particles stored structure-of-arrays (as in Plant::StepBatch):
  /// r[i] = Evaluate(s_i, a_i). The default gathers each particle; rewards override it with a
  /// loop that vectorises. Non-finite states give meaningless but harmless values.
  virtual void EvaluateBatch(const double* s, int state_dim, const double* a, int action_dim,
                             int count, double* r) const;
  /// True when `s` is outside the region the reward allows (bounded rewards); the step is then
  /// a failure. The default has no region.
  virtual bool IsOutsideRegion(const double* s) const;
  /// Whether IsOutsideRegion can ever be true (lets the rollout skip the call).
  virtual bool has_region() const { return false; }
  /// The reward of a failed step.
  virtual double failure_reward() const = 0;
  /// Whether a failed step ends the episode.
  virtual bool ends_on_failure() const = 0;
  /// A short human name, e.g. "quadratic".
  virtual std::string name() const = 0;
};

}  // namespace bps
