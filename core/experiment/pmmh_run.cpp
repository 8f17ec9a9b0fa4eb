#include "experiment/pmmh_run.h"

#include <memory>

#include "filters/particle_filter.h"

namespace bps {

std::unique_ptr<MetropolisHastings> MakePmmhSampler(const ExperimentModel& model,
                                                    std::optional<std::uint64_t> seed_override) {
  const Experiment& experiment = model.experiment();
  if (!experiment.algorithm.is_pmmh()) {
    throw ExperimentError("algorithm.type", "'" + experiment.algorithm.type + "' is not pmmh");
  }
  // The filter owns mutable workspace; the sampler's callback owns the filter, so the sampler
  // (one chain, one thread) is self-contained apart from the shared immutable model.
  auto filter = std::make_shared<ParticleFilter>(model.episode(), experiment.algorithm.filter);
  LogTarget log_target = [filter](const Eigen::VectorXd& theta, Rng& rng) {
    return filter->EstimateLogJ(theta.data(), rng);
  };
  return std::make_unique<MetropolisHastings>(experiment.algorithm.mh, std::move(log_target),
                                              seed_override.value_or(experiment.seed));
}

}  // namespace bps
