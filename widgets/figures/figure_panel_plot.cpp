#include "figures/figure_panel_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QFont>
#include <QFontMetricsF>
#include <QFrame>
#include <QLegend>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QPen>
#include <QScatterSeries>
#include <QValueAxis>

#include "figures/figure_legend.h"
#include "plots/equal_aspect.h"
#include "plots/series_decimation.h"

namespace bps::widgets {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Scatter plots of this many points are drawn lighter, so that dense regions show as dense.
constexpr int kManyPoints = 1000;

// A round tick step, 1, 2 or 5 x 10^k, giving about five ticks over `span` (> 0).
double NiceStep(double span) {
  const double raw = span / 5.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double normalised = raw / magnitude;
  return (normalised < 1.5 ? 1.0 : normalised < 3.0 ? 2.0 : normalised < 7.0 ? 5.0 : 10.0) *
         magnitude;
}

QFont Scaled(QFont font, double factor) {
  font.setPointSizeF(font.pointSizeF() * factor);
  return font;
}

// Qt Charts' default fonts suit a window; a figure is read shrunk into a column of a page.
void EnlargeFonts(QChart* chart) {
  constexpr double kFactor = 1.2;
  for (QAbstractAxis* axis : chart->axes()) {
    axis->setLabelsFont(Scaled(axis->labelsFont(), kFactor));
    axis->setTitleFont(Scaled(axis->titleFont(), kFactor));
  }
}

QString DecimalsFormat(double step) {
  // 1e-9: a step of exactly 10^-k must not ask for k + 1 decimals through rounding.
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return QStringLiteral("%.") + QString::number(decimals) + QStringLiteral("f");
}

bool NonDecreasing(const std::vector<double>& x) {
  return std::is_sorted(x.begin(), x.end());
}

// Points of a line for the screen: min/max decimated when x never decreases, else every
// k-th point (and the last) above FigurePanelPlot::kMaxPoints.
QList<QPointF> ScreenPoints(const std::vector<double>& x, const std::vector<double>& y,
                            int columns) {
  const int count = static_cast<int>(std::min(x.size(), y.size()));
  if (NonDecreasing(x)) return ToPointList(DecimateMinMax(x.data(), y.data(), count, columns));
  QList<QPointF> points;
  const int stride = std::max(1, (count + FigurePanelPlot::kMaxPoints - 1) /
                                     FigurePanelPlot::kMaxPoints);
  points.reserve(count / stride + 2);
  for (int i = 0; i < count; i += stride) points.append(QPointF(x[i], y[i]));
  if (count > 0 && (count - 1) % stride != 0) points.append(QPointF(x.back(), y.back()));
  return points;
}

}  // namespace

FigurePanelPlot::FigurePanelPlot(const bps::FigurePanel& panel,
                                 const std::function<QColor(const std::string&)>& color_of,
                                 QWidget* parent)
    : ChartPlot(parent),
      x_scale_(panel.x.display_scale),
      y_scale_(panel.y.display_scale),
      x_log_(panel.x.log_scale),
      y_log_(panel.y.log_scale),
      y_view_low_(panel.y.view_low * panel.y.display_scale),
      y_view_high_(panel.y.view_high * panel.y.display_scale),
      y_has_view_(panel.y.has_view()),
      equal_aspect_(panel.equal_aspect),
      extent_{kInf, -kInf, kInf, -kInf} {
  // A figure for a paper: square corners, no frame, white all over.
  chart()->setBackgroundRoundness(0.0);
  chart_view()->setFrameShape(QFrame::NoFrame);
  // In a scroll area many panels scroll rather than shrink below a readable size.
  setMinimumSize(kMinimumWidth, kMinimumHeight);
  SetAxisTitles(QString::fromStdString(panel.x.Label()), QString::fromStdString(panel.y.Label()));
  shown_x_ = x_axis();
  shown_y_ = y_axis();
  ReplaceLogAxes(panel);

  // Bars at the bottom, reference lines on top (a good result hides under its reference
  // otherwise: PathPlot draws its circle last for the same reason).
  const SeriesStyle kOrder[] = {SeriesStyle::kBars, SeriesStyle::kBand, SeriesStyle::kScatter,
                                SeriesStyle::kLine, SeriesStyle::kDashed};
  // What the ranges depend on besides the extent: scatter pads x, bars start y at zero.
  for (const bps::FigureSeries& series : panel.series) {
    has_scatter_ = has_scatter_ || series.style == SeriesStyle::kScatter;
    has_bars_ = has_bars_ || series.style == SeriesStyle::kBars;
  }
  for (const SeriesStyle style : kOrder) {
    for (const bps::FigureSeries& series : panel.series) {
      if (series.style == style) AddDrawn(series, color_of(series.name));
    }
  }
  SetRanges();
  EnlargeFonts(chart());

  chart()->legend()->setVisible(false);
  if (equal_aspect_) {
    connect(chart(), &QChart::plotAreaChanged, this, [this] { ApplyEqualAspect(); });
    ApplyEqualAspect();
  } else if (!x_log_) {
    x_intervals_ = x_axis()->tickCount() - 1;
    connect(chart(), &QChart::plotAreaChanged, this, [this] { FitXTicks(); });
  }
}

void FigurePanelPlot::FitXTicks() {
  // Fewer labels rather than cut ones ("10...", "20..." for 1000, 2000 in a narrow panel):
  // every 2nd, 5th or 10th of SetNiceRange's ticks when they do not fit side by side.
  if (fitting_ || x_intervals_ < 1) return;
  const double width = chart()->plotArea().width();
  QValueAxis* axis = x_axis();
  if (width < 1.0 || !(axis->max() > axis->min())) return;
  fitting_ = true;
  const QByteArray format = axis->labelFormat().toLatin1();
  const QFontMetricsF metrics(axis->labelsFont());
  double label = 0.0;
  for (const double value : {axis->min(), axis->max(), 0.5 * (axis->min() + axis->max())}) {
    label = std::max(label, metrics.horizontalAdvance(QString::asprintf(format.constData(), value)));
  }
  // A label's width and the gap of an "M" between neighbours.
  const int fit = std::max(2, static_cast<int>(width / (label + metrics.horizontalAdvance(u'M'))));
  int every = 1;
  for (const int candidate : {1, 2, 5, 10, 20, 50}) {
    every = candidate;
    if (x_intervals_ / candidate + 1 <= fit) break;
  }
  const double step = (axis->max() - axis->min()) / x_intervals_;
  if (every == 1) {
    if (axis->tickType() != QValueAxis::TicksFixed) axis->setTickType(QValueAxis::TicksFixed);
  } else if (axis->tickType() != QValueAxis::TicksDynamic ||
             axis->tickInterval() != every * step) {
    // Anchor and interval first, then the type: the ticks are never laid out with a stale
    // interval (Qt 6.4, see ChartPlot::SetNiceRange).
    axis->setTickAnchor(axis->min());
    axis->setTickInterval(every * step);
    axis->setTickType(QValueAxis::TicksDynamic);
  }
  fitting_ = false;
}

void FigurePanelPlot::ReplaceLogAxes(const bps::FigurePanel& panel) {
  const auto replace = [this](QValueAxis* linear, Qt::Alignment alignment) {
    auto* log_axis = new QLogValueAxis();
    log_axis->setBase(10.0);
    log_axis->setLabelFormat(QStringLiteral("%g"));
    log_axis->setTitleText(linear->titleText());
    log_axis->setMinorGridLineVisible(true);
    log_axis->setMinorGridLineColor(QColor(242, 242, 242));
    chart()->removeAxis(linear);
    linear->setParent(this);  // ChartPlot's x_axis()/y_axis() stay valid, just not drawn
    chart()->addAxis(log_axis, alignment);
    return log_axis;
  };
  if (panel.x.log_scale) shown_x_ = replace(x_axis(), Qt::AlignBottom);
  if (panel.y.log_scale) shown_y_ = replace(y_axis(), Qt::AlignLeft);
}

void FigurePanelPlot::Attach(QAbstractSeries* series) {
  chart()->addSeries(series);
  series->attachAxis(shown_x_);
  series->attachAxis(shown_y_);
}

void FigurePanelPlot::AddDrawn(const bps::FigureSeries& series, const QColor& color) {
  const QString name = QString::fromStdString(series.name);
  const bool band = series.style == SeriesStyle::kBand;
  const auto usable = [](double v, bool log) { return std::isfinite(v) && (!log || v > 0.0); };
  // The drawable points in display units; a band point needs its low and high as well.
  std::vector<double> x, y, low, high;
  const std::size_t count = std::min(series.x.size(), series.y.size());
  for (std::size_t i = 0; i < count; ++i) {
    const double xi = series.x[i] * x_scale_;
    const double yi = series.y[i] * y_scale_;
    if (!usable(xi, x_log_) || !usable(yi, y_log_)) continue;
    if (band) {
      if (i >= series.low.size() || i >= series.high.size()) continue;
      const double lo = series.low[i] * y_scale_;
      const double hi = series.high[i] * y_scale_;
      if (!usable(lo, y_log_) || !usable(hi, y_log_)) continue;
      low.push_back(lo);
      high.push_back(hi);
      extent_.y_low = std::min(extent_.y_low, std::min(lo, hi));
      extent_.y_high = std::max(extent_.y_high, std::max(lo, hi));
    }
    x.push_back(xi);
    y.push_back(yi);
  }
  const double half_width = 0.5 * std::abs(series.bar_width * x_scale_);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double spread = series.style == SeriesStyle::kBars ? half_width : 0.0;
    extent_.x_low = std::min(extent_.x_low, x[i] - spread);
    extent_.x_high = std::max(extent_.x_high, x[i] + spread);
    extent_.y_low = std::min(extent_.y_low, y[i]);
    extent_.y_high = std::max(extent_.y_high, y[i]);
  }
  const int columns = std::max(DecimationColumns(), kMinimumFigureColumns);
  Drawn drawn{name, nullptr, nullptr};

  switch (series.style) {
    case SeriesStyle::kLine:
    case SeriesStyle::kDashed: {
      auto* line = new QLineSeries(this);
      line->setName(name);
      QPen pen(SeriesColor(series.style, color));
      pen.setWidthF(series.style == SeriesStyle::kDashed ? 1.5 : 2.0);
      if (series.style == SeriesStyle::kDashed) pen.setStyle(Qt::DashLine);
      line->setPen(pen);
      line->replace(ScreenPoints(x, y, columns));
      Attach(line);
      drawn.main = line;
      break;
    }
    case SeriesStyle::kBand: {
      auto* area = new QAreaSeries();
      auto* upper = new QLineSeries(area);
      auto* lower = new QLineSeries(area);
      // Decimation keeps each bound's extremes, so the band still covers all of [low, high].
      upper->replace(ScreenPoints(x, high, columns));
      lower->replace(ScreenPoints(x, low, columns));
      area->setUpperSeries(upper);
      area->setLowerSeries(lower);
      area->setName(name);
      QColor fill = color;
      fill.setAlpha(55);
      area->setColor(fill);
      area->setBorderColor(Qt::transparent);
      Attach(area);
      auto* mean = new QLineSeries(this);
      mean->setName(name);
      QPen pen(color);
      pen.setWidthF(2.0);
      mean->setPen(pen);
      mean->replace(ScreenPoints(x, y, columns));
      Attach(mean);
      drawn.main = mean;
      drawn.area = area;
      break;
    }
    case SeriesStyle::kScatter: {
      auto* scatter = new QScatterSeries(this);
      scatter->setName(name);
      const bool many = x.size() >= static_cast<std::size_t>(kManyPoints);
      QColor fill = color;
      fill.setAlpha(many ? 70 : 200);
      scatter->setColor(fill);
      scatter->setBorderColor(Qt::transparent);
      scatter->setMarkerSize(many ? 4.0 : 6.0);
      // Samples are not ordered in x: every point is drawn (a scatter has no line to thin).
      QList<QPointF> points;
      points.reserve(static_cast<qsizetype>(x.size()));
      for (std::size_t i = 0; i < x.size(); ++i) points.append(QPointF(x[i], y[i]));
      scatter->replace(points);
      Attach(scatter);
      drawn.main = scatter;
      break;
    }
    case SeriesStyle::kBars: {
      // On a log axis bars stand on a tenth of the smallest height (a floor, not zero).
      double base = 0.0;
      if (y_log_) {
        base = kInf;
        for (double v : y) base = std::min(base, v);
        base = std::isfinite(base) ? 0.1 * base : 1.0;
        extent_.y_low = std::min(extent_.y_low, base);
      } else {
        extent_.y_low = std::min(extent_.y_low, 0.0);
        extent_.y_high = std::max(extent_.y_high, 0.0);
      }
      auto* area = new QAreaSeries();
      auto* outline = new QLineSeries(area);
      auto* baseline = new QLineSeries(area);
      QList<QPointF> steps;
      steps.reserve(4 * static_cast<qsizetype>(x.size()));
      for (std::size_t i = 0; i < x.size(); ++i) {
        steps.append(QPointF(x[i] - half_width, base));
        steps.append(QPointF(x[i] - half_width, y[i]));
        steps.append(QPointF(x[i] + half_width, y[i]));
        steps.append(QPointF(x[i] + half_width, base));
      }
      outline->replace(steps);
      if (!steps.isEmpty()) {
        baseline->replace(QList<QPointF>{{steps.front().x(), base}, {steps.back().x(), base}});
      }
      area->setUpperSeries(outline);
      area->setLowerSeries(baseline);
      area->setName(name);
      QColor fill = color;
      fill.setAlpha(110);  // overlaid histograms show through each other
      area->setColor(fill);
      QPen border(color);
      border.setWidthF(1.0);
      area->setPen(border);
      Attach(area);
      drawn.main = outline;
      drawn.area = area;
      break;
    }
  }
  drawn_.push_back(drawn);
}

void FigurePanelPlot::SetRanges() {
  const auto set_log = [](QAbstractAxis* axis, double low, double high) {
    auto* log_axis = static_cast<QLogValueAxis*>(axis);
    if (!(low > 0.0) || !(high >= low) || !std::isfinite(high)) {
      log_axis->setRange(1.0, 10.0);
      return;
    }
    // Whole decades around the data, at least one.
    double lo = std::pow(10.0, std::floor(std::log10(low) + 1e-9));
    double hi = std::pow(10.0, std::ceil(std::log10(high) - 1e-9));
    if (hi <= lo) hi = 10.0 * lo;
    const double decades = std::log10(hi / lo);
    // The minor ticks (2, 3, ... 9 in each decade) only where they are not a solid grey.
    log_axis->setMinorTickCount(decades <= 4.0 ? -1 : 0);
    // "%g" would mix "100000" and "1e+06" on one axis: exponents for all beyond 1e-3..1e4.
    log_axis->setLabelFormat(lo >= 1e-3 && hi <= 1e4 ? QStringLiteral("%g")
                                                      : QStringLiteral("%.0e"));
    // A hair beyond the decades: Qt 6.4 leaves out the label of a decade exactly at the
    // axis' end (seen: no "0.1" at the foot of [0.1, 1000]).
    constexpr double kEdge = 1e-6;
    log_axis->setRange(lo * (1.0 - kEdge), hi * (1.0 + kEdge));
  };
  const bool empty_x = !(extent_.x_low <= extent_.x_high);
  const bool empty_y = !(extent_.y_low <= extent_.y_high);
  if (x_log_) {
    set_log(shown_x_, extent_.x_low, extent_.x_high);
  } else if (empty_x) {
    SetNiceRange(x_axis(), 0.0, 1.0);
  } else if (has_scatter_) {
    SetPaddedRange(x_axis(), extent_.x_low, extent_.x_high);
  } else if (extent_.x_high > extent_.x_low) {
    // Lines over iterations, rollouts or time fill the axis; round ticks only.
    SetNiceRange(x_axis(), extent_.x_low, extent_.x_high);
  } else {
    SetPaddedRange(x_axis(), extent_.x_low, extent_.x_high);
  }
  if (y_log_) {
    set_log(shown_y_, extent_.y_low, extent_.y_high);
  } else if (y_has_view_) {
    // The core kept a diverging series off the axis (its notes say so): the others' range.
    SetPaddedRange(y_axis(), std::min(y_view_low_, y_view_high_),
                   std::max(y_view_low_, y_view_high_));
  } else if (empty_y) {
    SetNiceRange(y_axis(), 0.0, 1.0);
  } else if (has_bars_ && extent_.y_low >= 0.0) {
    // Bars stand on the axis: no padding below zero.
    SetNiceRange(y_axis(), 0.0, extent_.y_high > 0.0 ? 1.05 * extent_.y_high : 1.0);
  } else {
    SetPaddedRange(y_axis(), extent_.y_low, extent_.y_high);
  }
}

QXYSeries* FigurePanelPlot::series_named(const QString& name) const {
  for (const Drawn& drawn : drawn_) {
    if (drawn.name == name) return drawn.main;
  }
  return nullptr;
}

QAreaSeries* FigurePanelPlot::area_named(const QString& name) const {
  for (const Drawn& drawn : drawn_) {
    if (drawn.name == name && drawn.area) return drawn.area;
  }
  return nullptr;
}

void FigurePanelPlot::resizeEvent(QResizeEvent* event) {
  ChartPlot::resizeEvent(event);
  if (equal_aspect_) ApplyEqualAspect();
}

void FigurePanelPlot::ApplyEqualAspect() {
  // As PathPlot: new ranges relabel the axes, which can move the plot area and signal
  // plotAreaChanged back here; one level is enough. Log axes have no common unit length.
  if (applying_ || x_log_ || y_log_ || extent_.Empty()) return;
  applying_ = true;
  // 5 % margin around the larger side; a single point gets a unit around it.
  const double larger = std::max(extent_.x_high - extent_.x_low, extent_.y_high - extent_.y_low);
  const double margin = larger > 0.0 ? 0.05 * larger : 1.0;
  double x_low = extent_.x_low - margin, x_high = extent_.x_high + margin;
  double y_low = extent_.y_low - margin, y_high = extent_.y_high + margin;
  const QRectF area = chart()->plotArea();
  WidenToEqualAspect(area, x_low, x_high, y_low, y_high);
  // One round step on both axes (the same unit): ticks at its multiples, however the ranges
  // were widened. The ticks are fixed while the range changes and dynamic only once both are
  // set (Qt 6.4 would otherwise lay out the old interval over the new range first).
  // The step suits the shorter side, which would otherwise get only two labels.
  const double step = NiceStep(std::min(x_high - x_low, y_high - y_low));
  constexpr double kRelativeTolerance = 1e-9;  // only a real change is applied (see above)
  const auto apply = [step](QValueAxis* axis, double low, double high) {
    const double scale = std::max(std::abs(high - low), 1e-300);
    if (std::abs(axis->min() - low) <= kRelativeTolerance * scale &&
        std::abs(axis->max() - high) <= kRelativeTolerance * scale &&
        axis->tickType() == QValueAxis::TicksDynamic && axis->tickInterval() == step) {
      return;
    }
    axis->setTickType(QValueAxis::TicksFixed);
    axis->setRange(low, high);
    axis->setTickAnchor(0.0);
    axis->setTickInterval(step);
    axis->setLabelFormat(DecimalsFormat(step));
    axis->setTickType(QValueAxis::TicksDynamic);
  };
  apply(x_axis(), x_low, x_high);
  apply(y_axis(), y_low, y_high);
  applying_ = false;
}

}  // namespace bps::widgets
