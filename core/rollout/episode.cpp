#include "rollout/episode.h"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>

namespace bps {

double DiscountSum(double gamma, int first, int last) {
  if (last < first) return 0.0;
  const int count = last - first + 1;
  const double start = std::pow(gamma, first - 1);
  if (gamma == 1.0) return count;
  return start * (1.0 - std::pow(gamma, count)) / (1.0 - gamma);
}

namespace {

// True when state `s` is a failure for this model (plant domain or reward region).
bool IsFailedState(const EpisodeModel& model, bool check_region, const double* s) {
  return model.plant->IsFailure(s) || (check_region && model.reward->IsOutsideRegion(s));
}

// The discounted reward of a failure at step t: one step if the episode ends there, otherwise
// the failure reward for every remaining step (the state is frozen, SPEC.md 2).
double FailureReturn(const EpisodeModel& model, int t, double discount) {
  const double r_fail = model.reward->failure_reward();
  if (model.reward->ends_on_failure()) return discount * r_fail;
  return r_fail * DiscountSum(model.gamma, t, model.horizon);
}

// The episode's random numbers drawn from a generator, as every ordinary estimate does.
class DrawnEpisodeNoise {
 public:
  explicit DrawnEpisodeNoise(Rng& rng) : rng_(rng) {}
  void InitialState(const Plant& plant, double* s) { plant.SampleInitialState(s, rng_); }
  void Act(const Policy& policy, const double* theta, const double* s, int, double* a) {
    policy.SampleAction(theta, s, a, rng_);
  }
  bool Step(const Plant& plant, const double* s, const double* a, int, double* s_next) {
    return plant.Step(s, a, s_next, rng_);
  }

 private:
  Rng& rng_;
};

// The episode's random numbers read from given normals (RunEpisode's layout in episode.h).
class GivenEpisodeNoise {
 public:
  GivenEpisodeNoise(const Plant& plant, double sigma, const double* normals)
      : normals_(normals), sigma_(sigma), initial_(plant.initial_state_normals()),
        actions_(plant.action_dim()), process_(plant.process_noise_normals()) {}
  void InitialState(const Plant& plant, double* s) { plant.InitialStateFromNormals(normals_, s); }
  void Act(const Policy& policy, const double* theta, const double* s, int t, double* a) {
    policy.Mean(theta, s, a);
    const double* z = StepNormals(t);
    for (int j = 0; j < actions_; ++j) a[j] += sigma_ * z[j];
  }
  bool Step(const Plant& plant, const double* s, const double* a, int t, double* s_next) {
    if (process_ == 0) return plant.Step(s, a, s_next, never_read_);
    plant.StepBatchWithNoise(s, a, 1, StepNormals(t) + actions_, s_next);
    return !plant.IsFailure(s_next);
  }

 private:
  const double* StepNormals(int t) const {
    return normals_ + initial_ + static_cast<std::ptrdiff_t>(t - 1) * (actions_ + process_);
  }

  const double* normals_;
  double sigma_;
  int initial_, actions_, process_;
  // A deterministic plant's Step takes a generator it never reads: one shared, never-written
  // object serves every thread.
  static Rng never_read_;
};

Rng GivenEpisodeNoise::never_read_;

// The hot loop of every N = 1 estimate: the models and buffers are held in locals so that
// nothing is reloaded through `model` after each virtual call.
template <class Noise>
EpisodeReturn RunEpisodeWith(const EpisodeModel& model, const double* theta, Noise& noise) {
  const Plant& plant = *model.plant;
  const Policy& policy = *model.policy;
  const Reward& reward = *model.reward;
  const int ds = plant.state_dim();
  std::vector<double> buffer(2 * ds + plant.action_dim());
  double* s = buffer.data();
  double* s_next = s + ds;
  double* a = s_next + ds;
  noise.InitialState(plant, s);
  const bool check_region = reward.has_region();
  const double failure_reward = reward.failure_reward();
  const int horizon = model.horizon;
  const double gamma = model.gamma;
  EpisodeReturn result;
  double discount = 1.0;  // gamma^(t-1)
  bool in_domain = !plant.IsFailure(s);  // thereafter from Step's return value
  for (int t = 1; t <= horizon; ++t) {
    bool failed = !in_domain || (check_region && reward.IsOutsideRegion(s));
    double r = failure_reward;
    if (!failed) {
      noise.Act(policy, theta, s, t, a);
      r = reward.Evaluate(s, a);
      // Worse than failing (or NaN) is failing: the failure reward bounds every step's reward.
      failed = !(r >= failure_reward);
    }
    if (failed) {
      result.discounted_return += FailureReturn(model, t, discount);
      result.failed_at = t;
      return result;
    }
    result.discounted_return += discount * r;
    discount *= gamma;
    if (t < horizon) {
      in_domain = noise.Step(plant, s, a, t, s_next);
      std::swap(s, s_next);
    }
  }
  return result;
}

}  // namespace

EpisodeReturn RunEpisode(const EpisodeModel& model, const double* theta, Rng& rng) {
  DrawnEpisodeNoise noise(rng);
  return RunEpisodeWith(model, theta, noise);
}

int EpisodeNoiseDimension(const EpisodeModel& model) {
  const Plant& plant = *model.plant;
  const int initial = plant.initial_state_normals();
  if (initial < 0) return -1;
  return initial + model.horizon * (plant.action_dim() + plant.process_noise_normals());
}

EpisodeReturn RunEpisode(const EpisodeModel& model, const double* theta, const double* normals) {
  if (EpisodeNoiseDimension(model) < 0) {
    throw std::logic_error("RunEpisode: this plant cannot take given normals");
  }
  GivenEpisodeNoise noise(*model.plant, model.policy->noise_sd(), normals);
  return RunEpisodeWith(model, theta, noise);
}

Trajectory SimulateEpisode(const EpisodeModel& model, const double* theta, Rng& rng,
                           const SimulateOptions& options) {
  const Plant& plant = *model.plant;
  const int ds = plant.state_dim();
  const int da = plant.action_dim();
  Trajectory trajectory;
  trajectory.state_dim = ds;
  trajectory.action_dim = da;
  trajectory.dt = plant.dt();
  std::vector<double> s(ds), s_next(ds), a(da);
  if (options.initial_state != nullptr) {
    s.assign(options.initial_state, options.initial_state + ds);
  } else {
    plant.SampleInitialState(s.data(), rng);
  }
  const bool check_region = model.reward->has_region();
  const double failure_reward = model.reward->failure_reward();
  double discount = 1.0;
  bool frozen = false;  // after a failure
  for (int t = 1; t <= model.horizon; ++t) {
    double r = failure_reward;
    bool failed = frozen || IsFailedState(model, check_region, s.data());
    if (!failed) {
      model.policy->SampleAction(theta, s.data(), a.data(), rng, options.noise_free);
      r = model.reward->Evaluate(s.data(), a.data());
      failed = !(r >= failure_reward);  // as in RunEpisode
    }
    if (failed) {
      if (!frozen) trajectory.failed_at = t;
      frozen = true;
      r = failure_reward;
      a.assign(da, 0.0);
    }
    trajectory.states.insert(trajectory.states.end(), s.begin(), s.end());
    trajectory.actions.insert(trajectory.actions.end(), a.begin(), a.end());
    trajectory.rewards.push_back(r);
    trajectory.discounted_return += discount * r;
    discount *= model.gamma;
    if (frozen && model.reward->ends_on_failure()) break;
    if (!frozen && t < model.horizon) {
      plant.Step(s.data(), a.data(), s_next.data(), rng);
      std::swap(s, s_next);
    }
  }
  return trajectory;
}

}  // namespace bps
