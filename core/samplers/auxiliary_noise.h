#pragma once
/// The auxiliary random numbers of a correlated pseudo-marginal chain (Deligiannidis, Doucet and
/// Pitt 2018; issue 12): the estimator's every random number as a vector u of standard
/// normals, so that log J_hat(theta, u) is a fixed function and the chain runs on (theta, u).
/// Shared by the chain's proposal (samplers/correlated_noise_proposal.h), which moves u, and its
/// log-target (MakeCorrelatedPmmhLogTarget in filters/particle_filter.h), which reads it; both
/// belong to one chain and one thread.

#include <vector>

namespace bps {

struct AuxiliaryNoise {
  /// u of the chain's current state; empty until the log-target's first call draws it.
  std::vector<double> current;
  /// u' of the pending proposal, written by the proposal before the target is evaluated.
  std::vector<double> proposed;
};

}  // namespace bps
