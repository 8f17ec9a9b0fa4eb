#include "plots/acceptance_plot.h"

#include <algorithm>

#include <QChart>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

#include "plots/series_decimation.h"

namespace bps::widgets {

std::vector<double> CumulativeAcceptance(const bool* accepted, int count) {
  std::vector<double> rate(static_cast<std::size_t>(std::max(count, 0)));
  int total = 0;
  for (int i = 0; i < count; ++i) {
    total += accepted[i] ? 1 : 0;
    rate[i] = static_cast<double>(total) / (i + 1);
  }
  return rate;
}

std::vector<double> WindowAcceptance(const bool* accepted, int count, int window) {
  window = std::max(window, 1);
  std::vector<double> rate(static_cast<std::size_t>(std::max(count, 0)));
  int in_window = 0;  // an integer running count: no drift over 50,000 steps
  for (int i = 0; i < count; ++i) {
    in_window += accepted[i] ? 1 : 0;
    if (i >= window) in_window -= accepted[i - window] ? 1 : 0;
    rate[i] = static_cast<double>(in_window) / std::min(i + 1, window);
  }
  return rate;
}

AcceptancePlot::AcceptancePlot(QWidget* parent)
    : ChartPlot(parent), cumulative_(new QLineSeries(this)), windowed_(new QLineSeries(this)) {
  windowed_->setName(tr("last %n proposals", nullptr, window_));
  QPen window_pen(QColor(31, 119, 180, 160));
  windowed_->setPen(window_pen);
  cumulative_->setName(tr("cumulative"));
  QPen cumulative_pen(QColor(200, 40, 40));
  cumulative_pen.setWidthF(2.0);
  cumulative_->setPen(cumulative_pen);
  AddSeries(windowed_);
  AddSeries(cumulative_);
  SetTitle(tr("Acceptance rate"));
  SetAxisTitles(tr("iteration"), tr("acceptance rate"));
  SetNiceRange(y_axis(), 0.0, 1.0);
}

void AcceptancePlot::SetData(const bool* accepted, int count, int first_iteration) {
  count = std::max(count, 0);
  const int columns = DecimationColumns();
  const std::vector<double> cumulative = CumulativeAcceptance(accepted, count);
  const std::vector<double> windowed = WindowAcceptance(accepted, count, window_);
  cumulative_->replace(
      ToPointList(DecimateMinMax(cumulative.data(), count, first_iteration, columns)));
  windowed_->replace(ToPointList(DecimateMinMax(windowed.data(), count, first_iteration, columns)));
  SetNiceRange(x_axis(), first_iteration, first_iteration + std::max(count - 1, 1));
}

void AcceptancePlot::SetWindow(int proposals) {
  window_ = std::max(proposals, 1);
  windowed_->setName(tr("last %n proposals", nullptr, window_));
}

}  // namespace bps::widgets
