#pragma once
/// The Metropolis-Hastings proposal as a strategy. MetropolisHastings draws theta' through
/// Propose, adds LogRatio to the acceptance ratio for asymmetric kernels, and reports each
/// iteration's result to Observe, so adaptive proposals (Robbins-Monro adaptation of scale and
/// covariance) and correlated pseudo-marginal proposals fit without changing the sampler.
///
/// A proposal belongs to one chain (it may keep adaptation state) and draws only from the
/// chain's generator, so a chain stays reproducible from its seed.

#include <string>

#include <Eigen/Core>

#include "rollout/random.h"

namespace bps {

/// What the sampler tells the proposal after an iteration.
struct IterationInfo {
  int chain = 0;      ///< the chain's index (MetropolisHastingsOptions::chain)
  int iteration = 0;  ///< 1-based iteration just finished
  const Eigen::VectorXd& current;   ///< the state the proposal was made from
  const Eigen::VectorXd& proposed;  ///< theta'
  /// log of the MH ratio before min(1, .): target, prior and LogRatio terms; NaN when aborted.
  double log_acceptance_ratio = 0.0;
  bool accepted = false;
  /// The estimate at theta' was aborted: no decision was made and the state was kept. Adaptive
  /// schemes should not count it as a rejection.
  bool aborted = false;
};

class Proposal {
 public:
  virtual ~Proposal() = default;

  /// Called by MetropolisHastings::Initialize with theta^(0): resets any adaptation state so a
  /// restarted chain starts afresh. The default does nothing.
  virtual void Reset(const Eigen::VectorXd& initial_theta);

  /// Draws theta' ~ q(. | current) into `proposed` (resized to current's size). Non-const:
  /// an adaptive or correlated proposal may keep state between calls.
  virtual void Propose(const Eigen::VectorXd& current, Rng& rng, Eigen::VectorXd* proposed) = 0;

  /// True when q(x | y) = q(y | x), so LogRatio is 0 and the sampler skips the call (keeping the
  /// symmetric chain's arithmetic exactly as it was before proposals were pluggable).
  virtual bool is_symmetric() const = 0;

  /// log q(current | proposed) - log q(proposed | current), the Hastings correction added to
  /// the log acceptance ratio. Only called when !is_symmetric(). The default returns 0.
  virtual double LogRatio(const Eigen::VectorXd& current, const Eigen::VectorXd& proposed) const;

  /// After every iteration (accepted, rejected or aborted). The default does nothing.
  virtual void Observe(const IterationInfo& info);

  /// The proposal's state (adaptation, correlated noise) as text, for a checkpoint; a stateless
  /// proposal returns "" (the default).
  virtual std::string SaveState() const;
  /// Restores a SaveState() text. The default accepts only "" and throws
  /// std::invalid_argument otherwise.
  virtual void RestoreState(const std::string& state);
};

}  // namespace bps
