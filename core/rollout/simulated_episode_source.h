#pragma once
/// The simulator as an EpisodeSource: today's EpisodeModel behind the interface every learner
/// takes. It never aborts. Same seed, same numbers as the free functions it wraps:
///  - a learning episode without a recording is RunEpisode, bit for bit;
///  - with a recording, or a noise-free or fixed-start request, it is SimulateEpisode, and the
///    outcome's return is the trajectory's (equal to RunEpisode's except, after a
///    non-terminating failure, in the last bits: see GradientEpisode::discounted_return).

#include "rollout/episode.h"
#include "rollout/episode_source.h"

namespace bps {

class SimulatedEpisodeSource final : public EpisodeSource {
 public:
  /// The model's plant, policy and reward must outlive this; they are not copied.
  explicit SimulatedEpisodeSource(const EpisodeModel& model);

  double gamma() const override { return model_.gamma; }
  int horizon() const override { return model_.horizon; }
  const Policy& policy() const override { return *model_.policy; }
  const EpisodeModel* simulated_model() const override { return &model_; }

 private:
  EpisodeOutcome DoRun(const double* theta, const EpisodeRequest& request, Rng& rng,
                       Trajectory* recording) override;

  EpisodeModel model_;
};

}  // namespace bps
