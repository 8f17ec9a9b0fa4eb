#include "plots/time_group_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QAreaSeries>
#include <QChart>
#include <QFontMetrics>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

#include "plots/series_decimation.h"

namespace bps::widgets {
namespace {

constexpr int kLeftMargin = 4;

}  // namespace

TimeGroupChart::TimeGroupChart(QWidget* parent) : ChartPlot(parent) {
  // Stacked charts share the height: a thin legend on top, small margins, a floor below which
  // a chart's axes would leave no room for its data.
  chart()->legend()->setAlignment(Qt::AlignTop);
  chart()->setMargins(QMargins(kLeftMargin, 0, 8, 0));
  setMinimumHeight(130);
}

TimeGroupChart::Band TimeGroupChart::AddBand(const std::vector<double>& time,
                                             const std::vector<double>& median,
                                             const std::vector<double>& low,
                                             const std::vector<double>& high,
                                             const QColor& colour, const QString& name) {
  const int steps = static_cast<int>(time.size());
  // The band's outline is every step (a band is smooth; decimating its two edges apart would
  // pair points of different times).
  auto* upper = new QLineSeries();
  auto* lower = new QLineSeries();
  QList<QPointF> up, down;
  up.reserve(steps);
  down.reserve(steps);
  for (int i = 0; i < steps; ++i) {
    if (!std::isfinite(low[i]) || !std::isfinite(high[i])) continue;
    up.append(QPointF(time[i], high[i]));
    down.append(QPointF(time[i], low[i]));
  }
  upper->replace(up);
  lower->replace(down);
  Band band;
  band.area = new QAreaSeries(upper, lower);
  upper->setParent(band.area);
  lower->setParent(band.area);
  QColor fill = colour;
  fill.setAlpha(45);
  band.area->setColor(fill);
  band.area->setBorderColor(Qt::transparent);
  band.area->setName(tr("%1: 90% band").arg(name));
  AddSeries(band.area);
  band.median = new QLineSeries(this);
  band.median->setPen(QPen(colour, 1.5, Qt::DotLine));
  band.median->setName(tr("%1: median").arg(name));
  band.median->replace(
      ToPointList(DecimateMinMax(time.data(), median.data(), steps, DecimationColumns())));
  AddSeries(band.median);
  // One legend entry per signal is the point estimate's; the band box names the band.
  for (QLegendMarker* marker : chart()->legend()->markers(band.area)) marker->setVisible(false);
  for (QLegendMarker* marker : chart()->legend()->markers(band.median)) marker->setVisible(false);
  band.low = band.high = std::numeric_limits<double>::quiet_NaN();
  FiniteMinMax(low.data(), steps, &band.low, &band.high);
  double high_low = 0.0, high_high = 0.0;
  if (FiniteMinMax(high.data(), steps, &high_low, &high_high)) {
    band.low = std::isfinite(band.low) ? std::min(band.low, high_low) : high_low;
    band.high = std::isfinite(band.high) ? std::max(band.high, high_high) : high_high;
  }
  return band;
}

int TimeGroupChart::TickLabelWidth() const {
  // QValueAxis prints its labels with the printf format from min + k (max - min) / (n - 1).
  const QValueAxis* axis = y_axis();
  const QFontMetrics metrics(axis->labelsFont());
  const int ticks = std::max(axis->tickCount(), 2);
  const QByteArray format = axis->labelFormat().toLatin1();
  int widest = 0;
  for (int k = 0; k < ticks; ++k) {
    const double value = axis->min() + (axis->max() - axis->min()) * k / (ticks - 1);
    widest = std::max(widest,
                      metrics.horizontalAdvance(QString::asprintf(format.constData(), value)));
  }
  return widest;
}

void TimeGroupChart::SetLeftPadding(int pixels) {
  QMargins margins = chart()->margins();
  margins.setLeft(kLeftMargin + pixels);
  chart()->setMargins(margins);
}

}  // namespace bps::widgets
