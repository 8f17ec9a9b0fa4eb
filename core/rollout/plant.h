#pragma once
/// The plant interface: a discrete-time, possibly stochastic system s_{t+1} = f(s_t, a_t).
///
/// A plant is immutable once built: every method is `const`, run state lives with the caller
/// (STYLE.md, "Stateless models"). States and actions are passed as plain arrays of doubles in
/// SI units, so that the rollout and the particle filter never know which plant they run.

#include <string>
#include <vector>

#include "rollout/random.h"

namespace bps {

class Plant {
 public:
  virtual ~Plant() = default;

  virtual int state_dim() const = 0;
  virtual int action_dim() const = 0;
  /// Sampling time (s); the action is held constant over a step (zero-order hold).
  virtual double dt() const = 0;
  /// One short name per state component, e.g. "phi", "phi_dot"; used as CSV column names.
  virtual std::vector<std::string> state_names() const = 0;
  /// One short name per action component; "a" or "a1", "a2", ... unless the plant says better.
  virtual std::vector<std::string> action_names() const;

  /// s_next = the state one step `dt` after `s` under action `a`. `s_next` must not alias `s`.
  /// Stochastic plants draw their process noise from `rng`. Returns !IsFailure(s_next), so a
  /// rollout tests the domain while the new state is still in registers, without another call.
  virtual bool Step(const double* s, const double* a, double* s_next, Rng& rng) const = 0;

  /// Step for `count` particles stored structure-of-arrays: component k of particle i sits at
  /// [k * count + i] (states) or [j * count + i] (actions). The default gathers each particle
  /// and calls Step; plants override it with a loop that vectorises across particles.
  virtual void StepBatch(const double* s, const double* a, int count, double* s_next,
                         Rng& rng) const;

  /// Draws s_1 from the initial-state distribution eta.
  virtual void SampleInitialState(double* s, Rng& rng) const = 0;

  /// True when `s` is outside the plant's domain: a non-finite component (the default) or a
  /// plant-specific limit. A failure ends the episode with the reward's failure reward.
  virtual bool IsFailure(const double* s) const;

  /// IsFailure for `count` particles stored structure-of-arrays: failed[i] = 1 or 0. The
  /// default gathers each particle; plants override it with a loop that vectorises.
  virtual void IsFailureBatch(const double* s, int count, char* failed) const;
};

}  // namespace bps
