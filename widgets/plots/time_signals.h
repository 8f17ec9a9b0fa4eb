#pragma once
/// The signals of a time response (issue 14): which columns of a trajectory (and of the plant's
/// per-step outputs) are drawn, each in the unit a person reads it in (core/figures/
/// display_unit.h: degrees for angles, millimetres for the pantograph's lengths). The
/// trajectory stays SI; only what is drawn is scaled. A state named "t" (the pantograph
/// carries its time in its state) is the time axis, never a signal.

#include <string>
#include <vector>

#include <QString>
#include <QStringList>

#include "rollout/episode.h"
#include "rollout/plant.h"

namespace bps::widgets {

struct TimeSignal {
  enum class Source { kState, kAction, kOutput, kReward };
  Source source = Source::kState;
  /// Column in the trajectory's states or actions, or index into Plant::OutputSignals().
  int index = 0;
  QString name;
  QString si_unit;     ///< as stored and exported, "m"; "" for a number or an unknown unit
  QString unit;        ///< as drawn, "mm"
  double scale = 1.0;  ///< drawn value = SI value * scale
  /// The group (one chart per group) is the display unit; the reward has a group of its own
  /// (a failure reward of -1e8 shares an axis with nothing).
  QString group() const;
  /// "e_x [mm]", or the bare name without a unit.
  QString label() const;
};

/// The signals in drawing order: the states except "t", the actions, the outputs, the reward.
/// Names missing from the lists become "s1", "a1", ...; a missing unit is "" (no unit: a name
/// alone never implies one here). `plant_type` picks the display units (DisplayUnitOf).
std::vector<TimeSignal> MakeTimeSignals(int state_dim, int action_dim,
                                        const QStringList& state_names,
                                        const QStringList& state_units,
                                        const QStringList& action_names,
                                        const QStringList& action_units,
                                        const std::vector<bps::SignalInfo>& outputs,
                                        const std::string& plant_type);

/// The plant's outputs at every step of `trajectory` (steps x OutputSignals().size(),
/// row-major; Plant::Outputs of s_i and a_i); empty when the plant has none or the
/// trajectory's dimensions are not the plant's (then no output can be computed).
std::vector<double> TrajectoryOutputs(const bps::Trajectory& trajectory, const bps::Plant& plant);

/// `signal`'s value at every step, in its display unit. `outputs` as TrajectoryOutputs gives
/// them, `output_dim` per step; an output beyond them is NaN.
std::vector<double> DisplayValues(const bps::Trajectory& trajectory, const TimeSignal& signal,
                                  const std::vector<double>& outputs, int output_dim);

}  // namespace bps::widgets
