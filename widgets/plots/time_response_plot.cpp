#include "plots/time_response_plot.h"

#include <algorithm>
#include <limits>

#include <QAction>
#include <QAreaSeries>
#include <QBoxLayout>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QFileDialog>
#include <QLabel>
#include <QLineSeries>
#include <QListWidget>
#include <QMessageBox>
#include <QPen>
#include <QSignalBlocker>
#include <QValueAxis>

#include "export/plot_export.h"
#include "export/signal_units.h"
#include "plots/series_decimation.h"
#include "plots/time_group_chart.h"

namespace bps::widgets {
namespace {

// Colours by place in the chart (a chart of e_x and e_y, another of tau1 and tau2: x blue, y
// orange in both), ten apart so that a chart of many signals still tells them apart; the
// reward black.
QPen SignalPen(const TimeSignal& signal, int place) {
  static const QColor kColours[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},
                                    {214, 39, 40},  {148, 103, 189}, {140, 86, 75},
                                    {227, 119, 194}, {127, 127, 127}, {188, 189, 34},
                                    {23, 190, 207}};
  if (signal.source == TimeSignal::Source::kReward) return QPen(Qt::black, 1.5);
  return QPen(kColours[place % 10], 2.0);
}

// What identifies a set of signals: when it stays, the ticks stay.
QStringList Key(const std::vector<TimeSignal>& list) {
  QStringList key;
  for (const TimeSignal& signal : list) {
    key.append(signal.name + u'|' + signal.si_unit + u'|' + signal.unit + u'|' +
               QString::number(static_cast<int>(signal.source)));
  }
  return key;
}

}  // namespace

TimeResponsePlot::TimeResponsePlot(QWidget* parent) : QWidget(parent), list_(new QListWidget(this)) {
  // The title over the stack of charts on the left, the list of signals on the right.
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  // The charts' page is its own widget: what an export saves, without the list beside it.
  page_ = new QWidget(this);
  auto* column = new QVBoxLayout(page_);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(2);
  title_ = new QLabel(tr("Test run"), page_);
  title_->setAlignment(Qt::AlignCenter);
  title_->setWordWrap(true);
  QFont bold = title_->font();
  bold.setBold(true);
  title_->setFont(bold);
  column->addWidget(title_, 0);
  stack_ = new QVBoxLayout();
  stack_->setSpacing(0);
  column->addLayout(stack_, 1);
  empty_ = new QLabel(tr("Tick a signal in the list to show it."), page_);
  empty_->setAlignment(Qt::AlignCenter);
  column->addWidget(empty_, 1);
  band_note_ = new QLabel(page_);
  band_note_->setAlignment(Qt::AlignCenter);
  band_note_->setWordWrap(true);
  band_note_->hide();
  column->addWidget(band_note_, 0);
  row->addWidget(page_, 1);
  auto* side = new QVBoxLayout();
  side->addWidget(list_, 1);
  band_box_ = new QCheckBox(tr("posterior band"), this);
  band_box_->setToolTip(
      tr("Noise-free test runs of posterior draws after burn-in: their median (dotted) and "
         "90% band (shaded) beside the point estimate's run"));
  band_box_->setChecked(true);
  band_box_->setEnabled(false);  // until a band arrives
  side->addWidget(band_box_, 0);
  row->addLayout(side, 0);
  connect(band_box_, &QCheckBox::toggled, this, [this](bool on) {
    UpdateBandVisibility();
    FitVisible();
    emit BandToggled(on);
  });
  list_->setToolTip(tr("Tick the signals to show"));
  list_->setMaximumWidth(180);
  connect(list_, &QListWidget::itemChanged, this, &TimeResponsePlot::OnItemChanged);
  FitVisible();
}

void TimeResponsePlot::SetTrajectory(const bps::Trajectory& trajectory, const bps::Plant& plant,
                                     const std::string& plant_type) {
  QStringList state_names, state_units, action_names, action_units;
  for (const bps::SignalInfo& signal : plant.StateSignals()) {
    state_names.append(QString::fromStdString(signal.name));
    state_units.append(QString::fromStdString(signal.unit));
  }
  for (const bps::SignalInfo& signal : plant.ActionSignals()) {
    action_names.append(QString::fromStdString(signal.name));
    action_units.append(QString::fromStdString(signal.unit));
  }
  // Outputs only of the plant's own trajectories (another plant's columns mean nothing to it).
  const bool fits =
      trajectory.state_dim == plant.state_dim() && trajectory.action_dim == plant.action_dim();
  const std::vector<bps::SignalInfo> output_info =
      fits ? plant.OutputSignals() : std::vector<bps::SignalInfo>{};
  const std::vector<double> outputs = fits ? TrajectoryOutputs(trajectory, plant)
                                           : std::vector<double>{};
  QStringList band_names = state_names.mid(0, trajectory.state_dim);
  for (int k = static_cast<int>(band_names.size()); k < trajectory.state_dim; ++k) {
    band_names.append(QStringLiteral("s%1").arg(k + 1));
  }
  for (int j = 0; j < trajectory.action_dim; ++j) {
    band_names.append(j < action_names.size() ? action_names[j] : QStringLiteral("a%1").arg(j + 1));
  }
  band_names.append(QStringLiteral("reward"));
  Show(trajectory,
       MakeTimeSignals(trajectory.state_dim, trajectory.action_dim, state_names, state_units,
                       action_names, action_units, output_info, plant_type),
       outputs, static_cast<int>(output_info.size()), band_names);
}

void TimeResponsePlot::SetTrajectory(const bps::Trajectory& trajectory,
                                     const QStringList& state_names,
                                     const QStringList& action_names, const QStringList& units,
                                     const std::string& plant_type) {
  QStringList names, state_units, action_units;
  for (int k = 0; k < trajectory.state_dim; ++k) {
    names.append(k < state_names.size() ? state_names[k] : QStringLiteral("s%1").arg(k + 1));
    state_units.append(k < units.size() ? units[k] : SignalUnit(names.back()));
  }
  for (int j = 0; j < trajectory.action_dim; ++j) {
    names.append(j < action_names.size() ? action_names[j] : QStringLiteral("a%1").arg(j + 1));
    const int u = trajectory.state_dim + j;
    action_units.append(u < units.size() ? units[u] : SignalUnit(names.back()));
  }
  QStringList band_names = names;
  band_names.append(QStringLiteral("reward"));
  Show(trajectory,
       MakeTimeSignals(trajectory.state_dim, trajectory.action_dim, names.mid(0, trajectory.state_dim),
                       state_units, names.mid(trajectory.state_dim), action_units, {}, plant_type),
       {}, 0, band_names);
}

void TimeResponsePlot::Show(const bps::Trajectory& trajectory, std::vector<TimeSignal> shown,
                            const std::vector<double>& outputs, int output_dim,
                            const QStringList& band_names) {
  if (Key(shown) != Key(signals_) || groups_.empty()) Rebuild(std::move(shown));
  band_names_ = band_names;
  // The band's signal b is a state, an action or the reward, in the trajectory's order.
  band_signal_.assign(static_cast<std::size_t>(band_names_.size()), -1);
  for (int s = 0; s < signal_count(); ++s) {
    const TimeSignal& signal = signals_[static_cast<std::size_t>(s)];
    int b = -1;
    if (signal.source == TimeSignal::Source::kState) b = signal.index;
    if (signal.source == TimeSignal::Source::kAction) b = trajectory.state_dim + signal.index;
    if (signal.source == TimeSignal::Source::kReward) {
      b = trajectory.state_dim + trajectory.action_dim;
    }
    if (b >= 0 && b < static_cast<int>(band_signal_.size())) band_signal_[b] = s;
  }

  const int steps = trajectory.steps();
  std::vector<double> time(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) time[i] = i * trajectory.dt;
  duration_ = steps > 1 ? time.back() : 0.0;
  low_.assign(series_.size(), std::numeric_limits<double>::quiet_NaN());
  high_ = low_;
  for (int s = 0; s < signal_count(); ++s) {
    const std::vector<double> values =
        DisplayValues(trajectory, signals_[static_cast<std::size_t>(s)], outputs, output_dim);
    const int columns = groups_[static_cast<std::size_t>(signal_group(s))]->DecimationColumns();
    series_[s]->replace(ToPointList(DecimateMinMax(time.data(), values.data(), steps, columns)));
    FiniteMinMax(values.data(), steps, &low_[s], &high_[s]);
  }
  FitVisible();
}

void TimeResponsePlot::Rebuild(std::vector<TimeSignal> shown) {
  RemoveBand();  // of the old signals
  band_steps_ = 0;
  band_duration_ = 0.0;
  band_box_->setEnabled(false);
  band_box_->setText(tr("posterior band"));
  for (TimeGroupChart* chart : groups_) delete chart;  // and its series
  groups_.clear();
  series_.clear();
  group_of_.clear();
  const QSignalBlocker blocker(list_);
  list_->clear();
  signals_ = std::move(shown);

  bool any_default = false;
  for (const TimeSignal& signal : signals_) {
    any_default = any_default || default_signals_.contains(signal.name);
  }
  std::vector<QString> keys;  // of groups_
  std::vector<int> places;    // signals in each group so far
  for (const TimeSignal& signal : signals_) {
    const auto found = std::find(keys.begin(), keys.end(), signal.group());
    auto group = static_cast<int>(found - keys.begin());
    if (found == keys.end()) {
      auto* chart = new TimeGroupChart(page_);
      // Its context menu saves the whole stack, not one chart of it.
      for (QAction* action : chart->chart_view()->actions()) {
        chart->chart_view()->removeAction(action);
      }
      auto* export_action = new QAction(tr("Export this plot (PNG, SVG, PDF)…"), chart);
      connect(export_action, &QAction::triggered, this, &TimeResponsePlot::ExportWithDialog);
      chart->chart_view()->addAction(export_action);
      stack_->addWidget(chart, 1);
      groups_.push_back(chart);
      keys.push_back(signal.group());
      places.push_back(0);
    }
    TimeGroupChart* chart = groups_[static_cast<std::size_t>(group)];
    auto* series = new QLineSeries(chart);
    series->setName(signal.source == TimeSignal::Source::kReward ? tr("reward") : signal.label());
    series->setPen(SignalPen(signal, places[static_cast<std::size_t>(group)]++));
    chart->AddSeries(series);
    const bool movable = signal.source == TimeSignal::Source::kState ||
                         signal.source == TimeSignal::Source::kAction;
    const bool shown = signal.source != TimeSignal::Source::kReward &&
                       (any_default ? default_signals_.contains(signal.name) : movable);
    series->setVisible(shown);
    series_.push_back(series);
    group_of_.push_back(group);
    auto* item = new QListWidgetItem(series->name(), list_);
    item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
    item->setCheckState(shown ? Qt::Checked : Qt::Unchecked);
  }
  band_areas_.assign(series_.size(), nullptr);
  band_medians_.assign(series_.size(), nullptr);
  band_low_.assign(series_.size(), std::numeric_limits<double>::quiet_NaN());
  band_high_ = band_low_;
}

QStringList TimeResponsePlot::signal_names() const {
  QStringList names;
  for (const TimeSignal& signal : signals_) names.append(signal.name);
  return names;
}

ChartPlot* TimeResponsePlot::group_chart(int group) const {
  return groups_.at(static_cast<std::size_t>(group));
}

bool TimeResponsePlot::group_shown(int group) const {
  return !groups_.at(static_cast<std::size_t>(group))->isHidden();
}

void TimeResponsePlot::RemoveBand() {
  for (std::size_t s = 0; s < band_areas_.size(); ++s) {
    if (band_areas_[s] != nullptr) {
      band_areas_[s]->chart()->removeSeries(band_areas_[s]);
      delete band_areas_[s];  // its upper and lower lines are its children
    }
    if (band_medians_[s] != nullptr) {
      band_medians_[s]->chart()->removeSeries(band_medians_[s]);
      delete band_medians_[s];
    }
  }
  band_areas_.assign(series_.size(), nullptr);
  band_medians_.assign(series_.size(), nullptr);
  band_low_.assign(series_.size(), std::numeric_limits<double>::quiet_NaN());
  band_high_ = band_low_;
  band_note_->hide();
}

void TimeResponsePlot::SetBand(int steps, int band_signals, double dt,
                               const std::vector<double>& median, const std::vector<double>& low,
                               const std::vector<double>& high, int draws) {
  RemoveBand();
  const auto size = static_cast<std::size_t>(std::max(steps, 0)) * std::max(band_signals, 0);
  if (steps <= 0 || band_signals != static_cast<int>(band_signal_.size()) ||
      median.size() != size || low.size() != size || high.size() != size) {
    band_steps_ = 0;
    band_duration_ = 0.0;
    band_box_->setEnabled(false);
    band_box_->setText(tr("posterior band"));
    FitVisible();
    return;
  }
  band_steps_ = steps;
  band_duration_ = (steps - 1) * dt;
  band_box_->setEnabled(true);
  band_box_->setText(tr("posterior band (%1 draws)").arg(draws));
  band_note_->setText(
      tr("shaded: 90% band of %1 posterior draws' test runs; dotted: their median").arg(draws));
  std::vector<double> time(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) time[i] = i * dt;
  std::vector<double> m(time.size()), lo(time.size()), hi(time.size());
  for (int b = 0; b < band_signals; ++b) {
    const int s = band_signal_[static_cast<std::size_t>(b)];
    if (s < 0) continue;  // "t" has no band
    const double scale = signals_[static_cast<std::size_t>(s)].scale;
    for (int i = 0; i < steps; ++i) {
      const auto at = static_cast<std::size_t>(i) * band_signals + b;
      m[i] = median[at] * scale;
      lo[i] = low[at] * scale;
      hi[i] = high[at] * scale;
    }
    const TimeGroupChart::Band band =
        groups_[static_cast<std::size_t>(signal_group(s))]->AddBand(
            time, m, lo, hi, series_[s]->pen().color(), series_[s]->name());
    band_areas_[s] = band.area;
    band_medians_[s] = band.median;
    band_low_[s] = band.low;
    band_high_[s] = band.high;
  }
  // The point estimate's lines stay on top of the band.
  for (int s = 0; s < signal_count(); ++s) {
    QLineSeries* series = series_[s];
    TimeGroupChart* chart = groups_[static_cast<std::size_t>(signal_group(s))];
    const bool visible = series->isVisible();
    chart->chart()->removeSeries(series);
    chart->AddSeries(series);
    series->setVisible(visible);
  }
  UpdateBandVisibility();
  FitVisible();
}

void TimeResponsePlot::SetBandShown(bool shown) { band_box_->setChecked(shown); }
bool TimeResponsePlot::band_shown() const { return band_box_->isChecked(); }

QAreaSeries* TimeResponsePlot::band_area(int signal) const {
  if (signal < 0 || signal >= static_cast<int>(band_areas_.size())) return nullptr;
  return band_areas_[static_cast<std::size_t>(signal)];
}

QLineSeries* TimeResponsePlot::band_median(int signal) const {
  if (signal < 0 || signal >= static_cast<int>(band_medians_.size())) return nullptr;
  return band_medians_[static_cast<std::size_t>(signal)];
}

void TimeResponsePlot::UpdateBandVisibility() {
  bool any = false;
  for (std::size_t s = 0; s < band_areas_.size(); ++s) {
    if (band_areas_[s] == nullptr) continue;
    const bool shown = band_box_->isChecked() && series_[s]->isVisible();
    band_areas_[s]->setVisible(shown);
    band_medians_[s]->setVisible(shown);
    any = any || shown;
  }
  band_note_->setVisible(any);
}

void TimeResponsePlot::SetDefaultSignals(const QStringList& names) { default_signals_ = names; }

void TimeResponsePlot::SetSource(int iteration, const std::vector<double>& theta) {
  // A long theta (the ballbot's 30 gains) would run off the title: its first four and a count.
  constexpr std::size_t kShownValues = 6;
  QStringList parts;
  for (std::size_t k = 0; k < theta.size(); ++k) {
    if (theta.size() > kShownValues && k == 4) {
      parts.append(tr("… %n values in all", nullptr, static_cast<int>(theta.size())));
      break;
    }
    parts.append(QString::number(theta[k], 'g', 4));
  }
  title_->setText(
      tr("Test run at iteration %1, \u03b8 = (%2)").arg(iteration).arg(parts.join(u", ")));
}

QString TimeResponsePlot::title() const { return title_->text(); }

void TimeResponsePlot::SetSignalVisible(int index, bool visible) {
  list_->item(index)->setCheckState(visible ? Qt::Checked : Qt::Unchecked);  // -> OnItemChanged
}

bool TimeResponsePlot::signal_visible(int index) const {
  return series_.at(static_cast<std::size_t>(index))->isVisible();
}

void TimeResponsePlot::OnItemChanged(QListWidgetItem* item) {
  const int index = list_->row(item);
  if (index < 0 || index >= signal_count()) return;
  series_[index]->setVisible(item->checkState() == Qt::Checked);
  UpdateBandVisibility();
  FitVisible();
}

void TimeResponsePlot::FitVisible() {
  // The band shown may run longer than the point estimate's run (which failed early).
  const double end = band_box_->isChecked() ? std::max(duration_, band_duration_) : duration_;
  int bottom = -1;
  for (int g = 0; g < group_count(); ++g) {
    TimeGroupChart* chart = groups_[static_cast<std::size_t>(g)];
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    QStringList shown_names;
    QString unit;
    for (int s = 0; s < signal_count(); ++s) {
      if (signal_group(s) != g || !series_[s]->isVisible()) continue;
      const bool reward = signals_[s].source == TimeSignal::Source::kReward;
      shown_names.append(reward ? tr("reward") : signals_[s].name);
      unit = signals_[s].unit;
      if (low_[s] <= high_[s]) {  // skips NaN ranges
        low = std::min(low, low_[s]);
        high = std::max(high, high_[s]);
      }
      // The band shown widens the range it needs.
      const auto b = static_cast<std::size_t>(s);
      if (band_box_->isChecked() && band_areas_[b] != nullptr && band_low_[b] <= band_high_[b]) {
        low = std::min(low, band_low_[b]);
        high = std::max(high, band_high_[b]);
      }
    }
    chart->setVisible(!shown_names.isEmpty());
    if (shown_names.isEmpty()) continue;
    bottom = g;
    // The axis names what it holds while that fits ("e_x, e_y [mm]"), else its unit alone.
    constexpr int kNamedSignals = 3;
    const QString what = shown_names.size() <= kNamedSignals ? shown_names.join(u", ")
                                                             : tr("%n signals", nullptr,
                                                                  shown_names.size());
    chart->y_axis()->setTitleText(unit.isEmpty() ? what : tr("%1 [%2]").arg(what, unit));
    TimeGroupChart::SetPaddedRange(chart->y_axis(), low, high);
    TimeGroupChart::SetNiceRange(chart->x_axis(), 0.0, end > 0.0 ? end : 1.0);
  }
  // One time axis for the stack: its title under the bottom chart only. Every chart keeps its
  // tick labels: they reserve the same room at the right end in each, so the plot areas end
  // at the same x (and a chart in the middle of the stack still reads on its own).
  for (int g = 0; g < group_count(); ++g) {
    QValueAxis* x = groups_[static_cast<std::size_t>(g)]->x_axis();
    x->setTitleText(g == bottom ? tr("time [s]") : QString());
    x->setTitleVisible(g == bottom);
  }
  empty_->setVisible(bottom < 0);
  AlignPlotAreas();
}

void TimeResponsePlot::AlignPlotAreas() {
  // Stacked charts share the time axis only if their plot areas start at the same x.
  int widest = 0;
  std::vector<int> widths(groups_.size(), 0);
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    if (groups_[g]->isHidden()) continue;
    widths[g] = groups_[g]->TickLabelWidth();
    widest = std::max(widest, widths[g]);
  }
  for (std::size_t g = 0; g < groups_.size(); ++g) groups_[g]->SetLeftPadding(widest - widths[g]);
}

void TimeResponsePlot::ExportWithDialog() {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export plot"), QStringLiteral("time_response.png"),
      tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"));
  if (path.isEmpty()) return;
  QString error;
  if (!ExportChart(page_, path, &error)) QMessageBox::warning(this, tr("Export plot"), error);
}

}  // namespace bps::widgets
