#include "rollout/episode.h"

#include <cmath>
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

// True when step `s` is a failure for this model (plant domain or reward region).
bool IsFailedStep(const EpisodeModel& model, const double* s) {
  return model.plant->IsFailure(s) || model.reward->IsOutsideRegion(s);
}

// The discounted reward of a failure at step t: one step if the episode ends there, otherwise
// the failure reward for every remaining step (the state is frozen, SPEC.md 2).
double FailureReturn(const EpisodeModel& model, int t, double discount) {
  const double r_fail = model.reward->failure_reward();
  if (model.reward->ends_on_failure()) return discount * r_fail;
  return r_fail * DiscountSum(model.gamma, t, model.horizon);
}

}  // namespace

EpisodeReturn RunEpisode(const EpisodeModel& model, const double* theta, Rng& rng) {
  const Plant& plant = *model.plant;
  std::vector<double> s(plant.state_dim()), s_next(plant.state_dim()), a(plant.action_dim());
  plant.SampleInitialState(s.data(), rng);
  EpisodeReturn result;
  double discount = 1.0;  // gamma^(t-1)
  for (int t = 1; t <= model.horizon; ++t) {
    if (IsFailedStep(model, s.data())) {
      result.discounted_return += FailureReturn(model, t, discount);
      result.failed_at = t;
      return result;
    }
    model.policy->SampleAction(theta, s.data(), a.data(), rng);
    result.discounted_return += discount * model.reward->Evaluate(s.data(), a.data());
    discount *= model.gamma;
    if (t < model.horizon) {
      plant.Step(s.data(), a.data(), s_next.data(), rng);
      std::swap(s, s_next);
    }
  }
  return result;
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
  double discount = 1.0;
  bool frozen = false;  // after a non-terminating failure
  for (int t = 1; t <= model.horizon; ++t) {
    double r = 0.0;
    if (frozen || IsFailedStep(model, s.data())) {
      if (!frozen) trajectory.failed_at = t;
      frozen = true;
      r = model.reward->failure_reward();
      a.assign(da, 0.0);
    } else {
      model.policy->SampleAction(theta, s.data(), a.data(), rng, options.noise_free);
      r = model.reward->Evaluate(s.data(), a.data());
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
