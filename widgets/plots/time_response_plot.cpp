#include "plots/time_response_plot.h"

#include <algorithm>
#include <limits>

#include <QBoxLayout>
#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QListWidget>
#include <QSignalBlocker>
#include <QValueAxis>

#include "export/signal_units.h"
#include "plots/series_decimation.h"

namespace bps::widgets {

TimeResponsePlot::TimeResponsePlot(QWidget* parent)
    : ChartPlot(parent), list_(new QListWidget(this)) {
  // The chart on the left, the list of signals on the right.
  auto* outer = static_cast<QBoxLayout*>(layout());
  outer->removeWidget(chart_view());
  auto* row = new QHBoxLayout();
  row->addWidget(chart_view(), 1);
  row->addWidget(list_, 0);
  outer->addLayout(row);
  list_->setToolTip(tr("Tick the signals to show"));
  list_->setMaximumWidth(180);
  connect(list_, &QListWidget::itemChanged, this, &TimeResponsePlot::OnItemChanged);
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
    // New signals: rebuild the series and the list.
    for (QLineSeries* series : series_) {
      chart()->removeSeries(series);
      delete series;
    }
    series_.clear();
    const QSignalBlocker blocker(list_);
    list_->clear();
    names_ = names;
    for (int s = 0; s < names_.size(); ++s) {
      const bool is_reward = s == names_.size() - 1;
      auto* series = new QLineSeries(this);
      const QString label = s < units.size() ? SignalLabel(names_[s], units[s])
                                             : SignalLabel(names_[s]);
      series->setName(is_reward ? tr("reward") : label);
      AddSeries(series);
      series->setVisible(!is_reward);
      series_.push_back(series);
      auto* item = new QListWidgetItem(series->name(), list_);
      item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
      item->setCheckState(is_reward ? Qt::Unchecked : Qt::Checked);
    }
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

void TimeResponsePlot::SetSource(int iteration, const std::vector<double>& theta) {
  QStringList parts;
  for (double value : theta) parts.append(QString::number(value, 'g', 4));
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
  FitVisible();
}

void TimeResponsePlot::FitVisible() {
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (int s = 0; s < signal_count(); ++s) {
    if (!series_[s]->isVisible() || !(low_[s] <= high_[s])) continue;  // skips NaN ranges
    low = std::min(low, low_[s]);
    high = std::max(high, high_[s]);
  }
  SetPaddedRange(y_axis(), low, high);
  SetNiceRange(x_axis(), 0.0, duration_ > 0.0 ? duration_ : 1.0);
}

}  // namespace bps::widgets
