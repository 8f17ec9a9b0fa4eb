#pragma once
/// The time response of one (noise-free) test run of the current policy (issue 14, point 1):
/// its states, actions, the plant's outputs (the pantograph's motor torques and path) and the
/// reward against time, each signal checkable in a list beside the charts. Signals are grouped
/// by the unit a person reads them in (time_signals.h: degrees, millimetres on the pantograph,
/// N m), one chart per group, stacked, all on the same time range; only the bottom chart names
/// the time axis. A group whose signals are all unticked disappears. The trajectory (and its
/// CSV) stays SI; only the drawing is scaled. A state named "t" is never a signal. A plant
/// names the signals shown at first (SetDefaultSignals: its task's time_response_signals);
/// the rest are a tick away. The title above the stack says which policy it is.

#include <string>
#include <vector>

#include <QList>
#include <QPointF>
#include <QStringList>
#include <QWidget>

#include "plots/time_signals.h"
#include "rollout/episode.h"
#include "rollout/plant.h"

class QAreaSeries;
class QCheckBox;
class QLabel;
class QLineSeries;
class QListWidget;
class QListWidgetItem;
class QVBoxLayout;

namespace bps::widgets {

class ChartPlot;
class TimeGroupChart;

class TimeResponsePlot : public QWidget {
  Q_OBJECT

 public:
  explicit TimeResponsePlot(QWidget* parent = nullptr);

  /// Shows `trajectory` of `plant`: step i (0-based) at t = i * dt; the plant's states (but
  /// "t"), actions and OutputSignals() with their SI units, drawn in the display units of
  /// `plant_type` (the experiment's plant type, "pantograph", ...), then the reward. Outputs
  /// are computed per step (Plant::Outputs) when the trajectory's dimensions are the plant's.
  /// Which signals are shown carries over when the signals stay the same; the reward starts
  /// hidden (a failure reward of -1e8 has a chart of its own, but nobody asked for it).
  void SetTrajectory(const bps::Trajectory& trajectory, const bps::Plant& plant,
                     const std::string& plant_type);
  /// The same without a plant (no outputs): names must match the trajectory's dimensions
  /// (missing names become "s1", "a1", ...); `units` are SI, states then actions; without
  /// them a unit is read off the name (SignalUnit).
  void SetTrajectory(const bps::Trajectory& trajectory, const QStringList& state_names,
                     const QStringList& action_names, const QStringList& units = {},
                     const std::string& plant_type = {});

  /// The signals ticked when a trajectory brings new signals (another plant); names not among
  /// the signals are ignored. Empty, or naming none of them: every state and action (no
  /// output). The reward always starts hidden.
  void SetDefaultSignals(const QStringList& names);

  /// Names the policy in the title: "Test run at iteration k, theta = (...)"; a theta of more
  /// than six values shows its first four and the count.
  void SetSource(int iteration, const std::vector<double>& theta);
  QString title() const;

  /// The posterior-predictive band (issue 12): per step i < steps (t = i * dt) and trajectory
  /// signal b (band_signal_names' order: every state, the actions, the reward),
  /// median[i * band_signals + b] and the band [low, high] of `draws` test runs of posterior
  /// draws, drawn in the signal's chart, unit and colour (the median dotted, the band shaded)
  /// under the point estimate's run, for the signals shown, while the "posterior band" box is
  /// ticked. Outputs and "t" have no band. Another signal count than the trajectory's
  /// (another plant) or steps == 0 removes the band.
  void SetBand(int steps, int band_signals, double dt, const std::vector<double>& median,
               const std::vector<double>& low, const std::vector<double>& high, int draws);
  void ClearBand() { SetBand(0, 0, 0.0, {}, {}, {}, 0); }
  /// The "posterior band" box: shows or hides the band; toggled emits BandToggled.
  void SetBandShown(bool shown);
  bool band_shown() const;
  bool has_band() const { return band_steps_ > 0; }
  QCheckBox* band_box() const { return band_box_; }
  /// The line under the charts that says what the band is while one is drawn (an exported
  /// figure has no tooltip): "shaded: 90% band of 50 posterior draws' test runs; dotted: their median".
  QLabel* band_note() const { return band_note_; }
  /// Signal s's band area and median line (nullptr without a band, or for an output).
  QAreaSeries* band_area(int signal) const;
  QLineSeries* band_median(int signal) const;
  /// The trajectory's signals in the band's order, SetBand's b: state names (with "t"), action
  /// names, "reward".
  QStringList band_signal_names() const { return band_names_; }

  /// The signals as drawn and listed: states but "t", actions, outputs, reward.
  int signal_count() const { return static_cast<int>(series_.size()); }
  QStringList signal_names() const;
  const TimeSignal& signal(int index) const {
    return signals_.at(static_cast<std::size_t>(index));
  }
  /// Signal `index`'s line; its points are (t [s], value in the signal's display unit).
  QLineSeries* signal_series(int index) const {
    return series_.at(static_cast<std::size_t>(index));
  }
  /// Shows or hides one signal (the same as ticking it in the list) and refits its chart.
  void SetSignalVisible(int index, bool visible);
  bool signal_visible(int index) const;
  QListWidget* signal_list() const { return list_; }

  /// The charts, one per display unit, top to bottom in the order their first signal comes.
  int group_count() const { return static_cast<int>(groups_.size()); }
  ChartPlot* group_chart(int group) const;
  /// The chart signal `index` is drawn in.
  int signal_group(int index) const { return group_of_.at(static_cast<std::size_t>(index)); }
  /// True while the group has a signal ticked (else its chart is hidden).
  bool group_shown(int group) const;

  /// The title, the stack of charts and the band's note, without the signal list: what an
  /// export saves (a figure for a page has no check boxes).
  QWidget* page() const { return page_; }

  /// Asks for a file name and saves the whole stack there (PNG, SVG or PDF); every chart's
  /// context menu offers it.
  void ExportWithDialog();

 signals:
  void BandToggled(bool shown);

 private:
  void Show(const bps::Trajectory& trajectory, std::vector<TimeSignal> shown,
            const std::vector<double>& outputs, int output_dim, const QStringList& band_names);
  void Rebuild(std::vector<TimeSignal> shown);
  void OnItemChanged(QListWidgetItem* item);
  void FitVisible();
  void AlignPlotAreas();
  void UpdateBandVisibility();
  void RemoveBand();

  QWidget* page_ = nullptr;
  QLabel* title_ = nullptr;
  QVBoxLayout* stack_ = nullptr;
  QLabel* empty_ = nullptr;  // shown while no signal is ticked
  QLabel* band_note_ = nullptr;  // under the charts while a band is drawn: what it is
  QListWidget* list_ = nullptr;
  QStringList default_signals_;
  std::vector<TimeSignal> signals_;
  std::vector<QLineSeries*> series_;
  std::vector<int> group_of_;
  std::vector<TimeGroupChart*> groups_;
  std::vector<double> low_;  // finite range of each signal, display unit
  std::vector<double> high_;
  double duration_ = 0.0;
  QStringList band_names_;
  std::vector<int> band_signal_;  // per trajectory signal b: its signal index, or -1
  QCheckBox* band_box_ = nullptr;
  std::vector<QAreaSeries*> band_areas_;  // per signal (nullptr without a band)
  std::vector<QLineSeries*> band_medians_;
  std::vector<double> band_low_;  // finite range of each signal's band, display unit
  std::vector<double> band_high_;
  int band_steps_ = 0;
  double band_duration_ = 0.0;  // the band's last time (s): longer when the point run failed
};

}  // namespace bps::widgets
