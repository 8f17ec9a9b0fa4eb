#include "signal_metrics.h"

#include <algorithm>
#include <cmath>

namespace bps::cli {

namespace {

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

SignalIae CombinedIae(const std::vector<SignalIae>& signals,
                      const std::vector<std::string>& names) {
  SignalIae combined;
  for (const std::string& name : names) {
    if (!combined.name.empty()) combined.name += "+";
    combined.name += name;
    for (const SignalIae& signal : signals) {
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

}  // namespace bps::cli
