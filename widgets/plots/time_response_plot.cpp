#include "plots/time_response_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QAreaSeries>
#include <QBoxLayout>
#include <QChart>
#include <QCheckBox>
#include <QLegend>
#include <QLegendMarker>
#include <QChartView>
#include <QLineSeries>
#include <QListWidget>
#include <QPen>
#include <QSignalBlocker>
#include <QValueAxis>

#include "export/signal_units.h"
#include "plots/series_decimation.h"

namespace bps::widgets {
namespace {

// Colours by role: the states in a ten-colour sequence (so that a 10-state plant's tilts
// phi_x and phi_y differ), the actions dashed in colours of their own, the reward black. The
// chart theme's five colours would repeat among 14 signals: phi_x and tau_1 alike.
QPen SignalPen(int signal, int state_dim, int action_dim) {
  static const QColor kStates[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},
                                   {214, 39, 40},  {148, 103, 189}, {140, 86, 75},
                                   {227, 119, 194}, {127, 127, 127}, {188, 189, 34},
                                   {23, 190, 207}};
  static const QColor kActions[] = {{213, 94, 0}, {204, 121, 167}, {120, 80, 40},
                                    {0, 158, 115}};
  if (signal < state_dim) return QPen(kStates[signal % 10], 2.0);
  if (signal < state_dim + action_dim) {
    return QPen(kActions[(signal - state_dim) % 4], 2.0, Qt::DashLine);
  }
  return QPen(Qt::black, 1.5);
}

// Half the span of a range that holds [low, high] symmetrically about zero.
double SymmetricHalf(double low, double high) {
  return std::max(std::abs(low), std::abs(high));
}

}  // namespace

TimeResponsePlot::TimeResponsePlot(QWidget* parent)
    : ChartPlot(parent), list_(new QListWidget(this)), action_axis_(new QValueAxis(this)) {
  // The chart on the left, the list of signals on the right.
  auto* outer = static_cast<QBoxLayout*>(layout());
  outer->removeWidget(chart_view());
  auto* row = new QHBoxLayout();
  row->addWidget(chart_view(), 1);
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
  outer->addLayout(row);
  connect(band_box_, &QCheckBox::toggled, this, [this](bool on) {
    UpdateBandVisibility();
    FitVisible();
    emit BandToggled(on);
  });
  list_->setToolTip(tr("Tick the signals to show"));
  list_->setMaximumWidth(180);
  connect(list_, &QListWidget::itemChanged, this, &TimeResponsePlot::OnItemChanged);
  chart()->addAxis(action_axis_, Qt::AlignRight);
  action_axis_->setTitleText(tr("action (SI units)"));
  action_axis_->setVisible(false);
  SetTitle(tr("Test run"));
  SetAxisTitles(tr("time [s]"), tr("value (SI units)"));
}

void TimeResponsePlot::SetTrajectory(const bps::Trajectory& trajectory,
                                     const QStringList& state_names,
                                     const QStringList& action_names, const QStringList& units) {
  QStringList names;
  for (int k = 0; k < trajectory.state_dim; ++k) {
    names.append(k < state_names.size() ? state_names[k] : QStringLiteral("s%1").arg(k + 1));
  }
  for (int j = 0; j < trajectory.action_dim; ++j) {
    names.append(j < action_names.size() ? action_names[j] : QStringLiteral("a%1").arg(j + 1));
  }
  names.append(QStringLiteral("reward"));

  if (names != names_) {
    ClearBand();  // of the old signals
    // New signals: rebuild the series and the list.
    for (QLineSeries* series : series_) {
      chart()->removeSeries(series);
      delete series;
    }
    series_.clear();
    const QSignalBlocker blocker(list_);
    list_->clear();
    names_ = names;
    state_dim_ = trajectory.state_dim;
    action_dim_ = trajectory.action_dim;
    bool any_default = false;
    for (const QString& name : default_signals_) any_default = any_default || names_.contains(name);
    for (int s = 0; s < names_.size(); ++s) {
      const bool is_reward = s == names_.size() - 1;
      const bool is_action = s >= state_dim_ && !is_reward;
      auto* series = new QLineSeries(this);
      const QString label = s < units.size() ? SignalLabel(names_[s], units[s])
                                             : SignalLabel(names_[s]);
      series->setName(is_reward ? tr("reward") : label);
      series->setPen(SignalPen(s, state_dim_, action_dim_));
      if (is_action) {
        chart()->addSeries(series);
        series->attachAxis(x_axis());
        series->attachAxis(action_axis_);
      } else {
        AddSeries(series);
      }
      const bool shown = !is_reward && (!any_default || default_signals_.contains(names_[s]));
      series->setVisible(shown);
      series_.push_back(series);
      auto* item = new QListWidgetItem(series->name(), list_);
      item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
      item->setCheckState(shown ? Qt::Checked : Qt::Unchecked);
    }
    // The action axis names the actions' unit when they share one.
    QStringList action_units;
    for (int j = 0; j < action_dim_; ++j) {
      const int s = state_dim_ + j;
      action_units.append(s < units.size() ? units[s] : SignalUnit(names_[s]));
    }
    action_units.removeDuplicates();
    action_axis_->setTitleText(action_units.size() == 1 && !action_units.front().isEmpty()
                                   ? tr("action [%1]").arg(action_units.front())
                                   : tr("action (SI units)"));
  }

  const int steps = trajectory.steps();
  const int columns = DecimationColumns();
  std::vector<double> time(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) time[i] = i * trajectory.dt;
  duration_ = steps > 1 ? time.back() : 0.0;
  std::vector<double> values(static_cast<std::size_t>(steps));
  low_.assign(series_.size(), std::numeric_limits<double>::quiet_NaN());
  high_ = low_;
  for (int s = 0; s < signal_count(); ++s) {
    for (int i = 0; i < steps; ++i) {
      if (s < trajectory.state_dim) {
        values[i] = trajectory.states[static_cast<std::size_t>(i) * trajectory.state_dim + s];
      } else if (s < trajectory.state_dim + trajectory.action_dim) {
        const int j = s - trajectory.state_dim;
        values[i] = trajectory.actions[static_cast<std::size_t>(i) * trajectory.action_dim + j];
      } else {
        values[i] = trajectory.rewards[static_cast<std::size_t>(i)];
      }
    }
    series_[s]->replace(ToPointList(DecimateMinMax(time.data(), values.data(), steps, columns)));
    FiniteMinMax(values.data(), steps, &low_[s], &high_[s]);
  }
  FitVisible();
}

void TimeResponsePlot::SetBand(int steps, int band_signals, double dt,
                               const std::vector<double>& median, const std::vector<double>& low,
                               const std::vector<double>& high, int draws) {
  for (QAreaSeries* area : band_areas_) {
    chart()->removeSeries(area);
    delete area;  // its upper and lower lines are its children
  }
  for (QLineSeries* line : band_medians_) {
    chart()->removeSeries(line);
    delete line;
  }
  band_areas_.clear();
  band_medians_.clear();
  band_low_.clear();
  band_high_.clear();
  const auto size = static_cast<std::size_t>(std::max(steps, 0)) * std::max(band_signals, 0);
  if (steps <= 0 || band_signals != signal_count() || median.size() != size || low.size() != size ||
      high.size() != size) {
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
  const int columns = DecimationColumns();
  std::vector<double> time(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) time[i] = i * dt;
  std::vector<double> m(time.size()), lo(time.size()), hi(time.size());
  band_low_.assign(static_cast<std::size_t>(band_signals), std::nan(""));
  band_high_ = band_low_;
  for (int s = 0; s < band_signals; ++s) {
    for (int i = 0; i < steps; ++i) {
      const auto at = static_cast<std::size_t>(i) * band_signals + s;
      m[i] = median[at];
      lo[i] = low[at];
      hi[i] = high[at];
    }
    const bool is_action = s >= state_dim_ && s < state_dim_ + action_dim_;
    QValueAxis* axis = is_action ? action_axis_ : y_axis();
    const QColor colour = SignalPen(s, state_dim_, action_dim_).color();
    // The band's outline is every step (a band is smooth; decimating its two edges apart would
    // pair points of different times).
    auto* upper = new QLineSeries();
    auto* lower = new QLineSeries();
    QList<QPointF> up, down;
    up.reserve(steps);
    down.reserve(steps);
    for (int i = 0; i < steps; ++i) {
      if (!std::isfinite(lo[i]) || !std::isfinite(hi[i])) continue;
      up.append(QPointF(time[i], hi[i]));
      down.append(QPointF(time[i], lo[i]));
    }
    upper->replace(up);
    lower->replace(down);
    auto* area = new QAreaSeries(upper, lower);
    upper->setParent(area);
    lower->setParent(area);
    QColor fill = colour;
    fill.setAlpha(45);
    area->setColor(fill);
    area->setBorderColor(Qt::transparent);
    area->setName(tr("%1: 90% band").arg(series_[s]->name()));
    chart()->addSeries(area);
    area->attachAxis(x_axis());
    area->attachAxis(axis);
    auto* line = new QLineSeries(this);
    QPen pen(colour, 1.5, Qt::DotLine);
    line->setPen(pen);
    line->setName(tr("%1: median").arg(series_[s]->name()));
    line->replace(ToPointList(DecimateMinMax(time.data(), m.data(), steps, columns)));
    chart()->addSeries(line);
    line->attachAxis(x_axis());
    line->attachAxis(axis);
    band_areas_.push_back(area);
    band_medians_.push_back(line);
    FiniteMinMax(lo.data(), steps, &band_low_[s], &band_high_[s]);
    double hl = 0.0, hh = 0.0;
    if (FiniteMinMax(hi.data(), steps, &hl, &hh)) {
      band_low_[s] = std::isfinite(band_low_[s]) ? std::min(band_low_[s], hl) : hl;
      band_high_[s] = std::isfinite(band_high_[s]) ? std::max(band_high_[s], hh) : hh;
    }
    // One legend entry per signal is the point estimate's; the box names the band.
    for (QLegendMarker* marker : chart()->legend()->markers(area)) marker->setVisible(false);
    for (QLegendMarker* marker : chart()->legend()->markers(line)) marker->setVisible(false);
  }
  // The point estimate's lines stay on top of the band.
  for (QLineSeries* series : series_) {
    const bool visible = series->isVisible();
    QAbstractAxis* axis = series->attachedAxes().size() > 1 ? series->attachedAxes().at(1) : y_axis();
    chart()->removeSeries(series);
    chart()->addSeries(series);
    series->attachAxis(x_axis());
    series->attachAxis(axis);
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
  for (std::size_t s = 0; s < band_areas_.size(); ++s) {
    const bool shown = band_box_->isChecked() && s < series_.size() && series_[s]->isVisible();
    band_areas_[s]->setVisible(shown);
    band_medians_[s]->setVisible(shown);
  }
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
  SetTitle(tr("Test run at iteration %1, \u03b8 = (%2)").arg(iteration).arg(parts.join(u", ")));
}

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
  // Left: the states and the reward; right: the actions.
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  double action_low = low;
  double action_high = high;
  bool any_action = false;
  for (int s = 0; s < signal_count(); ++s) {
    if (!series_[s]->isVisible()) continue;
    const bool is_action = s >= state_dim_ && s < state_dim_ + action_dim_;
    any_action = any_action || is_action;
    if (!(low_[s] <= high_[s])) continue;  // skips NaN ranges
    (is_action ? action_low : low) = std::min(is_action ? action_low : low, low_[s]);
    (is_action ? action_high : high) = std::max(is_action ? action_high : high, high_[s]);
    // The band shown widens the range it needs.
    const auto b = static_cast<std::size_t>(s);
    if (band_box_->isChecked() && b < band_low_.size() && band_low_[b] <= band_high_[b]) {
      (is_action ? action_low : low) = std::min(is_action ? action_low : low, band_low_[b]);
      (is_action ? action_high : high) = std::max(is_action ? action_high : high, band_high_[b]);
    }
  }
  action_axis_->setVisible(any_action);
  if (low <= high && action_low <= action_high) {
    // Both axes in use: each symmetric about zero, so that their zeros share one line and a
    // torque at 0 N m is not read as a tilt of 0.02 rad.
    const double half = SymmetricHalf(low, high);
    const double action_half = SymmetricHalf(action_low, action_high);
    SetPaddedRange(y_axis(), -half, half);
    SetPaddedRange(action_axis_, -action_half, action_half);
  } else {
    SetPaddedRange(y_axis(), low, high);
    SetPaddedRange(action_axis_, action_low, action_high);
  }
  // The band shown may run longer than the point estimate's run (which failed early).
  const double end = band_box_->isChecked() ? std::max(duration_, band_duration_) : duration_;
  SetNiceRange(x_axis(), 0.0, end > 0.0 ? end : 1.0);
}

}  // namespace bps::widgets
