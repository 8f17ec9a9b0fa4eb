#include "plots/trace_plot.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <QAreaSeries>
#include <QChart>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

#include "plots/series_decimation.h"

namespace bps::widgets {

TracePlot::TracePlot(QWidget* parent)
    : ChartPlot(parent),
      trace_(new QLineSeries(this)),
      running_mean_(new QLineSeries(this)),
      burn_in_upper_(new QLineSeries(this)),
      burn_in_lower_(new QLineSeries(this)) {
  burn_in_area_ = new QAreaSeries(burn_in_upper_, burn_in_lower_);
  burn_in_area_->setName(tr("burn-in"));
  burn_in_area_->setColor(QColor(128, 128, 128, 60));
  burn_in_area_->setBorderColor(Qt::transparent);
  trace_->setName(tr("samples"));
  running_mean_->setName(tr("running mean"));
  QPen mean_pen(QColor(200, 40, 40));
  mean_pen.setWidthF(2.0);
  running_mean_->setPen(mean_pen);
  // The shading goes first so that the lines are drawn over it.
  AddSeries(burn_in_area_);
  AddSeries(trace_);
  AddSeries(running_mean_);
  // The theme's 2 px pen makes Qt stroke the min/max zigzag with joins (QStroker, atan2 per
  // vertex): measured, that was most of a redraw. A 1 px cosmetic pen takes the raster
  // engine's fast line path and draws a min/max envelope just as well.
  QPen trace_pen = trace_->pen();
  trace_pen.setWidthF(1.0);
  trace_pen.setCosmetic(true);
  trace_->setPen(trace_pen);
  SetAxisTitles(tr("iteration"), tr("value"));
}

void TracePlot::SetParameter(const QString& name, const QString& unit) {
  SetTitle(name);
  SetAxisTitles(tr("iteration"), unit.isEmpty() ? name : tr("%1 [%2]").arg(name, unit));
}

void TracePlot::SetData(const double* values, int count, int first_iteration) {
  count = std::max(count, 0);
  first_iteration_ = first_iteration;
  count_ = count;
  const int columns = DecimationColumns();
  trace_->replace(ToPointList(DecimateMinMax(values, count, first_iteration, columns)));

  // Cumulative mean; a non-finite sample repeats the previous mean (NaN until the first finite).
  std::vector<double> mean(static_cast<std::size_t>(count));
  double sum = 0.0;
  int finite = 0;
  for (int i = 0; i < count; ++i) {
    if (std::isfinite(values[i])) {
      sum += values[i];
      ++finite;
    }
    mean[i] = finite > 0 ? sum / finite : std::nan("");
  }
  running_mean_->replace(ToPointList(DecimateMinMax(mean.data(), count, first_iteration, columns)));

  double low = 0.0;
  double high = 1.0;
  FiniteMinMax(values, count, &low, &high);
  SetPaddedRange(y_axis(), low, high);
  SetNiceRange(x_axis(), first_iteration, first_iteration + std::max(count - 1, 1));
  UpdateBurnInShading();
}

void TracePlot::SetBurnIn(int burn_in_iterations) {
  burn_in_ = std::max(burn_in_iterations, 0);
  UpdateBurnInShading();
}

void TracePlot::UpdateBurnInShading() {
  const double start = first_iteration_;
  const double end = std::min<double>(burn_in_, first_iteration_ + std::max(count_ - 1, 0));
  if (count_ == 0 || end <= start) {
    burn_in_upper_->clear();
    burn_in_lower_->clear();
    return;
  }
  // The rectangle spans the full visible height, whatever the axis range is now.
  const double top = y_axis()->max();
  const double bottom = y_axis()->min();
  burn_in_upper_->replace(QList<QPointF>{{start, top}, {end, top}});
  burn_in_lower_->replace(QList<QPointF>{{start, bottom}, {end, bottom}});
}

}  // namespace bps::widgets
