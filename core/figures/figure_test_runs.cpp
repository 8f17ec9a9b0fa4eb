// The parts drawn from run 1's noise-free test run: signals against time (thesis Figs. 5.9,
// 5.26-5.27, 5.35, 6.5) and the end-effector path against its reference (5.28, 6.6).
#include <algorithm>

#include "figures/figure_parts.h"
#include "metrics/planar_path.h"
#include "metrics/test_run.h"
#include "rollout/plant.h"

namespace bps::internal {
namespace {

enum class SignalSource { kState, kAction, kOutput };

struct SignalLocation {
  SignalSource source = SignalSource::kState;
  int index = -1;  // -1: the plant has no such signal
  std::string unit;
};

SignalLocation Locate(const Plant& plant, const std::string& name) {
  const std::pair<SignalSource, std::vector<SignalInfo>> lists[] = {
      {SignalSource::kState, plant.StateSignals()},
      {SignalSource::kAction, plant.ActionSignals()},
      {SignalSource::kOutput, plant.OutputSignals()}};
  for (const auto& [source, signals] : lists) {
    for (std::size_t i = 0; i < signals.size(); ++i) {
      if (signals[i].name == name) return {source, static_cast<int>(i), signals[i].unit};
    }
  }
  return {};
}

// The signal at every step of the trajectory.
std::vector<double> SignalValues(const Plant& plant, const Trajectory& trajectory,
                                 const SignalLocation& where) {
  const int steps = trajectory.steps();
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(steps));
  std::vector<double> outputs(plant.OutputSignals().size());
  for (int t = 0; t < steps; ++t) {
    const double* s = trajectory.states.data() + static_cast<std::size_t>(t) * trajectory.state_dim;
    const double* a =
        trajectory.actions.data() + static_cast<std::size_t>(t) * trajectory.action_dim;
    switch (where.source) {
      case SignalSource::kState:
        values.push_back(s[where.index]);
        break;
      case SignalSource::kAction:
        values.push_back(a[where.index]);
        break;
      case SignalSource::kOutput:
        plant.Outputs(s, a, outputs.data());
        values.push_back(outputs[static_cast<std::size_t>(where.index)]);
        break;
    }
  }
  return values;
}

// A trajectory whose arrays hold its steps (an aborted or malformed one does not).
bool Complete(const Trajectory& trajectory) {
  const std::size_t steps = static_cast<std::size_t>(trajectory.steps());
  return trajectory.states.size() >= steps * static_cast<std::size_t>(trajectory.state_dim) &&
         trajectory.actions.size() >= steps * static_cast<std::size_t>(trajectory.action_dim);
}

// The entries whose run 1 has a test run; the others are named in a note.
std::vector<int> EntriesWithTestRuns(const FigureInputs& inputs, FigureData& figure) {
  std::vector<int> entries;
  std::vector<std::string> without;
  for (int e = 0; e < inputs.entries(); ++e) {
    const FigureRunRecord* record = inputs.first_run(e);
    const bool usable = record != nullptr && !record->run.score.aborted &&
                        record->run.score.trajectory.steps() > 0 &&
                        Complete(record->run.score.trajectory);
    if (usable) {
      entries.push_back(e);
    } else {
      without.push_back(inputs.entry(e).name);
    }
  }
  if (!without.empty()) figure.notes.push_back("no test run of " + JoinNames(without));
  return entries;
}

}  // namespace

void AddTestRuns(const FigureInputs& inputs, FigureData& figure) {
  const std::vector<int> entries = EntriesWithTestRuns(inputs, figure);
  if (entries.empty()) return;
  const std::vector<std::string> signals =
      inputs.spec().signal_names.empty() ? ReportedSignals(inputs.model(entries.front()))
                                    : inputs.spec().signal_names;
  std::vector<std::string> unknown;
  for (const std::string& signal : signals) {
    FigurePanel panel;
    panel.x = MakeAxis("time", "s", "");
    bool found = false;
    for (int e : entries) {
      const Plant& plant = inputs.model(e).plant();
      const SignalLocation where = Locate(plant, signal);
      if (where.index < 0) continue;
      if (!found) panel.y = MakeAxis(signal, where.unit, inputs.plant_type(e));
      found = true;
      const Trajectory& trajectory = inputs.first_run(e)->run.score.trajectory;
      FigureSeries series;
      series.name = inputs.label(e);
      series.y = SignalValues(plant, trajectory, where);
      for (std::size_t t = 0; t < series.y.size(); ++t) {
        series.x.push_back(static_cast<double>(t) * trajectory.dt);
      }
      panel.series.push_back(std::move(series));
    }
    if (found) {
      KeepOutlierOffAxis(panel, figure);
      figure.panels.push_back(std::move(panel));
    } else {
      unknown.push_back(signal);
    }
  }
  if (!unknown.empty()) {
    figure.notes.push_back("the plant has no signal " + JoinNames(unknown));
  }
}

void AddPaths(const FigureInputs& inputs, FigureData& figure) {
  const std::vector<int> entries = EntriesWithTestRuns(inputs, figure);
  FigurePanel panel;
  panel.equal_aspect = true;
  std::vector<double> reference;
  for (int e : entries) {
    const ExperimentModel& model = inputs.model(e);
    if (!HasPlanarPath(model.plant())) continue;
    const PlanarPath path = ComputePlanarPath(model, inputs.first_run(e)->run.score.trajectory);
    if (panel.series.empty()) {
      panel.x = MakeAxis("x", "m", inputs.plant_type(e));
      panel.y = MakeAxis("y", "m", inputs.plant_type(e));
    }
    // The reference is a function of time alone: the longest run's covers every other.
    if (path.reference_xy.size() > reference.size()) reference = path.reference_xy;
    FigureSeries series;
    series.name = inputs.label(e);
    for (std::size_t i = 0; i + 1 < path.actual_xy.size(); i += 2) {
      series.x.push_back(path.actual_xy[i]);
      series.y.push_back(path.actual_xy[i + 1]);
    }
    panel.series.push_back(std::move(series));
  }
  if (panel.series.empty()) {
    figure.notes.push_back("no planar path: the plant tracks none");
    return;
  }
  FigureSeries dashed;
  dashed.name = "reference";
  dashed.style = SeriesStyle::kDashed;
  for (std::size_t i = 0; i + 1 < reference.size(); i += 2) {
    dashed.x.push_back(reference[i]);
    dashed.y.push_back(reference[i + 1]);
  }
  panel.series.insert(panel.series.begin(), std::move(dashed));
  figure.panels.push_back(std::move(panel));
}

}  // namespace bps::internal
