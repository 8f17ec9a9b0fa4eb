#include "plots/path_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QChart>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

#include "plots/equal_aspect.h"

namespace bps::widgets {
namespace {

constexpr double kMillimetresPerMetre = 1000.0;

// Points in mm, every stride-th and the last, non-finite points dropped; widens the range.
QList<QPointF> PathPoints(const double* xy, int count, double* x_low, double* x_high, double* y_low,
                          double* y_high) {
  QList<QPointF> points;
  if (count <= 0) return points;
  const int stride = (count + PathPlot::kMaxPoints - 1) / PathPlot::kMaxPoints;
  points.reserve(count / stride + 2);
  const auto add = [&](int i) {
    const double x = xy[2 * i] * kMillimetresPerMetre;
    const double y = xy[2 * i + 1] * kMillimetresPerMetre;
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    points.append(QPointF(x, y));
    *x_low = std::min(*x_low, x);
    *x_high = std::max(*x_high, x);
    *y_low = std::min(*y_low, y);
    *y_high = std::max(*y_high, y);
  };
  for (int i = 0; i < count; i += stride) add(i);
  if ((count - 1) % stride != 0) add(count - 1);
  return points;
}

}  // namespace

PathPlot::PathPlot(QWidget* parent)
    : ChartPlot(parent), reference_(new QLineSeries(this)), actual_(new QLineSeries(this)) {
  reference_->setName(tr("reference"));
  // The reference is drawn dashed on top of the path: a good controller tracks within a
  // fraction of a millimetre, and a reference underneath would vanish.
  QPen reference_pen(QColor(213, 94, 0));
  reference_pen.setStyle(Qt::DashLine);
  reference_pen.setWidthF(1.5);
  reference_->setPen(reference_pen);
  actual_->setName(tr("actual"));
  QPen actual_pen(QColor(31, 119, 180));
  actual_pen.setWidthF(3.0);
  actual_->setPen(actual_pen);
  AddSeries(actual_);
  AddSeries(reference_);
  SetTitle(tr("End-effector path"));
  SetAxisTitles(tr("x [mm]"), tr("y [mm]"));
  connect(chart(), &QChart::plotAreaChanged, this, [this] { ApplyEqualAspect(); });
  ApplyEqualAspect();
}

void PathPlot::SetPaths(const double* reference_xy_m, int reference_count,
                        const double* actual_xy_m, int actual_count) {
  double x_low = std::numeric_limits<double>::infinity();
  double x_high = -x_low;
  double y_low = x_low;
  double y_high = -x_low;
  reference_->replace(
      PathPoints(reference_xy_m, reference_count, &x_low, &x_high, &y_low, &y_high));
  actual_->replace(PathPoints(actual_xy_m, actual_count, &x_low, &x_high, &y_low, &y_high));
  if (x_low <= x_high && y_low <= y_high) {
    // 5 % margin around the larger side; a single point gets 1 mm around it.
    const double margin = std::max(0.05 * std::max(x_high - x_low, y_high - y_low), 1.0);
    x_low_ = x_low - margin;
    x_high_ = x_high + margin;
    y_low_ = y_low - margin;
    y_high_ = y_high + margin;
  }
  ApplyEqualAspect();
}

void PathPlot::resizeEvent(QResizeEvent* event) {
  ChartPlot::resizeEvent(event);
  ApplyEqualAspect();
}

void PathPlot::ApplyEqualAspect() {
  // setRange() relabels the axes, which can move the plot area and signal plotAreaChanged
  // back into this function; two label widths can then alternate without end (seen: a stack
  // overflow while a hidden page was resized for export). One level is enough.
  if (applying_) return;
  applying_ = true;
  const QRectF area = chart()->plotArea();
  double x_low = x_low_, x_high = x_high_, y_low = y_low_, y_high = y_high_;
  WidenToEqualAspect(area, x_low, x_high, y_low, y_high);
  // Only a real change is applied: new labels could move the plot area and call us again.
  constexpr double kRelativeTolerance = 1e-9;
  const auto differs = [](QValueAxis* axis, double low, double high) {
    const double scale = std::max(std::abs(high - low), 1e-300);
    return std::abs(axis->min() - low) > kRelativeTolerance * scale ||
           std::abs(axis->max() - high) > kRelativeTolerance * scale;
  };
  if (differs(x_axis(), x_low, x_high)) x_axis()->setRange(x_low, x_high);
  if (differs(y_axis(), y_low, y_high)) y_axis()->setRange(y_low, y_high);
  applying_ = false;
}

}  // namespace bps::widgets
