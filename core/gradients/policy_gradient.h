#pragma once
/// Policy-gradient learning (thesis 3.2): each Step() collects one batch of episodes at the
/// current theta, estimates the gradient of E[R] (REINFORCE, GPOMDP or eNAC) and moves theta
/// uphill, theta += alpha g, with a fixed learning rate alpha or the normalised step
/// alpha = sqrt(eps / g^T g) (SPEC.md 6). Steppable and stoppable like the samplers, and
/// reproducible from its seed. Nothing here knows which plant runs.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gradients/episode_batch.h"
#include "gradients/gradient_estimators.h"
#include "rollout/episode.h"
#include "rollout/episode_source.h"
#include "rollout/random.h"

namespace bps {

enum class StepRule { kFixed, kNormalised };

struct PolicyGradientOptions {
  GradientMethod method = GradientMethod::kEnac;
  Baseline baseline = Baseline::kOptimal;
  int iterations = 500;           ///< batches (thesis 5.2: 500)
  int episodes = 100;             ///< episodes per batch (thesis 5.2: 100), >= 1
  StepRule step_rule = StepRule::kNormalised;
  double learning_rate = 0.01;    ///< alpha for kFixed, finite and > 0 (unused otherwise)
  double eps = 0.01;              ///< for kNormalised: alpha = sqrt(eps / g^T g), finite, > 0
  Eigen::VectorXd initial_theta;  ///< d

  /// False, with `error` naming the field and the allowed range, when an option is invalid,
  /// e.g. "episodes: must be >= 1, got 0". Checks method, baseline, step_rule (known values),
  /// iterations, episodes, the step rule's own field (learning_rate for kFixed, eps for
  /// kNormalised; the unused one is not checked), initial_theta (non-empty, finite); the size
  /// of initial_theta against the policy is checked by the PolicyGradient constructor.
  bool IsValid(std::string* error) const;
};

/// One iteration's record (a row of learning.csv). There is no iteration 0: history() holds one
/// record per Step(), and the initial theta is the theta of iteration 1.
struct GradientIterate {
  int iteration = 0;             ///< 1-based: the Step() that produced this record
  Eigen::VectorXd theta;         ///< theta used for this iteration's batch (before the update)
  double average_return = 0.0;   ///< mean R over the batch at that theta
  Eigen::VectorXd gradient;      ///< the estimate, as computed (may be non-finite if skipped)
  double step_size = 0.0;        ///< alpha used; 0 when the update was skipped or g = 0
  bool skipped = false;          ///< the update was skipped: non-finite g or non-finite new theta
  /// Episodes of this batch aborted by a device (left out of the estimate; 0 for a simulator).
  /// When all were, average_return and gradient are NaN and the update is skipped.
  int aborted_episodes = 0;
};

/// theta += alpha g with alpha = sqrt(eps / g^T g) (normalised) or the learning rate (fixed).
/// A zero gradient gives alpha = 0. A non-finite g (a diverging rollout), or an update whose
/// result is not finite, is not applied: theta stays, alpha = 0, the iterate is marked skipped.
class PolicyGradient {
 public:
  /// Options must be valid and initial_theta's size the policy's parameter_dim(), and the
  /// policy's noise_sd() > 0; throws std::invalid_argument otherwise (with IsValid's message).
  /// The model's objects must outlive this. The generator is seeded with `seed`.
  PolicyGradient(const EpisodeModel& model, PolicyGradientOptions options, std::uint64_t seed);
  /// Learning from an episode source: a simulated one runs exactly as the constructor above on
  /// its model (same seed, same history); any other (a device) through
  /// CollectEpisodes(EpisodeSource&, ...), its aborted episodes left out of each batch. The
  /// source must outlive this.
  PolicyGradient(EpisodeSource& source, PolicyGradientOptions options, std::uint64_t seed);

  /// Starts (or restarts) the run: theta = initial_theta, empty history, the generator reseeded,
  /// so a restarted run repeats the first one exactly. Records nothing. Call before Step().
  void Initialize();
  /// One batch of `episodes` episodes at the current theta with this object's generator, the
  /// estimate, the record, then the update. Requires Initialize() and !done().
  const GradientIterate& Step();
  bool done() const;

  int iterations_done() const { return static_cast<int>(history_.size()); }
  const std::vector<GradientIterate>& history() const { return history_; }
  /// The current parameter (after the last update).
  const Eigen::VectorXd& theta() const { return theta_; }
  const PolicyGradientOptions& options() const { return options_; }
  /// Steps whose update was skipped (non-finite gradient or result), since Initialize().
  int skipped_updates() const { return skipped_updates_; }

 private:
  // Checks the options against the policy and horizon in model_.
  void Validate() const;

  EpisodeModel model_;       // for a device: only policy, horizon and gamma are set
  EpisodeSource* device_ = nullptr;  // a non-simulated source, else null
  PolicyGradientOptions options_;
  std::uint64_t seed_;
  Rng rng_;
  Eigen::VectorXd theta_;
  std::vector<GradientIterate> history_;
  std::vector<GradientEpisode> batch_;  // reused from Step to Step: no allocation per batch
  int skipped_updates_ = 0;
  bool initialized_ = false;
};

}  // namespace bps
