#include "experiment/run/pmmh_run.h"

#include <memory>

#include "experiment/types/algorithms/pmmh_type.h"
#include "filters/particle_filter.h"
#include "samplers/adaptive_metropolis.h"
#include "samplers/gaussian_random_walk.h"

namespace bps {

std::unique_ptr<MetropolisHastings> MakePmmhSampler(const ExperimentModel& model,
                                                    std::optional<std::uint64_t> seed_override) {
  const Experiment& experiment = model.experiment();
  if (!experiment.algorithm.Holds<PmmhSpec>()) {
    throw ExperimentError("algorithm.type", "'" + experiment.algorithm.type() + "' is not pmmh");
  }
  const PmmhSpec& spec = experiment.algorithm.As<PmmhSpec>();
  // The filter owns mutable workspace; the sampler's callback owns the filter, so the sampler
  // (one chain, one thread) is self-contained apart from the shared immutable model.
  // The estimate runs the model's episode source: simulated particles, or one run on a device
  // (N = 1, Alg. 10/11) whose abort leaves the chain where it is.
  auto filter =
      std::make_shared<ParticleFilter>(model.episode_source(), experiment.kappa, spec.filter);
  // Adaptive MCMC is the same sampler with another proposal (Alg. 8 from Sigma_q).
  std::unique_ptr<Proposal> proposal;
  if (spec.adaptive) {
    proposal = std::make_unique<AdaptiveMetropolis>(spec.mh.proposal_cov, *spec.adaptive);
  } else {
    proposal = std::make_unique<GaussianRandomWalk>(spec.mh.proposal_cov);
  }
  return std::make_unique<MetropolisHastings>(spec.mh, MakePmmhLogTarget(std::move(filter)),
                                              std::move(proposal),
                                              seed_override.value_or(experiment.seed));
}

}  // namespace bps
