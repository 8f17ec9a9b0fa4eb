#pragma once
/// Pseudo-marginal Metropolis-Hastings in an experiment file (Alg. 6 with the particle filter of
/// Alg. 7; with one particle the hardware-style Alg. 10/11): "algorithm": {"type": "pmmh",
/// "iterations", "particles", "resampling", "ess_threshold", "proposal_cov", "prior_mean",
/// "prior_cov", "initial_theta", "chains", "initial_thetas"}. Defaults: 5000 iterations, 1
/// particle (thesis 5.2), multinomial resampling at every step (ess_threshold 1), prior
/// N(0, 1000 I), initial theta 0; Sigma_q the plant's default for the policy
/// (PlantType::DefaultProposalCov), required without one.
///
/// "chains": K >= 1 independent chains of the same sampler (issue 12), run in parallel by
/// PmmhRunner; a file without the key reads as 4 (the shipped presets say 1: the thesis' single
/// chain). "initial_thetas" (optional): K rows of d, chain k's start; without it chain 0 starts
/// at "initial_theta" and chains k >= 1 at a draw from the prior (overdispersed starts).
///
/// With "adaptive": true the proposal is adaptive MCMC (thesis Alg. 8) instead of the fixed
/// random walk, and the keys "pre_run", "target_acceptance", "step_exponent", "initial_scale",
/// "jitter", "freeze_after" are allowed (pmmh_adaptive_fields.h gives their defaults and
/// ranges); "proposal_cov" is then the pre-run's Sigma_q. Everything else, the estimator of
/// log J included, is the same sampler.
///
/// "rho" in [0, 1) (default 0): with rho > 0 the chain is correlated pseudo-marginal MH
/// (samplers/correlated_noise_proposal.h): the estimator's random numbers become a vector u of
/// standard normals that moves with theta by u' = rho u + sqrt(1 - rho^2) eps. 0 is ordinary
/// PMMH, number for number. It combines with "adaptive" and with several chains; it needs a
/// simulated plant (not a device).

#include <optional>

#include "filters/particle_filter.h"
#include "samplers/adaptive_metropolis.h"
#include "samplers/metropolis_hastings.h"

namespace bps {

class AlgorithmType;
const AlgorithmType& PmmhAlgorithmType();

struct PmmhSpec {
  MetropolisHastingsOptions mh;  ///< mh.proposal_cov: Sigma_q (adaptive: the pre-run's)
  ParticleFilterOptions filter;
  /// Set: adaptive MCMC with these options ("adaptive": true); nullopt: plain PMMH.
  std::optional<AdaptiveMetropolisOptions> adaptive;
  /// Correlation of the auxiliary normals between proposals; 0: ordinary PMMH.
  double rho = 0.0;
  /// Independent chains, >= 1. 1 here (code that builds a spec keeps the single chain); a file
  /// without "chains" reads as kDefaultChains.
  int chains = 1;
  /// Set: chain k starts at row k (chains x d); unset: see the file comment.
  std::optional<Eigen::MatrixXd> initial_thetas;
};

/// What a PMMH section without "chains" reads as (issue 12: several chains for new files).
inline constexpr int kDefaultChains = 4;

/// The file's defaults for an adaptive section of a d-parameter policy: the struct's defaults
/// with initial_scale resolved to 2.38^2 / d (what a file without "initial_scale" reads as).
AdaptiveMetropolisOptions DefaultAdaptiveOptions(int dimension);

}  // namespace bps
