#pragma once
/// The time response of one (noise-free) test run of the current policy: its states, actions
/// and reward against time, each signal checkable in a list beside the chart. The title says
/// which policy it is (iteration and theta). Signals are labelled with their units
/// (widgets/export/signal_units.h). States (and the reward) are drawn against the left axis,
/// actions against their own right axis: a 0.1 rad tilt next to a 50 N force would otherwise
/// be a flat line. A plant with many states (the ballbot's 10) names the signals shown at
/// first (SetDefaultSignals: its task's reported signals), the rest are a tick away.

#include <vector>

#include <QList>
#include <QPointF>
#include <QStringList>

#include "plots/chart_plot.h"
#include "rollout/episode.h"

class QLineSeries;
class QListWidget;
class QListWidgetItem;
class QValueAxis;

namespace bps::widgets {

class TimeResponsePlot : public ChartPlot {
  Q_OBJECT

 public:
  explicit TimeResponsePlot(QWidget* parent = nullptr);

  /// Shows `trajectory`: step i (0-based) at t = i * dt, signals state_names..., action_names...,
  /// "reward". Names must match the trajectory's dimensions (missing names become "s1", "a1", ...).
  /// Which signals are shown carries over when the names stay the same; the reward starts
  /// hidden (a failure reward of -1e8 would flatten every other signal). `units` (the
  /// plant's, states then actions) label the legend, "phi [rad]"; without them the unit is read
  /// off the name (SignalUnit).
  void SetTrajectory(const bps::Trajectory& trajectory, const QStringList& state_names,
                     const QStringList& action_names, const QStringList& units = {});

  /// The signals ticked when a trajectory brings new signal names (another plant); names not
  /// among the signals are ignored. Empty (the default): every state and action. The reward
  /// always starts hidden.
  void SetDefaultSignals(const QStringList& names);

  /// Names the policy in the title: "Test run at iteration k, theta = (...)"; a theta of more
  /// than six values shows its first four and the count.
  void SetSource(int iteration, const std::vector<double>& theta);

  int signal_count() const { return static_cast<int>(series_.size()); }
  QStringList signal_names() const { return names_; }
  QLineSeries* signal_series(int index) const {
    return series_.at(static_cast<std::size_t>(index));
  }
  /// Shows or hides one signal (the same as ticking it in the list) and refits the y axis.
  void SetSignalVisible(int index, bool visible);
  bool signal_visible(int index) const;
  QListWidget* signal_list() const { return list_; }
  /// The right axis of the actions; hidden while no action is shown.
  QValueAxis* action_axis() const { return action_axis_; }

 private:
  void OnItemChanged(QListWidgetItem* item);
  void FitVisible();

  QListWidget* list_ = nullptr;
  QValueAxis* action_axis_ = nullptr;
  QStringList names_;
  QStringList default_signals_;
  int state_dim_ = 0;   // signals [0, state_dim_) are states,
  int action_dim_ = 0;  // then action_dim_ actions, then the reward
  std::vector<QLineSeries*> series_;
  std::vector<double> low_;  // finite range of each signal
  std::vector<double> high_;
  double duration_ = 0.0;
};

}  // namespace bps::widgets
