#include "experiment/run/pmmh_run.h"

#include <memory>

#include <Eigen/Cholesky>

#include "experiment/types/algorithms/pmmh_type.h"
#include "filters/particle_filter.h"
#include "rollout/random.h"
#include "samplers/adaptive_metropolis.h"
#include "samplers/correlated_noise_proposal.h"
#include "samplers/gaussian_random_walk.h"

namespace bps {

namespace {

const PmmhSpec& SpecOf(const ExperimentModel& model) {
  const Experiment& experiment = model.experiment();
  if (!experiment.algorithm.Holds<PmmhSpec>()) {
    throw ExperimentError("algorithm.type", "'" + experiment.algorithm.type() + "' is not pmmh");
  }
  return experiment.algorithm.As<PmmhSpec>();
}

}  // namespace


std::uint64_t PmmhChainSeed(std::uint64_t seed, int chain) {
  return chain == 0 ? seed : SplitMix64(seed + static_cast<std::uint64_t>(chain));
}

Eigen::VectorXd PmmhChainStart(const ExperimentModel& model, std::uint64_t seed, int chain) {
  const PmmhSpec& spec = SpecOf(model);
  if (spec.initial_thetas) return spec.initial_thetas->row(chain).transpose();
  if (chain == 0) return spec.mh.initial_theta;
  Rng rng(SplitMix64(PmmhChainSeed(seed, chain)));
  Eigen::VectorXd z(spec.mh.prior_mean.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = StandardNormal(rng);
  const Eigen::MatrixXd lower = spec.mh.prior_cov.llt().matrixL();
  return spec.mh.prior_mean + lower * z;
}

std::unique_ptr<MetropolisHastings> MakePmmhChain(const ExperimentModel& model, std::uint64_t seed,
                                                  int chain) {
  const PmmhSpec& spec = SpecOf(model);
  const Experiment& experiment = model.experiment();
  // The filter owns mutable workspace; the sampler's callback owns the filter, so the sampler
  // (one chain, one thread) is self-contained apart from the shared immutable model.
  // The estimate runs the model's episode source: simulated particles, or one run on a device
  // (N = 1, Alg. 10/11) whose abort leaves the chain where it is.
  auto filter =
      std::make_shared<ParticleFilter>(model.episode_source(), experiment.kappa, spec.filter);
  // Adaptive MCMC is the same sampler with another proposal (Alg. 8 from Sigma_q); each chain
  // adapts its own.
  std::unique_ptr<Proposal> proposal;
  if (spec.adaptive) {
    proposal = std::make_unique<AdaptiveMetropolis>(spec.mh.proposal_cov, *spec.adaptive);
  } else {
    proposal = std::make_unique<GaussianRandomWalk>(spec.mh.proposal_cov);
  }
  MetropolisHastingsOptions options = spec.mh;
  options.chain = chain;
  options.initial_theta = PmmhChainStart(model, seed, chain);
  AbortableLogTarget log_target;
  if (spec.rho > 0.0) {
    // Correlated PMMH: the same proposal of theta, wrapped to move the estimator's normals u
    // with it; the target estimates at the proposed u.
    if (filter->noise_dimension() < 0) {
      throw ExperimentError("algorithm.rho",
                            "the correlated sampler (rho > 0) needs a simulated plant; this run's "
                            "estimates come from a device, whose random numbers cannot be given");
    }
    auto noise = std::make_shared<AuxiliaryNoise>();
    proposal = std::make_unique<CorrelatedNoiseProposal>(std::move(proposal), noise, spec.rho);
    log_target = MakeCorrelatedPmmhLogTarget(std::move(filter), std::move(noise));
  } else {
    log_target = MakePmmhLogTarget(std::move(filter));
  }
  return std::make_unique<MetropolisHastings>(options, std::move(log_target), std::move(proposal),
                                              PmmhChainSeed(seed, chain));
}

std::unique_ptr<MetropolisHastings> MakePmmhSampler(const ExperimentModel& model,
                                                    std::optional<std::uint64_t> seed_override) {
  return MakePmmhChain(model, seed_override.value_or(model.experiment().seed), 0);
}

}  // namespace bps
