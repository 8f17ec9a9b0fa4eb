#include "filters/particle_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include <boost/random/normal_distribution.hpp>

#include "filters/mersenne_draws.h"

namespace bps {

namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

// log(sum(exp(values))) over the first `count` entries; -inf if all are -inf.
double LogSumExp(const double* values, int count) {
  double largest = kMinusInfinity;
  for (int i = 0; i < count; ++i) largest = std::max(largest, values[i]);
  if (largest == kMinusInfinity) return kMinusInfinity;
  double sum = 0.0;
  for (int i = 0; i < count; ++i) sum += std::exp(values[i] - largest);
  return largest + std::log(sum);
}

}  // namespace

double LogMeanExp(const std::vector<double>& values) {
  if (values.empty()) return kMinusInfinity;
  const int count = static_cast<int>(values.size());
  return LogSumExp(values.data(), count) - std::log(static_cast<double>(count));
}

bool ParticleFilterOptions::IsValid(std::string* error) const {
  std::ostringstream message;
  if (particles < 1) {
    message << "particles: must be >= 1, got " << particles;
  } else if (!(ess_threshold > 0.0 && ess_threshold <= 1.0)) {
    message << "ess_threshold: must be in (0, 1], got " << ess_threshold;
  } else {
    return true;
  }
  if (error != nullptr) *error = message.str();
  return false;
}

namespace {

const char* AbortReasonText(AbortReason reason) {
  switch (reason) {
    case AbortReason::kLinkLost: return "link lost";
    case AbortReason::kEmergencyStop: return "emergency stop";
    case AbortReason::kOperatorStop: return "operator stop";
    case AbortReason::kDeviceError: return "device error";
    case AbortReason::kNone: break;
  }
  return "unknown reason";
}

// Ordinary PMMH: every random number from the chain's generator, in the order the filter has
// always drawn them (the pinned outputs and every seed's chain depend on that order). The
// normals are StandardNormal's (Boost's ziggurat, stateless between calls), drawn inline
// through MersenneDraws (the same numbers, cheaper).
class DrawnNoise {
 public:
  explicit DrawnNoise(Rng& rng) : rng_(rng), draws_(rng) {}
  void InitialState(const Plant& plant, int, double* s) { plant.SampleInitialState(s, rng_); }
  void BeginStep(int) {}
  double Action(int, int) { return normal_(draws_); }
  void Resample(Resampling scheme, const std::vector<double>& weights, const std::vector<double>&,
                int, std::vector<int>& ancestors) {
    bps::Resample(scheme, weights, rng_, ancestors);
  }
  void Step(const Plant& plant, const double* s, const double* a, int count, double* s_next) {
    plant.StepBatch(s, a, count, s_next, rng_);
  }

 private:
  Rng& rng_;
  MersenneDraws draws_;
  boost::random::normal_distribution<double> normal_;
};

// Correlated PMMH: every random number read from the given normals u, in the layout that
// ParticleFilter::EstimateLogJ(theta, normals) documents, so the estimate is a function of u.
class GivenNoise {
 public:
  GivenNoise(const double* normals, int particles, int initial, int actions, int process)
      : normals_(normals), particles_(particles), initial_(initial), actions_(actions),
        process_(process) {}

  static int Dimension(int particles, int initial, int actions, int process, int horizon) {
    return particles * initial + horizon * StepBlock(particles, actions, process);
  }

  void InitialState(const Plant& plant, int i, double* s) {
    plant.InitialStateFromNormals(normals_ + static_cast<std::ptrdiff_t>(i) * initial_, s);
  }
  void BeginStep(int t) {
    step_ = normals_ + static_cast<std::ptrdiff_t>(particles_) * initial_ +
            static_cast<std::ptrdiff_t>(t - 1) * StepBlock(particles_, actions_, process_);
  }
  double Action(int j, int i) const { return step_[j * particles_ + i]; }
  // Sorted systematic resampling on the standardised state sum: each component centred and
  // scaled by its spread over the particles, so no unit dominates the order.
  void Resample(Resampling, const std::vector<double>& weights, const std::vector<double>& states,
                int state_dim, std::vector<int>& ancestors) {
    keys_.assign(particles_, 0.0);
    for (int k = 0; k < state_dim; ++k) {
      const double* row = states.data() + k * particles_;
      double mean = 0.0;
      for (int i = 0; i < particles_; ++i) mean += row[i];
      mean /= particles_;
      double square_sum = 0.0;
      for (int i = 0; i < particles_; ++i) square_sum += (row[i] - mean) * (row[i] - mean);
      if (!(square_sum > 0.0) || !std::isfinite(square_sum)) continue;  // constant or diverged
      const double inverse_sd = 1.0 / std::sqrt(square_sum / particles_);
      for (int i = 0; i < particles_; ++i) keys_[i] += (row[i] - mean) * inverse_sd;
    }
    const double uniform = StandardNormalCdf(step_[particles_ * (actions_ + process_)]);
    // Phi(z) is 1 in double precision for z > 8.3; systematic resampling wants [0, 1).
    ResampleSortedSystematic(weights, keys_, std::min(uniform, 0x1.fffffffffffffp-1), ancestors);
  }
  void Step(const Plant& plant, const double* s, const double* a, int count, double* s_next) {
    plant.StepBatchWithNoise(s, a, count, step_ + particles_ * actions_, s_next);
  }

 private:
  // One step's normals: exploration, process noise and, with N > 1, the resampling uniform's.
  static int StepBlock(int particles, int actions, int process) {
    return particles * (actions + process) + (particles > 1 ? 1 : 0);
  }

  const double* normals_;
  const double* step_ = nullptr;
  int particles_, initial_, actions_, process_;
  std::vector<double> keys_;
};

}  // namespace

EpisodeAbortedError::EpisodeAbortedError(AbortReason reason)
    : std::runtime_error(std::string("episode aborted: ") + AbortReasonText(reason)),
      reason_(reason) {}

ParticleFilter::ParticleFilter(const EpisodeModel& model, const ParticleFilterOptions& options)
    : model_(model), options_(options) {}

ParticleFilter::ParticleFilter(EpisodeSource& source, double kappa,
                               const ParticleFilterOptions& options)
    : options_(options) {
  if (!(kappa > 0.0) || !std::isfinite(kappa)) {
    throw std::invalid_argument("ParticleFilter: kappa must be a finite number > 0");
  }
  if (const EpisodeModel* model = source.simulated_model()) {
    model_ = *model;
    model_.kappa = kappa;
    return;
  }
  if (options_.particles != 1) {
    throw std::invalid_argument(
        "particles: a non-simulated episode source supports only N = 1 (Alg. 10/11), got " +
        std::to_string(options_.particles));
  }
  device_ = &source;
  device_kappa_ = kappa;
}

double ParticleFilter::EstimateLogJ(const double* theta, Rng& rng) {
  if (device_ != nullptr) {
    const LogTargetResult result = Estimate(theta, rng);
    if (result.aborted) throw EpisodeAbortedError(last_abort_reason_);
    return result.log_j_hat;
  }
  last_resample_count_ = 0;
  // One particle never resamples: the estimate is the single rollout's exp(kappa R) (Alg. 11).
  if (options_.particles == 1) {
    return model_.kappa * RunEpisode(model_, theta, rng).discounted_return;
  }
  DrawnNoise noise(rng);
  return EstimateWithParticles(theta, noise);
}

int ParticleFilter::noise_dimension() const {
  if (device_ != nullptr || model_.plant == nullptr) return -1;
  const Plant& plant = *model_.plant;
  const int initial = plant.initial_state_normals();
  if (initial < 0) return -1;
  return GivenNoise::Dimension(options_.particles, initial, plant.action_dim(),
                               plant.process_noise_normals(), model_.horizon);
}

double ParticleFilter::EstimateLogJ(const double* theta, const double* normals) {
  if (noise_dimension() < 0) {
    throw std::logic_error(
        "the correlated estimate needs a simulated plant that takes given normals");
  }
  last_resample_count_ = 0;
  if (options_.particles == 1) {
    return model_.kappa * RunEpisode(model_, theta, normals).discounted_return;
  }
  const Plant& plant = *model_.plant;
  GivenNoise noise(normals, options_.particles, plant.initial_state_normals(), plant.action_dim(),
                   plant.process_noise_normals());
  return EstimateWithParticles(theta, noise);
}

LogTargetResult ParticleFilter::Estimate(const double* theta, Rng& rng) {
  if (device_ == nullptr) return LogTargetResult{EstimateLogJ(theta, rng), false};
  last_resample_count_ = 0;
  const EpisodeOutcome outcome = device_->Run(theta, rng, nullptr);
  if (outcome.aborted()) {
    last_abort_reason_ = outcome.abort_reason;
    return LogTargetResult::Aborted();
  }
  return LogTargetResult{device_kappa_ * outcome.discounted_return, false};
}

AbortableLogTarget MakePmmhLogTarget(std::shared_ptr<ParticleFilter> filter) {
  if (!filter) throw std::invalid_argument("MakePmmhLogTarget: no filter");
  return [filter = std::move(filter)](const Eigen::VectorXd& theta, Rng& rng) {
    return filter->Estimate(theta.data(), rng);
  };
}

void ParticleFilter::GatherByAncestors(std::vector<double>& values, int components) {
  const int n_particles = options_.particles;
  scratch_.resize(values.size());
  for (int k = 0; k < components; ++k) {
    const double* source = values.data() + k * n_particles;
    double* target = scratch_.data() + k * n_particles;
    for (int m = 0; m < n_particles; ++m) target[m] = source[ancestors_[m]];
  }
  values.swap(scratch_);
}

template <class Noise>
double ParticleFilter::EstimateWithParticles(const double* theta, Noise& noise) {
  const Plant& plant = *model_.plant;
  const Policy& policy = *model_.policy;
  const Reward& reward = *model_.reward;
  const int n_particles = options_.particles;
  const int ds = plant.state_dim();
  const int da = plant.action_dim();
  const double sigma = policy.noise_sd();
  const double kappa = model_.kappa;
  const double failure_reward = reward.failure_reward();
  const bool ends_on_failure = reward.ends_on_failure();
  const bool always_resample = options_.ess_threshold >= 1.0;
  const bool check_region = reward.has_region();

  states_.resize(static_cast<std::size_t>(ds) * n_particles);
  next_states_.resize(states_.size());
  actions_.resize(static_cast<std::size_t>(da) * n_particles);
  one_state_.resize(ds);
  log_weights_.assign(n_particles, 0.0);
  normalised_weights_.resize(n_particles);
  frozen_.assign(n_particles, 0);
  failed_.resize(n_particles);
  rewards_.resize(n_particles);

  for (int i = 0; i < n_particles; ++i) {
    noise.InitialState(plant, i, one_state_.data());
    for (int k = 0; k < ds; ++k) states_[k * n_particles + i] = one_state_[k];
  }

  // log of the sum of the weights carried into this step; all weights are 1 after a
  // resampling, so it starts at log N.
  const double log_n = std::log(static_cast<double>(n_particles));
  double log_previous_sum = log_n;
  double log_estimate = 0.0;
  double discount = 1.0;  // gamma^(t-1)
  int frozen_count = 0;

  for (int t = 1; t <= model_.horizon; ++t) {
    noise.BeginStep(t);
    policy.MeanBatch(theta, states_.data(), n_particles, actions_.data());
    plant.IsFailureBatch(states_.data(), n_particles, failed_.data());
    if (check_region) {
      for (int i = 0; i < n_particles; ++i) {
        if (frozen_[i] || failed_[i]) continue;
        for (int k = 0; k < ds; ++k) one_state_[k] = states_[k * n_particles + i];
        failed_[i] = reward.IsOutsideRegion(one_state_.data()) ? 1 : 0;
      }
    }
    // Whether every particle acts this step (the common case, taken without per-particle
    // tests below).
    bool all_act = frozen_count == 0;
    if (all_act) {
      char any_failed = 0;
      for (int i = 0; i < n_particles; ++i) any_failed |= failed_[i];
      all_act = any_failed == 0;
    }
    // Exploration noise for the particles that act this step, in particle order.
    if (all_act) {
      for (int i = 0; i < n_particles; ++i) {
        for (int j = 0; j < da; ++j) actions_[j * n_particles + i] += sigma * noise.Action(j, i);
      }
    } else {
      for (int i = 0; i < n_particles; ++i) {
        if (frozen_[i] || failed_[i]) continue;
        for (int j = 0; j < da; ++j) actions_[j * n_particles + i] += sigma * noise.Action(j, i);
      }
    }
    // Rewards of all particles at once; those of frozen or failed ones are ignored below.
    reward.EvaluateBatch(states_.data(), ds, actions_.data(), da, n_particles, rewards_.data());
    // kappa gamma^(t-1), the potential's exponent per unit reward (the product is formed
    // first, as it always was, so the weights keep their bits).
    const double scale = kappa * discount;
    const double failure_increment = ends_on_failure ? 0.0 : scale * failure_reward;
    double largest = kMinusInfinity;
    if (all_act) {
      for (int i = 0; i < n_particles; ++i) {
        double r = rewards_[i];
        // A reward below the failure reward, or NaN (inf - inf from a diverging state), is a
        // failure, never a weight (Reward's contract, as in RunEpisode).
        if (!(r >= failure_reward)) [[unlikely]] {
          r = failure_reward;
          frozen_[i] = 1;
          ++frozen_count;
        }
        log_weights_[i] += scale * r;
        largest = std::max(largest, log_weights_[i]);
      }
    } else {
      for (int i = 0; i < n_particles; ++i) {
        if (frozen_[i]) {
          log_weights_[i] += failure_increment;
        } else {
          double r = failed_[i] ? failure_reward : rewards_[i];
          if (failed_[i] || !(r >= failure_reward)) {
            r = failure_reward;
            frozen_[i] = 1;
            ++frozen_count;
          }
          log_weights_[i] += scale * r;
        }
        largest = std::max(largest, log_weights_[i]);
      }
    }

    // log of the weight sum and the normalised weights, with one exp per particle.
    if (largest == kMinusInfinity) return kMinusInfinity;
    double sum = 0.0;
    for (int i = 0; i < n_particles; ++i) {
      normalised_weights_[i] = std::exp(log_weights_[i] - largest);
      sum += normalised_weights_[i];
    }
    const double log_sum = largest + std::log(sum);
    // The ratio of successive weight sums: with resampling at every step it is mean_i G_t^i.
    log_estimate += log_sum - log_previous_sum;
    discount *= model_.gamma;
    if (t == model_.horizon) break;

    // Every particle failed: the rest is deterministic (potential 1, or the failure reward of
    // each remaining step for a non-terminating reward).
    if (frozen_count == n_particles) {
      if (!ends_on_failure) {
        log_estimate += kappa * failure_reward * DiscountSum(model_.gamma, t + 1, model_.horizon);
      }
      return log_estimate;
    }

    const double inverse_sum = 1.0 / sum;
    for (double& w : normalised_weights_) w *= inverse_sum;
    bool resample = always_resample;
    if (!resample) {
      double sum_of_squares = 0.0;
      for (double w : normalised_weights_) sum_of_squares += w * w;
      resample = 1.0 / sum_of_squares < options_.ess_threshold * n_particles;
    }

    if (resample) {
      ++last_resample_count_;
      // Resample x_t = (s_t, a_t) as a whole: copies of one ancestor share its action and then
      // draw their own process noise in the step below.
      noise.Resample(options_.resampling, normalised_weights_, states_, ds, ancestors_);
      GatherByAncestors(states_, ds);
      GatherByAncestors(actions_, da);
      if (frozen_count > 0) {  // none frozen: none can be after
        frozen_count = 0;
        frozen_scratch_ = frozen_;
        for (int m = 0; m < n_particles; ++m) {
          frozen_[m] = frozen_scratch_[ancestors_[m]];
          frozen_count += frozen_[m];
        }
      }
      std::fill(log_weights_.begin(), log_weights_.end(), 0.0);
      log_previous_sum = log_n;
    } else {
      log_previous_sum = log_sum;
    }

    // Propagate every particle, then put the frozen ones back (their state stays put).
    noise.Step(plant, states_.data(), actions_.data(), n_particles, next_states_.data());
    if (frozen_count > 0) {
      for (int i = 0; i < n_particles; ++i) {
        if (!frozen_[i]) continue;
        for (int k = 0; k < ds; ++k) {
          next_states_[k * n_particles + i] = states_[k * n_particles + i];
        }
      }
    }
    states_.swap(next_states_);
  }
  return log_estimate;
}

AbortableLogTarget MakeCorrelatedPmmhLogTarget(std::shared_ptr<ParticleFilter> filter,
                                               std::shared_ptr<AuxiliaryNoise> noise) {
  if (!filter || !noise) throw std::invalid_argument("MakeCorrelatedPmmhLogTarget: no filter");
  const int dimension = filter->noise_dimension();
  if (dimension < 0) {
    throw std::invalid_argument(
        "rho: the correlated sampler needs a simulated plant that takes given normals");
  }
  return [filter = std::move(filter), noise = std::move(noise), dimension](
             const Eigen::VectorXd& theta, Rng& rng) {
    if (noise->current.empty()) {
      // The chain's initial state: u ~ N(0, I) from the chain's generator.
      noise->current.resize(dimension);
      for (double& value : noise->current) value = StandardNormal(rng);
      return LogTargetResult{filter->EstimateLogJ(theta.data(), noise->current.data()), false};
    }
    return LogTargetResult{filter->EstimateLogJ(theta.data(), noise->proposed.data()), false};
  };
}

}  // namespace bps
