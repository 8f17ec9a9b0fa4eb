#pragma once
/// The bootstrap particle filter of thesis Alg. 7: an unbiased, non-negative estimate J_hat of
/// J(theta) = E[exp(kappa R)], returned as log J_hat (log domain throughout, SPEC.md 6 item 5).
///
/// N particles over x_t = (s_t, a_t) move by the rollout model; particle i at step t carries the
/// potential G_t^i = exp(kappa gamma^(t-1) r_t^i). With resampling at every step before t = n,
/// log J_hat = sum_t log mean_i G_t^i. With ESS-triggered resampling the weights accumulate
/// between resamplings and the increment is log( sum_i w_{t-1}^i G_t^i / sum_i w_{t-1}^i ), the
/// ratio of successive weight means, which keeps the estimate unbiased. N = 1 is one rollout
/// (Alg. 11): log J_hat = kappa R.
///
/// A failed particle (SPEC.md 2) earns the failure reward, then stays frozen: with a terminating
/// reward it carries potential 1 afterwards (it is resampled away by its tiny weight unless all
/// particles failed), otherwise the failure reward every step.

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "filters/resampling.h"
#include "rollout/episode.h"
#include "rollout/episode_source.h"
#include "samplers/auxiliary_noise.h"
#include "samplers/log_target.h"

namespace bps {

struct ParticleFilterOptions {
  int particles = 100;  ///< N >= 1
  Resampling resampling = Resampling::kMultinomial;
  /// Resample when ESS < threshold * N; 1 (the default, Alg. 7) resamples at every step.
  /// In (0, 1].
  double ess_threshold = 1.0;

  /// False, with `error` naming the field and the allowed range, when an option is invalid.
  bool IsValid(std::string* error) const;
};

/// Thrown by EstimateLogJ when a device episode was aborted (Estimate reports it instead).
class EpisodeAbortedError : public std::runtime_error {
 public:
  explicit EpisodeAbortedError(AbortReason reason);
  AbortReason reason() const { return reason_; }

 private:
  AbortReason reason_;
};

/// Owns its workspace, so one filter object must not be used by two threads at once; the
/// model it points to may be shared.
class ParticleFilter {
 public:
  ParticleFilter(const EpisodeModel& model, const ParticleFilterOptions& options);
  /// Over an episode source with inverse temperature `kappa` (> 0; it replaces the simulated
  /// model's kappa). A simulated source runs its model as the constructor above does (same
  /// seed, same numbers); any other source needs options.particles == 1. The source must
  /// outlive the filter. Throws std::invalid_argument otherwise.
  ParticleFilter(EpisodeSource& source, double kappa, const ParticleFilterOptions& options);

  /// log J_hat(theta), finite unless every particle's return is -inf (a reward of -1e8 is
  /// finite). Draws everything from `rng`. Throws EpisodeAbortedError if a device episode was
  /// aborted (never for a simulated model).
  double EstimateLogJ(const double* theta, Rng& rng);
  /// The same, reporting an aborted device episode as LogTargetResult::aborted (the PMMH
  /// sampler's input; see MakePmmhLogTarget).
  LogTargetResult Estimate(const double* theta, Rng& rng);

  /// The correlated pseudo-marginal estimate (issue 12): log J_hat(theta, u), every random
  /// number taken from the noise_dimension() standard normals `normals` = u instead of a
  /// generator, so that the estimate is a fixed function of u, continuous almost everywhere.
  /// Layout of u: N blocks of initial_state_normals() (particle i's s_1), then per step t =
  /// 1..n a block of N * da exploration normals (component j of particle i at j * N + i),
  /// N * process_noise_normals() process normals (same layout) and, for N > 1, one normal
  /// whose CDF is the resampling uniform. With N > 1 it resamples by ResampleSortedSystematic
  /// on the particles' standardised state sum (the options' scheme is not used). N = 1 is
  /// the rollout RunEpisode(model, theta, normals), whose layout is this one's for N = 1.
  /// Throws std::logic_error when noise_dimension() < 0.
  double EstimateLogJ(const double* theta, const double* normals);
  /// How many normals EstimateLogJ(theta, normals) takes; -1 when the model cannot take given
  /// normals (a device source, or a plant whose initial_state_normals() is -1).
  int noise_dimension() const;

  /// How many resampling steps the last estimate used (for tests and diagnostics).
  int last_resample_count() const { return last_resample_count_; }

  const ParticleFilterOptions& options() const { return options_; }

 private:
  // The particle loop, drawing its random numbers from `noise` (a generator or given normals;
  // particle_filter.cpp defines both).
  template <class Noise>
  double EstimateWithParticles(const double* theta, Noise& noise);
  // values[k * N + m] = values[k * N + ancestors_[m]] for each of `components` rows.
  void GatherByAncestors(std::vector<double>& values, int components);

  EpisodeModel model_;
  EpisodeSource* device_ = nullptr;  // a non-simulated source (N = 1), else null
  double device_kappa_ = 1.0;
  AbortReason last_abort_reason_ = AbortReason::kNone;
  ParticleFilterOptions options_;
  int last_resample_count_ = 0;
  // Workspace, structure-of-arrays (component k of particle i at [k * N + i]).
  std::vector<double> states_, next_states_, actions_, rewards_, one_state_;
  std::vector<double> log_weights_, normalised_weights_, scratch_;
  std::vector<char> frozen_, frozen_scratch_, failed_;
  std::vector<int> ancestors_;
};

/// The PMMH log-target over `filter` (shared: the callback owns it, so the sampler is
/// self-contained); aborted device episodes reach the sampler as aborted estimates.
AbortableLogTarget MakePmmhLogTarget(std::shared_ptr<ParticleFilter> filter);

/// The correlated PMMH log-target: EstimateLogJ(theta, u') with u' = noise->proposed; on the
/// first call (the chain's initial state, nothing proposed yet) it draws u from `rng` into
/// noise->current and estimates with that. Needs filter->noise_dimension() >= 0.
AbortableLogTarget MakeCorrelatedPmmhLogTarget(std::shared_ptr<ParticleFilter> filter,
                                               std::shared_ptr<AuxiliaryNoise> noise);

/// log(mean(exp(values))) without overflow; -inf if every value is -inf.
double LogMeanExp(const std::vector<double>& values);

}  // namespace bps
