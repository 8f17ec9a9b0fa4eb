#include "filters/particle_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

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
  return EstimateWithParticles(theta, rng);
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

double ParticleFilter::EstimateWithParticles(const double* theta, Rng& rng) {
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
    plant.SampleInitialState(one_state_.data(), rng);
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
    policy.MeanBatch(theta, states_.data(), n_particles, actions_.data());
    plant.IsFailureBatch(states_.data(), n_particles, failed_.data());
    if (check_region) {
      for (int i = 0; i < n_particles; ++i) {
        if (frozen_[i] || failed_[i]) continue;
        for (int k = 0; k < ds; ++k) one_state_[k] = states_[k * n_particles + i];
        failed_[i] = reward.IsOutsideRegion(one_state_.data()) ? 1 : 0;
      }
    }
    // Exploration noise for the particles that act this step, in particle order.
    for (int i = 0; i < n_particles; ++i) {
      if (frozen_[i] || failed_[i]) continue;
      for (int j = 0; j < da; ++j) actions_[j * n_particles + i] += sigma * StandardNormal(rng);
    }
    // Rewards of all particles at once; those of frozen or failed ones are ignored below.
    reward.EvaluateBatch(states_.data(), ds, actions_.data(), da, n_particles, rewards_.data());
    const double failure_increment = ends_on_failure ? 0.0 : kappa * discount * failure_reward;
    for (int i = 0; i < n_particles; ++i) {
      if (frozen_[i]) {
        log_weights_[i] += failure_increment;
        continue;
      }
      double r = failed_[i] ? failure_reward : rewards_[i];
      // A reward below the failure reward, or NaN (inf - inf from a diverging state), is a
      // failure, never a weight (Reward's contract, as in RunEpisode).
      if (failed_[i] || !(r >= failure_reward)) {
        r = failure_reward;
        frozen_[i] = 1;
        ++frozen_count;
      }
      log_weights_[i] += kappa * discount * r;
    }

    // log of the weight sum and the normalised weights, with one exp per particle.
    double largest = kMinusInfinity;
    for (int i = 0; i < n_particles; ++i) largest = std::max(largest, log_weights_[i]);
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
      Resample(options_.resampling, normalised_weights_, rng, ancestors_);
      GatherByAncestors(states_, ds);
      GatherByAncestors(actions_, da);
      frozen_count = 0;
      frozen_scratch_ = frozen_;
      for (int m = 0; m < n_particles; ++m) {
        frozen_[m] = frozen_scratch_[ancestors_[m]];
        frozen_count += frozen_[m];
      }
      std::fill(log_weights_.begin(), log_weights_.end(), 0.0);
      log_previous_sum = log_n;
    } else {
      log_previous_sum = log_sum;
    }

    // Propagate every particle, then put the frozen ones back (their state stays put).
    plant.StepBatch(states_.data(), actions_.data(), n_particles, next_states_.data(), rng);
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

}  // namespace bps
