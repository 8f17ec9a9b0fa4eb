#include "rollout/simulated_episode_source.h"

#include <stdexcept>
#include <utility>

namespace bps {

SimulatedEpisodeSource::SimulatedEpisodeSource(const EpisodeModel& model) : model_(model) {
  if (model_.plant == nullptr || model_.policy == nullptr || model_.reward == nullptr) {
    throw std::invalid_argument(
        "SimulatedEpisodeSource: the model needs a plant, a policy and a reward");
  }
}

EpisodeOutcome SimulatedEpisodeSource::DoRun(const double* theta, const EpisodeRequest& request,
                                             Rng& rng, Trajectory* recording) {
  if (recording == nullptr && !request.noise_free && request.initial_state == nullptr) {
    // The hot path of every N = 1 estimate: no time series kept.
    const EpisodeReturn result = RunEpisode(model_, theta, rng);
    return EpisodeOutcome::FromReturn(result.discounted_return, result.failed_at);
  }
  SimulateOptions options;
  options.noise_free = request.noise_free;
  options.initial_state = request.initial_state;
  Trajectory trajectory = SimulateEpisode(model_, theta, rng, options);
  const EpisodeOutcome outcome =
      EpisodeOutcome::FromReturn(trajectory.discounted_return, trajectory.failed_at);
  if (recording != nullptr) *recording = std::move(trajectory);
  return outcome;
}

}  // namespace bps
