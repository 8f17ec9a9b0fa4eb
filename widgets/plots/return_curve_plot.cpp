#include "plots/return_curve_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QAreaSeries>
#include <QChart>
#include <QColor>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

#include "plots/series_decimation.h"

namespace bps::widgets {
namespace {

// Distinct colours for up to eight compared algorithms (then they repeat).
QColor CurveColor(int index) {
  static const QColor kColors[] = {{31, 119, 180},  {214, 39, 40},   {44, 160, 44},
                                   {255, 127, 14},  {148, 103, 189}, {140, 86, 75},
                                   {227, 119, 194}, {127, 127, 127}};
  return kColors[index % 8];
}

}  // namespace

CurveBand ComputeCurveBand(const std::vector<std::vector<double>>& runs) {
  CurveBand band;
  if (runs.empty()) return band;
  std::size_t length = runs.front().size();
  for (const auto& run : runs) length = std::min(length, run.size());
  band.mean.resize(length);
  band.sd.resize(length);
  for (std::size_t i = 0; i < length; ++i) {
    double sum = 0.0;
    int n = 0;
    for (const auto& run : runs) {
      if (!std::isfinite(run[i])) continue;
      sum += run[i];
      ++n;
    }
    const double mean = n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
    double squares = 0.0;
    for (const auto& run : runs) {
      if (std::isfinite(run[i])) squares += (run[i] - mean) * (run[i] - mean);
    }
    band.mean[i] = mean;
    band.sd[i] = n > 1 ? std::sqrt(squares / (n - 1)) : (n == 1 ? 0.0 : mean);  // NaN if n == 0
  }
  return band;
}

ReturnCurvePlot::ReturnCurvePlot(QWidget* parent)
    : ChartPlot(parent), single_(new QLineSeries(this)) {
  single_->setName(tr("run"));
  AddSeries(single_);
  SetAxisTitles(tr("iteration"), tr("log J_hat"));
}

void ReturnCurvePlot::SetSingleRun(const double* values, int count, int first_iteration) {
  ClearComparison();
  count = std::max(count, 0);
  single_->setVisible(true);
  single_->replace(
      ToPointList(DecimateMinMax(values, count, first_iteration, DecimationColumns())));
  double low = 0.0;
  double high = 1.0;
  FiniteMinMax(values, count, &low, &high);
  SetPaddedRange(y_axis(), low, high);
  SetNiceRange(x_axis(), first_iteration, first_iteration + std::max(count - 1, 1));
}

void ReturnCurvePlot::SetComparison(const std::vector<CurveRuns>& curves) {
  ClearComparison();
  single_->clear();
  single_->setVisible(false);
  const int columns = DecimationColumns();
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  int x_low = std::numeric_limits<int>::max();
  int x_high = std::numeric_limits<int>::min();
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const CurveBand band = ComputeCurveBand(curves[c].runs);
    const int n = static_cast<int>(band.mean.size());
    std::vector<double> upper(band.mean.size());
    std::vector<double> lower(band.mean.size());
    for (std::size_t i = 0; i < band.mean.size(); ++i) {
      upper[i] = band.mean[i] + band.sd[i];
      lower[i] = band.mean[i] - band.sd[i];
    }
    const int first = curves[c].first_iteration;
    const QColor color = CurveColor(static_cast<int>(c));

    auto* upper_series = new QLineSeries(this);
    auto* lower_series = new QLineSeries(this);
    // Decimation keeps each bound's extremes, so the band still covers every run's spread.
    upper_series->replace(ToPointList(DecimateMinMax(upper.data(), n, first, columns)));
    lower_series->replace(ToPointList(DecimateMinMax(lower.data(), n, first, columns)));
    auto* area = new QAreaSeries(upper_series, lower_series);
    area->setName(tr("%1 (mean \u00b1 1 sd)").arg(curves[c].name));
    QColor fill = color;
    fill.setAlpha(60);
    area->setColor(fill);
    area->setBorderColor(Qt::transparent);
    AddSeries(area);
    // One legend entry per algorithm (its mean line); the title says the bands are +- 1 sd.
    for (QLegendMarker* marker : chart()->legend()->markers(area)) marker->setVisible(false);

    auto* mean = new QLineSeries(this);
    mean->setName(curves[c].name);
    QPen pen(color);
    pen.setWidthF(2.0);
    mean->setPen(pen);
    mean->replace(ToPointList(DecimateMinMax(band.mean.data(), n, first, columns)));
    AddSeries(mean);
    means_.push_back(mean);
    bands_.push_back(area);

    double lo = 0.0;
    double hi = 0.0;
    if (FiniteMinMax(lower.data(), n, &lo, &hi)) low = std::min(low, lo);
    if (FiniteMinMax(upper.data(), n, &lo, &hi)) high = std::max(high, hi);
    if (n > 0) {
      x_low = std::min(x_low, first);
      x_high = std::max(x_high, first + n - 1);
    }
  }
  SetPaddedRange(y_axis(), low, high);
  if (x_low <= x_high) SetNiceRange(x_axis(), x_low, std::max(x_high, x_low + 1));
}

void ReturnCurvePlot::ClearComparison() {
  for (QAreaSeries* area : bands_) {
    chart()->removeSeries(area);
    delete area->upperSeries();
    delete area->lowerSeries();
    delete area;
  }
  for (QLineSeries* mean : means_) {
    chart()->removeSeries(mean);
    delete mean;
  }
  bands_.clear();
  means_.clear();
}

}  // namespace bps::widgets
