#include "plots/autocorrelation_plot.h"

#include <algorithm>
#include <cmath>

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

#include "plots/chain_colors.h"

namespace bps::widgets {

AutocorrelationPlot::AutocorrelationPlot(QWidget* parent)
    : ChartPlot(parent), zero_(new QLineSeries(this)) {
  QPen zero_pen(QColor(120, 120, 120));
  zero_pen.setStyle(Qt::DotLine);
  zero_->setPen(zero_pen);
  AddSeries(zero_);
  SetAxisTitles(tr("lag [iterations]"), tr("autocorrelation"));
  SetNiceRange(x_axis(), 0.0, 100.0);
  SetNiceRange(y_axis(), -0.2, 1.0);
}

void AutocorrelationPlot::SetParameter(const QString& name) { SetTitle(name); }

QLineSeries* AutocorrelationPlot::chain_series(int chain) const {
  if (chain < 0 || chain >= chain_count()) return nullptr;
  return lines_[static_cast<std::size_t>(chain)];
}

void AutocorrelationPlot::SetData(const std::vector<std::vector<double>>& rho) {
  while (lines_.size() < rho.size()) {
    auto* line = new QLineSeries(this);
    const int c = static_cast<int>(lines_.size());
    QPen pen(ChainColor(c));
    pen.setWidthF(1.5);
    line->setPen(pen);
    line->setName(ChainName(c));
    AddSeries(line);
    lines_.push_back(line);
  }
  while (lines_.size() > rho.size()) {
    chart()->removeSeries(lines_.back());
    delete lines_.back();
    lines_.pop_back();
  }
  int lags = 1;
  double low = -0.2;
  for (std::size_t c = 0; c < rho.size(); ++c) {
    QList<QPointF> points;
    points.reserve(static_cast<qsizetype>(rho[c].size()));
    for (std::size_t lag = 0; lag < rho[c].size(); ++lag) {
      if (!std::isfinite(rho[c][lag])) continue;
      points.append(QPointF(static_cast<double>(lag), rho[c][lag]));
      low = std::min(low, rho[c][lag]);
    }
    lags = std::max(lags, static_cast<int>(rho[c].size()) - 1);
    lines_[c]->replace(points);
  }
  zero_->replace(QList<QPointF>{{0.0, 0.0}, {static_cast<double>(lags), 0.0}});
  // The zero line is no chain: its legend entry would only puzzle.
  for (QLegendMarker* marker : chart()->legend()->markers(zero_)) marker->setVisible(false);
  chart()->legend()->setVisible(rho.size() > 1);
  SetNiceRange(x_axis(), 0.0, lags);
  SetNiceRange(y_axis(), low, 1.0);
  // Ticks anchored at 0 every 0.2: the fixed ticks of SetNiceRange put one at -0.2 + 0.2,
  // which prints as "-0.0". The range stays within [-1, 1], so at most 11 ticks.
  y_axis()->setTickType(QValueAxis::TicksDynamic);
  y_axis()->setTickAnchor(0.0);
  y_axis()->setTickInterval(0.2);
  y_axis()->setLabelFormat(QStringLiteral("%.1f"));
}

AutocorrelationPanel::AutocorrelationPanel(QWidget* parent) : PlotGrid(parent) {}

void AutocorrelationPanel::SetParameters(const QStringList& names) {
  std::vector<QWidget*> plots;
  for (const QString& name : names) {
    auto* plot = new AutocorrelationPlot();
    plot->SetParameter(name);
    plots.push_back(plot);
  }
  SetPlots(std::move(plots));
}

void AutocorrelationPanel::SetData(const std::vector<std::vector<std::vector<double>>>& rho) {
  for (int k = 0; k < plot_count(); ++k) {
    plot(k)->SetData(k < static_cast<int>(rho.size()) ? rho[k]
                                                      : std::vector<std::vector<double>>{});
  }
}

AutocorrelationPlot* AutocorrelationPanel::plot(int index) const {
  return static_cast<AutocorrelationPlot*>(plot_widget(index));
}

}  // namespace bps::widgets
