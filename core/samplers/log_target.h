#pragma once
/// The log-target of a Metropolis-Hastings chain: log J(theta) exact, or the log of an unbiased
/// estimate of it (pseudo-marginal MH, thesis Alg. 6 / 10), which may also come back aborted
/// when it was to be measured on a device and the episode was stopped (rollout/episode_source.h).

#include <functional>

#include <Eigen/Core>

#include "rollout/random.h"

namespace bps {

/// log J(theta) or log of an unbiased estimate of it; may draw from `rng`. May return -inf
/// (then the proposal is rejected) but must not return NaN (treated as -inf and counted).
using LogTarget = std::function<double(const Eigen::VectorXd& theta, Rng& rng)>;

/// One evaluation of the log-target that may have been aborted.
struct LogTargetResult {
  double log_j_hat = 0.0;  ///< as LogTarget's value; ignored when aborted
  bool aborted = false;    ///< no estimate (link lost, e-stop, operator stop)

  static LogTargetResult Aborted() { return {0.0, true}; }
};

/// A log-target that may abort. An aborted evaluation makes the sampler keep its state without
/// an accept/reject decision.
using AbortableLogTarget = std::function<LogTargetResult(const Eigen::VectorXd& theta, Rng& rng)>;

}  // namespace bps
