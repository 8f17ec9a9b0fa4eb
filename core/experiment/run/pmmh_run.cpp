#include "experiment/run/pmmh_run.h"

#include <memory>

#include "experiment/types/algorithms/pmmh_type.h"
#include "filters/particle_filter.h"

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
  auto filter = std::make_shared<ParticleFilter>(model.episode(), spec.filter);
  LogTarget log_target = [filter](const Eigen::VectorXd& theta, Rng& rng) {
    return filter->EstimateLogJ(theta.data(), rng);
  };
  return std::make_unique<MetropolisHastings>(spec.mh, std::move(log_target),
                                              seed_override.value_or(experiment.seed));
}

}  // namespace bps
