#include "metrics/test_run.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "plants/pantograph/pantograph.h"
#include "rollout/random.h"

namespace bps {
namespace {

constexpr std::uint64_t kTestRunSeed = 1;  // the episode's generator (a deterministic plant
                                            // never draws from it)


void Accumulate(const std::vector<double>& series, int width, int column, double dt,
                SignalIae& signal) {
  for (std::size_t i = column; i < series.size(); i += width) {
    signal.step_sum += std::abs(series[i]);
  }
  signal.iae = signal.step_sum * dt;
}

}  // namespace

std::vector<SignalIae> ComputeIae(const Trajectory& trajectory,
                                  const std::vector<std::string>& state_names,
                                  const std::vector<std::string>& action_names) {
  std::vector<SignalIae> signals;
  for (int k = 0; k < trajectory.state_dim; ++k) {
    SignalIae signal{state_names.at(k)};
    Accumulate(trajectory.states, trajectory.state_dim, k, trajectory.dt, signal);
    signals.push_back(signal);
  }
  for (int j = 0; j < trajectory.action_dim; ++j) {
    SignalIae signal{action_names.at(j)};
    Accumulate(trajectory.actions, trajectory.action_dim, j, trajectory.dt, signal);
    signals.push_back(signal);
  }
  return signals;
}

SignalIae CombinedIae(const std::vector<SignalIae>& all, const std::vector<std::string>& names) {
  SignalIae combined;
  for (const std::string& name : names) {
    if (!combined.name.empty()) combined.name += "+";
    combined.name += name;
    for (const SignalIae& signal : all) {
      if (signal.name != name) continue;
      combined.iae += signal.iae;
      combined.step_sum += signal.step_sum;
    }
  }
  return combined;
}

double MaxAbsState(const Trajectory& trajectory, int index) {
  double largest = 0.0;
  for (std::size_t i = index; i < trajectory.states.size(); i += trajectory.state_dim) {
    const double value = std::abs(trajectory.states[i]);
    if (std::isnan(value)) return value;  // a diverged state: say so, do not hide it
    largest = std::max(largest, value);
  }
  return largest;
}

std::vector<double> TestRunInitialState(const ExperimentModel& model) {
  std::vector<double> s(model.plant().state_dim(), 0.0);
  model.plant().TestRunInitialState(s.data());
  return s;
}

std::vector<std::string> ReportedSignals(const ExperimentModel& model) {
  std::vector<std::string> names = model.plant().task().reported_signals;
  if (!names.empty()) return names;
  names = model.plant().state_names();
  for (const std::string& name : model.plant().action_names()) names.push_back(name);
  return names;
}

bool TestRunSucceeded(const PlantTask& task, const Trajectory& trajectory, int horizon) {
  const int rows = trajectory.state_dim > 0
                       ? static_cast<int>(trajectory.states.size()) / trajectory.state_dim
                       : 0;
  return trajectory.failed_at == 0 && trajectory.steps() == horizon &&
         KeepsBounds(task.success_bounds, trajectory.states.data(), rows, trajectory.state_dim);
}

TestRunScore ScoreTestRun(const ExperimentModel& model, const Eigen::VectorXd& theta) {
  return ScoreTestRun(model, theta, TestRunInitialState(model));
}

TestRunScore ScoreTestRun(const ExperimentModel& model, const Eigen::VectorXd& theta,
                          const std::vector<double>& initial_state) {
  if (static_cast<int>(initial_state.size()) != model.plant().state_dim() ||
      theta.size() != model.policy().parameter_dim()) {
    throw std::invalid_argument("test run: expected a state of " +
                                std::to_string(model.plant().state_dim()) + " and a theta of " +
                                std::to_string(model.policy().parameter_dim()) + " entries, got " +
                                std::to_string(initial_state.size()) + " and " +
                                std::to_string(theta.size()));
  }
  TestRunScore score;
  EpisodeRequest request;
  request.noise_free = true;
  request.initial_state = initial_state.data();
  Rng rng(kTestRunSeed);  // unused by a deterministic plant; fixed for a stochastic one
  const EpisodeOutcome outcome =
      model.episode_source().Run(theta.data(), request, rng, &score.trajectory);
  if (outcome.aborted()) {
    // No trajectory to score (a device's run was stopped): nothing balanced, nothing diverged.
    score.aborted = true;
    return score;
  }
  const std::vector<SignalIae> all = ComputeIae(score.trajectory, model.plant().state_names(),
                                                model.plant().action_names());
  const std::vector<std::string> reported = ReportedSignals(model);
  for (const std::string& name : reported) {
    SignalIae figure{name};
    for (const SignalIae& signal : all) {
      if (signal.name == name) figure = signal;
    }
    score.figures.push_back(figure);
  }
  const SignalIae total = CombinedIae(all, reported);
  score.figures.push_back(total);
  score.diverged = !std::isfinite(total.step_sum);
  score.balanced =
      TestRunSucceeded(model.plant().task(), score.trajectory, model.experiment().horizon);
  return score;
}

}  // namespace bps
