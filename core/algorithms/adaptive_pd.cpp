#include "algorithms/adaptive_pd.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace bps {

namespace {

template <typename T>
bool Fail(std::string* error, const char* field, const char* rule, T value) {
  if (error != nullptr) {
    std::ostringstream message;
    message << field << ": must be " << rule << ", got " << value;
    *error = message.str();
  }
  return false;
}

bool PositiveFinite(double value) { return std::isfinite(value) && value > 0.0; }
bool NonNegativeFinite(double value) { return std::isfinite(value) && value >= 0.0; }

}  // namespace

bool AdaptivePdOptions::IsValid(std::string* error) const {
  if (!PositiveFinite(eta)) return Fail(error, "eta", "a finite number > 0", eta);
  if (!PositiveFinite(error_unit)) {
    return Fail(error, "error_unit", "a finite number > 0 (m)", error_unit);
  }
  if (!NonNegativeFinite(epsilon)) return Fail(error, "epsilon", "a finite number >= 0", epsilon);
  if (!NonNegativeFinite(delta)) return Fail(error, "delta", "a finite number >= 0", delta);
  if (max_iterations < 1) return Fail(error, "max_iterations", "an integer >= 1", max_iterations);
  if (!std::isfinite(gain_floor)) return Fail(error, "gain_floor", "a finite number", gain_floor);
  if (initial_theta.size() != 4) {
    return Fail(error, "initial_theta", "4 gains (kp_x, kp_y, kd_x, kd_y)",
                std::to_string(initial_theta.size()) + " values");
  }
  for (int k = 0; k < 4; ++k) {
    if (!(std::isfinite(initial_theta[k]) && initial_theta[k] >= gain_floor)) {
      std::ostringstream rule;
      rule << "finite and >= gain_floor (" << gain_floor << ")";
      const std::string field = "initial_theta[" + std::to_string(k) + "]";
      return Fail(error, field.c_str(), rule.str().c_str(), initial_theta[k]);
    }
  }
  return true;
}

std::string AdaptivePdStopName(AdaptivePdStop stop) {
  switch (stop) {
    case AdaptivePdStop::kRunning: return "running";
    case AdaptivePdStop::kCostSettled: return "cost settled";
    case AdaptivePdStop::kErrorSettled: return "error settled";
    case AdaptivePdStop::kMaxIterations: return "max iterations";
    case AdaptivePdStop::kFailed: return "failed";
  }
  return "unknown";
}

AdaptivePd::AdaptivePd(const EpisodeModel& model, AdaptivePdOptions options, std::uint64_t seed)
    : model_(model),
      policy_(dynamic_cast<const TaskSpacePdPolicy*>(model.policy)),
      options_(std::move(options)),
      seed_(seed),
      rng_(seed) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument("AdaptivePdOptions: " + error);
  if (model_.plant == nullptr || model_.reward == nullptr || model_.policy == nullptr) {
    throw std::invalid_argument("AdaptivePd: the model needs a plant, a policy and a reward");
  }
  if (policy_ == nullptr) {
    throw std::invalid_argument("AdaptivePd: the policy must be a task-space PD policy "
                                "(theta = kp_x, kp_y, kd_x, kd_y)");
  }
  if (policy_->state_dim() != model_.plant->state_dim() || model_.plant->action_dim() != 2) {
    throw std::invalid_argument("AdaptivePd: the plant must have the policy's " +
                                std::to_string(policy_->state_dim()) +
                                " states and 2 actions");
  }
}

void AdaptivePd::Initialize() {
  rng_.seed(seed_);
  theta_ = options_.initial_theta;
  history_.clear();
  stop_ = AdaptivePdStop::kRunning;
  initialized_ = true;
}

const AdaptivePdIterate& AdaptivePd::Step() {
  if (!initialized_ || done()) {
    throw std::logic_error("AdaptivePd::Step: call Initialize() first and stop when done()");
  }
  const Plant& plant = *model_.plant;
  const Reward& reward = *model_.reward;
  const int ds = plant.state_dim();
  std::vector<double> s(ds), s_next(ds);
  double a[2];
  plant.SampleInitialState(s.data(), rng_);

  AdaptivePdIterate record;
  record.iteration = iterations_done() + 1;
  record.theta_start = theta_;
  const double dt = plant.dt();
  const double scale = 1.0 / options_.error_unit;
  const double step = options_.eta * scale * scale;  // eta e du/dtheta with e, du/dtheta scaled
  constexpr double kPerMm = 1e3;                     // the records are in mm, whatever the unit
  const double floor = options_.gain_floor;
  const double failure_reward = reward.failure_reward();
  const bool check_region = reward.has_region();
  double theta[4] = {theta_[0], theta_[1], theta_[2], theta_[3]};
  double cost = 0.0;
  double abs_error_sum = 0.0;
  double discount = 1.0;
  int steps = 0;
  bool in_domain = !plant.IsFailure(s.data());
  for (int t = 1; t <= model_.horizon; ++t) {
    bool failed = !in_domain || (check_region && reward.IsOutsideRegion(s.data()));
    double r = failure_reward;
    if (!failed) {
      policy_->Mean(theta, s.data(), a);
      r = reward.Evaluate(s.data(), a);
      failed = !(r >= failure_reward);  // as RunEpisode: worse than failing is failing
    }
    if (failed) {
      record.failed_at = t;
      record.discounted_return +=
          reward.ends_on_failure()
              ? discount * failure_reward
              : failure_reward * DiscountSum(model_.gamma, t, model_.horizon);
      break;
    }
    record.discounted_return += discount * r;
    discount *= model_.gamma;
    const std::array<double, 4> e = policy_->Error(s.data());
    const double e_sq = e[0] * e[0] + e[1] * e[1];
    cost += 0.5 * e_sq * kPerMm * kPerMm * dt;
    abs_error_sum += std::sqrt(e_sq) * kPerMm;
    ++steps;
    // The MIT rule with the sensitivity -I: theta += eta sum_i e_i du_i/dtheta (header),
    // after the action of step t used theta_t.
    const std::array<double, 8> du = policy_->ActionSensitivity(s.data());
    for (int k = 0; k < 4; ++k) {
      theta[k] = std::max(theta[k] + step * (e[0] * du[k] + e[1] * du[4 + k]), floor);
    }
    if (t < model_.horizon) {
      in_domain = plant.Step(s.data(), a, s_next.data(), rng_);
      std::swap(s, s_next);
    }
  }
  record.cost = cost;
  record.mean_abs_error = steps > 0 ? abs_error_sum / steps : 0.0;
  record.theta = Eigen::Map<const Eigen::Vector4d>(theta);
  // A failed run's gains are what diverged: keep the gains that started it.
  theta_ = record.failed_at > 0 ? record.theta_start : record.theta;
  history_.push_back(std::move(record));
  UpdateStop();
  return history_.back();
}

void AdaptivePd::UpdateStop() {
  const AdaptivePdIterate& last = history_.back();
  const int k = iterations_done();
  if (last.failed_at > 0) {
    stop_ = AdaptivePdStop::kFailed;
  } else if (k >= 2 && std::abs(last.cost - history_[k - 2].cost) < options_.epsilon) {
    stop_ = AdaptivePdStop::kCostSettled;
  } else if (k >= 2 &&
             std::abs(last.mean_abs_error - history_[k - 2].mean_abs_error) < options_.delta) {
    stop_ = AdaptivePdStop::kErrorSettled;
  } else if (k >= options_.max_iterations) {
    stop_ = AdaptivePdStop::kMaxIterations;
  }
}

}  // namespace bps
