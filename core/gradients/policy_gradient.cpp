#include "gradients/policy_gradient.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace bps {

namespace {

bool KnownMethod(GradientMethod method) {
  return method == GradientMethod::kReinforce || method == GradientMethod::kGpomdp ||
         method == GradientMethod::kEnac;
}

bool KnownBaseline(Baseline baseline) {
  return baseline == Baseline::kOptimal || baseline == Baseline::kNone;
}

bool KnownStepRule(StepRule rule) {
  return rule == StepRule::kFixed || rule == StepRule::kNormalised;
}

}  // namespace

bool PolicyGradientOptions::IsValid(std::string* error) const {
  std::ostringstream message;
  if (!KnownMethod(method)) {
    message << "method: must be reinforce, gpomdp or enac, got " << static_cast<int>(method);
  } else if (!KnownBaseline(baseline)) {
    message << "baseline: must be optimal or none, got " << static_cast<int>(baseline);
  } else if (!KnownStepRule(step_rule)) {
    message << "step_rule: must be fixed or normalised, got " << static_cast<int>(step_rule);
  } else if (iterations < 1) {
    message << "iterations: must be >= 1, got " << iterations;
  } else if (episodes < 1) {
    message << "episodes: must be >= 1, got " << episodes;
  } else if (step_rule == StepRule::kFixed &&
             !(std::isfinite(learning_rate) && learning_rate > 0.0)) {
    // Only the active rule's field is checked (as the experiment layer does): the other one
    // is never read, so a GUI form may leave it at anything.
    message << "learning_rate: must be a finite number > 0, got " << learning_rate;
  } else if (step_rule == StepRule::kNormalised && !(std::isfinite(eps) && eps > 0.0)) {
    message << "eps: must be a finite number > 0, got " << eps;
  } else if (initial_theta.size() < 1) {
    message << "initial_theta: must have at least one entry";
  } else if (!initial_theta.allFinite()) {
    message << "initial_theta: has a non-finite entry";
  } else {
    return true;
  }
  if (error != nullptr) *error = message.str();
  return false;
}

PolicyGradient::PolicyGradient(const EpisodeModel& model, PolicyGradientOptions options,
                               std::uint64_t seed)
    : model_(model), options_(std::move(options)), seed_(seed), rng_(seed) {
  if (model_.plant == nullptr || model_.policy == nullptr || model_.reward == nullptr) {
    std::string error;
    if (!options_.IsValid(&error)) throw std::invalid_argument(error);
    throw std::invalid_argument("PolicyGradient: the model needs a plant, a policy and a reward");
  }
  Validate();
}

PolicyGradient::PolicyGradient(EpisodeSource& source, PolicyGradientOptions options,
                               std::uint64_t seed)
    : options_(std::move(options)), seed_(seed), rng_(seed) {
  if (const EpisodeModel* model = source.simulated_model()) {
    model_ = *model;
  } else {
    device_ = &source;
    model_.policy = &source.policy();
    model_.horizon = source.horizon();
    model_.gamma = source.gamma();
  }
  Validate();
}

void PolicyGradient::Validate() const {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
  const int d = model_.policy->parameter_dim();
  if (options_.initial_theta.size() != d) {
    std::ostringstream message;
    message << "initial_theta: expected " << d << " entries (the policy's parameters), got "
            << options_.initial_theta.size();
    throw std::invalid_argument(message.str());
  }
  if (!(model_.policy->noise_sd() > 0.0)) {
    throw std::invalid_argument(
        "policy: the exploration noise sd must be > 0 for a policy gradient (grad log h)");
  }
  if (model_.horizon < 1) {
    throw std::invalid_argument("horizon: must be >= 1, got " + std::to_string(model_.horizon));
  }
}

void PolicyGradient::Initialize() {
  rng_.seed(seed_);
  theta_ = options_.initial_theta;
  history_.clear();
  history_.reserve(static_cast<std::size_t>(options_.iterations));
  skipped_updates_ = 0;
  initialized_ = true;
}

bool PolicyGradient::done() const { return iterations_done() >= options_.iterations; }

const GradientIterate& PolicyGradient::Step() {
  if (!initialized_) throw std::logic_error("PolicyGradient::Step before Initialize");
  if (done()) throw std::logic_error("PolicyGradient::Step after the last iteration");
  const int d = static_cast<int>(theta_.size());
  int aborted = 0;
  if (device_ == nullptr) {
    CollectEpisodes(model_, theta_.data(), options_.episodes, rng_, batch_);
  } else {
    aborted = CollectEpisodes(*device_, theta_.data(), options_.episodes, rng_, batch_);
  }
  const std::vector<GradientEpisode>& batch = batch_;

  GradientIterate record;
  record.iteration = iterations_done() + 1;
  record.theta = theta_;
  record.aborted_episodes = aborted;
  if (batch.empty()) {
    // Every episode was aborted: nothing to estimate from (the NaN gradient skips the update).
    record.average_return = std::numeric_limits<double>::quiet_NaN();
    record.gradient = Eigen::VectorXd::Constant(d, std::numeric_limits<double>::quiet_NaN());
  } else {
    double total = 0.0;
    for (const GradientEpisode& episode : batch) total += episode.discounted_return;
    record.average_return = total / static_cast<double>(batch.size());
    record.gradient = EstimateGradient(options_.method, options_.baseline, batch, d);
  }

  const Eigen::VectorXd& g = record.gradient;
  double alpha = 0.0;
  bool skip = !g.allFinite();
  if (!skip) {
    if (options_.step_rule == StepRule::kFixed) {
      alpha = options_.learning_rate;
    } else {
      // alpha = sqrt(eps / g^T g): the step has length sqrt(eps) whatever |g| is. g = 0 (or a
      // g^T g that overflows to inf) gives alpha = 0, no step, rather than 0/0.
      const double squared = g.squaredNorm();
      alpha = squared > 0.0 ? std::sqrt(options_.eps / squared) : 0.0;
    }
    const Eigen::VectorXd next = theta_ + alpha * g;
    if (next.allFinite()) {
      theta_ = next;
    } else {
      skip = true;  // a finite but huge g with a fixed rate: overflow would poison theta
    }
  }
  if (skip) {
    alpha = 0.0;
    ++skipped_updates_;
  }
  record.step_size = alpha;
  record.skipped = skip;
  history_.push_back(std::move(record));
  return history_.back();
}

}  // namespace bps
