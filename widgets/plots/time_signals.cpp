#include "plots/time_signals.h"

#include <limits>

#include "figures/display_unit.h"

namespace bps::widgets {
namespace {

TimeSignal Make(TimeSignal::Source source, int index, const QString& name, const QString& unit,
                const std::string& plant_type) {
  TimeSignal signal;
  signal.source = source;
  signal.index = index;
  signal.name = name;
  signal.si_unit = unit;
  const bps::DisplayUnit display = bps::DisplayUnitOf(unit.toStdString(), plant_type);
  signal.unit = QString::fromStdString(display.unit);
  signal.scale = display.scale;
  return signal;
}

}  // namespace

QString TimeSignal::group() const {
  return source == Source::kReward ? QStringLiteral("\x01reward") : unit;
}

QString TimeSignal::label() const {
  return unit.isEmpty() ? name : QStringLiteral("%1 [%2]").arg(name, unit);
}

std::vector<TimeSignal> MakeTimeSignals(int state_dim, int action_dim,
                                        const QStringList& state_names,
                                        const QStringList& state_units,
                                        const QStringList& action_names,
                                        const QStringList& action_units,
                                        const std::vector<bps::SignalInfo>& outputs,
                                        const std::string& plant_type) {
  std::vector<TimeSignal> list;
  for (int k = 0; k < state_dim; ++k) {
    const QString name = k < state_names.size() ? state_names[k] : QStringLiteral("s%1").arg(k + 1);
    if (name == u"t") continue;  // the time axis itself
    list.push_back(
        Make(TimeSignal::Source::kState, k, name, state_units.value(k), plant_type));
  }
  for (int j = 0; j < action_dim; ++j) {
    const QString name =
        j < action_names.size() ? action_names[j] : QStringLiteral("a%1").arg(j + 1);
    list.push_back(
        Make(TimeSignal::Source::kAction, j, name, action_units.value(j), plant_type));
  }
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    list.push_back(Make(TimeSignal::Source::kOutput, static_cast<int>(o),
                           QString::fromStdString(outputs[o].name),
                           QString::fromStdString(outputs[o].unit), plant_type));
  }
  list.push_back(Make(TimeSignal::Source::kReward, 0, QStringLiteral("reward"), {}, plant_type));
  return list;
}

std::vector<double> TrajectoryOutputs(const bps::Trajectory& trajectory, const bps::Plant& plant) {
  const auto dim = plant.OutputSignals().size();
  const int steps = trajectory.steps();
  if (dim == 0 || trajectory.state_dim != plant.state_dim() ||
      trajectory.action_dim != plant.action_dim() ||
      trajectory.states.size() < static_cast<std::size_t>(steps) * trajectory.state_dim ||
      trajectory.actions.size() < static_cast<std::size_t>(steps) * trajectory.action_dim) {
    return {};
  }
  std::vector<double> outputs(static_cast<std::size_t>(steps) * dim);
  for (int i = 0; i < steps; ++i) {
    plant.Outputs(trajectory.states.data() + static_cast<std::size_t>(i) * trajectory.state_dim,
                  trajectory.actions.data() + static_cast<std::size_t>(i) * trajectory.action_dim,
                  outputs.data() + static_cast<std::size_t>(i) * dim);
  }
  return outputs;
}

std::vector<double> DisplayValues(const bps::Trajectory& trajectory, const TimeSignal& signal,
                                  const std::vector<double>& outputs, int output_dim) {
  const int steps = trajectory.steps();
  std::vector<double> values(static_cast<std::size_t>(steps),
                             std::numeric_limits<double>::quiet_NaN());
  for (int i = 0; i < steps; ++i) {
    const auto row = static_cast<std::size_t>(i);
    std::size_t at = 0;
    const std::vector<double>* column = nullptr;
    switch (signal.source) {
      case TimeSignal::Source::kState:
        column = &trajectory.states;
        at = row * trajectory.state_dim + signal.index;
        break;
      case TimeSignal::Source::kAction:
        column = &trajectory.actions;
        at = row * trajectory.action_dim + signal.index;
        break;
      case TimeSignal::Source::kOutput:
        if (signal.index >= output_dim) continue;
        column = &outputs;
        at = row * output_dim + signal.index;
        break;
      case TimeSignal::Source::kReward:
        column = &trajectory.rewards;
        at = row;
        break;
    }
    if (at < column->size()) values[row] = (*column)[at] * signal.scale;
  }
  return values;
}

}  // namespace bps::widgets
