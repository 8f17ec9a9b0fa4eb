#include "plots/smc_stage_histogram_plot.h"

#include <algorithm>
#include <cmath>

#include <QChart>
#include <QLegend>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

namespace bps::widgets {

int SmcStageHistogramPlot::BinCount(int samples) {
  return std::clamp(static_cast<int>(std::lround(std::sqrt(std::max(samples, 0)))), kMinBins,
                    kMaxBins);
}

QColor SmcStageColor(int i, int count) {
  const double t = count > 1 ? static_cast<double>(i) / (count - 1) : 1.0;
  // Saturation up and value down along the run: pale blue to dark navy, told apart in grey too.
  return QColor::fromHsvF(0.60f, static_cast<float>(0.25 + 0.70 * t),
                          static_cast<float>(0.95 - 0.55 * t));
}

SmcStageHistogramPlot::SmcStageHistogramPlot(QWidget* parent) : ChartPlot(parent) {
  lines_.reserve(kMaxStages);
  for (int i = 0; i < kMaxStages; ++i) {
    auto* line = new QLineSeries(this);
    AddSeries(line);
    line->setVisible(false);
    lines_.push_back(line);
  }
  // One legend for all parameters' plots: the page's (SmcStagePage), which names the stages;
  // in each plot it would take half of a narrow chart. The density's values say little (its
  // shape does): no tick labels, room for the data.
  chart()->legend()->hide();
  y_axis()->setLabelsVisible(false);
  SetAxisTitles(tr("value"), QString());
}

void SmcStageHistogramPlot::SetParameter(const QString& name, const QString& unit) {
  unit_ = unit;
  SetTitle(name);
  // The density has no tick labels, and no title either: Qt 6.4 leaves a label-less axis's
  // title no room and draws it as "…" (seen on the workbench's Stages tab).
  SetAxisTitles(unit.isEmpty() ? name : tr("%1 [%2]").arg(name, unit), QString());
}

QLineSeries* SmcStageHistogramPlot::stage_series(int i) const {
  if (i < 0 || i >= static_cast<int>(shown_.size())) return nullptr;
  return lines_[static_cast<std::size_t>(i)];
}

int SmcStageHistogramPlot::stage_samples(int i) const {
  if (i < 0 || i >= static_cast<int>(samples_.size())) return 0;
  return samples_[static_cast<std::size_t>(i)];
}

void SmcStageHistogramPlot::SetStages(const double* values, int count, const SmcStageTable& table,
                                      const std::vector<int>& stages) {
  shown_.clear();
  samples_.clear();
  const int drawn = std::min(static_cast<int>(stages.size()), kMaxStages);
  // The stages kept: the newest ones when more are asked than fit.
  const std::vector<int> kept(stages.end() - drawn, stages.end());
  double x_low = INFINITY;
  double x_high = -INFINITY;
  double y_high = 0.0;
  for (int j = 0; j < kMaxStages; ++j) {
    QLineSeries* line = lines_[static_cast<std::size_t>(j)];
    if (j >= drawn || kept[static_cast<std::size_t>(j)] < 0 ||
        kept[static_cast<std::size_t>(j)] >= table.size()) {
      line->clear();
      line->setVisible(false);
      continue;
    }
    const auto s = static_cast<std::size_t>(kept[static_cast<std::size_t>(j)]);
    std::vector<double> sample;
    const int end = std::min(table.first_row[s] + table.rows[s], count);
    for (int r = std::max(table.first_row[s], 0); r < end; ++r) {
      if (std::isfinite(values[r])) sample.push_back(values[r]);
    }
    shown_.push_back(table.stage[s]);
    samples_.push_back(static_cast<int>(sample.size()));
    line->setName(tr("stage %1, β %2").arg(table.stage[s]).arg(table.beta[s], 0, 'g', 3));
    QPen pen(SmcStageColor(j, drawn));
    pen.setWidthF(j + 1 == drawn ? 2.5 : 1.8);
    line->setPen(pen);
    line->setVisible(true);
    if (sample.empty()) {
      line->clear();
      continue;
    }
    const auto [min_it, max_it] = std::minmax_element(sample.begin(), sample.end());
    double low = *min_it;
    double high = *max_it;
    if (!(high > low)) {  // one value: a bar of unit width around it (no zero-width bins)
      low -= 0.5;
      high += 0.5;
    }
    const int bins = BinCount(static_cast<int>(sample.size()));
    const double width = (high - low) / bins;
    std::vector<double> counts(static_cast<std::size_t>(bins), 0.0);
    for (double v : sample) {
      const int b = std::clamp(static_cast<int>(std::floor((v - low) / width)), 0, bins - 1);
      counts[static_cast<std::size_t>(b)] += 1.0;
    }
    // The outline of the bars: up and down at every edge, from and back to zero.
    QList<QPointF> points;
    points.reserve(2 * bins + 2);
    points.append(QPointF(low, 0.0));
    for (int b = 0; b < bins; ++b) {
      const double density = counts[static_cast<std::size_t>(b)] / (sample.size() * width);
      points.append(QPointF(low + b * width, density));
      points.append(QPointF(low + (b + 1) * width, density));
      y_high = std::max(y_high, density);
    }
    points.append(QPointF(high, 0.0));
    line->replace(points);
    x_low = std::min(x_low, low);
    x_high = std::max(x_high, high);
  }
  if (x_low < x_high) {
    SetPaddedRange(x_axis(), x_low, x_high);
    // Three ticks (both ends and the middle): a quarter-window plot cuts five or more labels
    // to "-...".
    x_axis()->setTickCount(3);
  }
  SetNiceRange(y_axis(), 0.0, y_high > 0.0 ? y_high : 1.0);
}

}  // namespace bps::widgets
