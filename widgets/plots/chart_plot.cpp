#include "plots/chart_plot.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <QAbstractSeries>
#include <QAction>
#include <QChart>
#include <QChartView>
#include <QFileDialog>
#include <QMessageBox>
#include <QPainter>
#include <QValueAxis>
#include <QVBoxLayout>

#include "export/plot_export.h"

namespace bps::widgets {
ChartPlot::ChartPlot(QWidget* parent)
    : QWidget(parent), chart_(new QChart()), x_axis_(new QValueAxis()), y_axis_(new QValueAxis()) {
  chart_->addAxis(x_axis_, Qt::AlignBottom);
  chart_->addAxis(y_axis_, Qt::AlignLeft);
  chart_->setMargins(QMargins(4, 4, 4, 4));
  // Live plots redraw many times a second: animations would lag behind the data.
  chart_->setAnimationOptions(QChart::NoAnimation);
  view_ = new QChartView(chart_, this);  // the view owns the chart
  view_->setRenderHint(QPainter::Antialiasing);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view_);
  // Right click: save this one plot (the main window's "Export everything" saves them all).
  auto* export_action = new QAction(tr("Export this plot (PNG, SVG, PDF)…"), this);
  connect(export_action, &QAction::triggered, this, &ChartPlot::ExportWithDialog);
  view_->addAction(export_action);
  view_->setContextMenuPolicy(Qt::ActionsContextMenu);
}

void ChartPlot::ExportWithDialog() {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export plot"), chart_->title().isEmpty() ? QStringLiteral("plot.png")
                                                          : chart_->title() + QStringLiteral(".png"),
      tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"));
  if (path.isEmpty()) return;
  QString error;
  if (!ExportChart(this, path, &error)) QMessageBox::warning(this, tr("Export plot"), error);
}

void ChartPlot::SetAxisTitles(const QString& x_title, const QString& y_title) {
  x_axis_->setTitleText(x_title);
  y_axis_->setTitleText(y_title);
}

void ChartPlot::SetTitle(const QString& title) { chart_->setTitle(title); }

int ChartPlot::DecimationColumns() const {
  const double plot_width = chart_->plotArea().width();
  const int columns = plot_width >= 1.0 ? static_cast<int>(plot_width) : width();
  return std::max(kMinimumColumns, columns);
}

void ChartPlot::AddSeries(QAbstractSeries* series) {
  chart_->addSeries(series);
  series->attachAxis(x_axis_);
  series->attachAxis(y_axis_);
}

void ChartPlot::SetPaddedRange(QValueAxis* axis, double low, double high) {
  if (!std::isfinite(low) || !std::isfinite(high) || low > high) {
    SetNiceRange(axis, 0.0, 1.0);
    return;
  }
  double span = high - low;
  if (span <= 0.0) {
    // A constant series: centre it in a range of its own magnitude (or 1 around zero).
    span = std::max(std::abs(low), 1.0);
    SetNiceRange(axis, low - 0.5 * span, high + 0.5 * span);
    return;
  }
  SetNiceRange(axis, low - 0.05 * span, high + 0.05 * span);
}

void ChartPlot::SetNiceRange(QValueAxis* axis, double low, double high) {
  const double span = high - low;
  if (!(span > 0.0) || !std::isfinite(span)) {
    axis->setRange(low, high);
    return;
  }
  // About five ticks at 1, 2 or 5 times a power of ten, the range widened to whole ticks,
  // labels with just enough decimals: "12500" rather than an evenly split "12499.8". The
  // ticks stay fixed (QValueAxis::TicksFixed): Qt 6.4 lays out dynamic ticks with the old
  // interval over a new range first, which for a range grown a thousandfold means millions
  // of tick items.
  const double raw = span / 5.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double normalised = raw / magnitude;
  const double step = (normalised < 1.5   ? 1.0
                       : normalised < 3.0 ? 2.0
                       : normalised < 7.0 ? 5.0
                                          : 10.0) *
                      magnitude;
  // 1e-9: low or high already on a tick must not gain a whole step from rounding.
  const double nice_low = std::floor(low / step + 1e-9) * step;
  const double nice_high = std::ceil(high / step - 1e-9) * step;
  const int ticks = static_cast<int>(std::lround((nice_high - nice_low) / step)) + 1;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  axis->setLabelFormat(QStringLiteral("%.") + QString::number(decimals) + QStringLiteral("f"));
  axis->setTickCount(std::clamp(ticks, 2, 12));
  axis->setRange(nice_low, nice_high);
}

QList<QPointF> ToPointList(const std::vector<QPointF>& points) {
  return QList<QPointF>(points.begin(), points.end());
}

}  // namespace bps::widgets
