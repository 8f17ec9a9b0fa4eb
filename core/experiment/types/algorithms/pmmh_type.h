#pragma once
/// Pseudo-marginal Metropolis-Hastings in an experiment file (Alg. 6 with the particle filter of
/// Alg. 7; with one particle the hardware-style Alg. 10/11): "algorithm": {"type": "pmmh",
/// "iterations", "particles", "resampling", "ess_threshold", "proposal_cov", "prior_mean",
/// "prior_cov", "initial_theta"}. Defaults: 5000 iterations, 1 particle (thesis 5.2), multinomial
/// resampling at every step (ess_threshold 1), prior N(0, 1000 I), initial theta 0; Sigma_q
/// the plant's default for the policy (PlantType::DefaultProposalCov), required without one.

#include "filters/particle_filter.h"
#include "samplers/metropolis_hastings.h"

namespace bps {

class AlgorithmType;
const AlgorithmType& PmmhAlgorithmType();

struct PmmhSpec {
  MetropolisHastingsOptions mh;
  ParticleFilterOptions filter;
};

}  // namespace bps
