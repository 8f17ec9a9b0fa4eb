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

class QAreaSeries;
class QCheckBox;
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

  /// The posterior-predictive band (issue 12): per step i < steps (t = i * dt) and signal s (the
  /// order of SetTrajectory's: states, actions, reward), median[i * band_signals + s] and the band
  /// [low, high] of `draws` test runs of posterior draws, drawn in the signal's colour (the
  /// median dotted, the band shaded) under the point estimate's run, for the signals shown,
  /// while the "posterior band" box is ticked. Another signal count than the plot's (another
  /// plant) or steps == 0 removes the band.
  void SetBand(int steps, int band_signals, double dt, const std::vector<double>& median,
               const std::vector<double>& low, const std::vector<double>& high, int draws);
  void ClearBand() { SetBand(0, 0, 0.0, {}, {}, {}, 0); }
  /// The "posterior band" box: shows or hides the band; toggled emits BandToggled.
  void SetBandShown(bool shown);
  bool band_shown() const;
  bool has_band() const { return band_steps_ > 0; }
  QCheckBox* band_box() const { return band_box_; }
  /// Signal s's band area and median line (nullptr without a band).
  QAreaSeries* band_area(int signal) const;
  QLineSeries* band_median(int signal) const;

  int signal_count() const { return static_cast<int>(series_.size()); }
  QStringList signal_names() const { return names_; }
  QLineSeries* signal_series(int index) const {
    return series_.at(static_cast<std::size_t>(index));
  }
  /// Shows or hides one signal (the same as ticking it in the list) and refits the y axis.
  void SetSignalVisible(int index, bool visible);
  bool signal_visible(int index) const;
  QListWidget* signal_list() const { return list_; }
 signals:
  void BandToggled(bool shown);

 public:
  /// The right axis of the actions; hidden while no action is shown.
  QValueAxis* action_axis() const { return action_axis_; }

 private:
  void OnItemChanged(QListWidgetItem* item);
  void FitVisible();
  void UpdateBandVisibility();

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
  QCheckBox* band_box_ = nullptr;
  std::vector<QAreaSeries*> band_areas_;  // per signal, with the band
  std::vector<QLineSeries*> band_medians_;
  std::vector<double> band_low_;  // finite range of each signal's band
  std::vector<double> band_high_;
  int band_steps_ = 0;
  double band_duration_ = 0.0;  // the band's last time (s): longer when the point run failed
};

}  // namespace bps::widgets
