#pragma once
/// The tempered SMC sampler over theta (samplers/tempered_smc.h, issue 13) in an experiment
/// file: "algorithm": {"type": "smc_tempered", "population", "particles", "resampling",
/// "ess_threshold", "target_ess", "schedule", "final_beta", "moves", "proposal_scale",
/// "rho", "stages", "prior_mean", "prior_cov"}.
///   population      M >= 2 theta-particles (default 500)
///   particles       N >= 1 particles of each particle filter estimate (default 1, thesis 5.2);
///                   "resampling" and "ess_threshold" are the filter's, as for PMMH
///   target_ess      the conditional ESS fraction each stage keeps, in (0, 1) (default 0.5)
///   schedule        optional: fixed temperatures, strictly increasing, the last = final_beta
///   final_beta      (0, 1] (default 1: the posterior, so kappa keeps its meaning)
///   moves           K >= 1 pseudo-marginal MH moves per particle and stage (default 5)
///   proposal_scale  c >= 0 of the random walk c^2 Sigma_hat; 0 (default) 2.38 / sqrt(d)
///   rho             [0, 1): > 0 correlated moves (each particle carries its estimator's
///                   normals); needs a simulated plant (default 0)
///   stages          at most this many stages after the initial one (default 100): what
///                   `--iterations` sets. A run that reaches it before final_beta stops there,
///                   done, and says so (its sample targets mu J^beta, not the posterior)
///   prior_mean, prior_cov  the prior N(m_mu, Sigma_mu) the population starts from (default
///                   N(0, 1000 I), as PMMH's)
/// One iteration is one stage: M K N rollouts (the initial population M N more).

#include <vector>

#include <Eigen/Core>

#include "filters/particle_filter.h"
#include "samplers/tempered_smc.h"

namespace bps {

class AlgorithmType;
const AlgorithmType& SmcTemperedAlgorithmType();

struct SmcTemperedSpec {
  /// The sampler's options; smc.max_stages is not the file's "stages" (the runner stops at
  /// max_stages itself, so it is set above it).
  TemperedSmcOptions smc;
  ParticleFilterOptions filter;
  int max_stages = 100;  ///< "stages"
};

}  // namespace bps
