#include "plots/smc_stage_temperature_plot.h"

#include <algorithm>
#include <cmath>

#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

namespace bps::widgets {

SmcStageTemperaturePlot::SmcStageTemperaturePlot(QWidget* parent)
    : ChartPlot(parent), beta_(new QLineSeries(this)) {
  beta_->setName(tr("temperature β"));
  QPen pen(QColor(200, 80, 20));
  pen.setWidthF(2.0);
  beta_->setPen(pen);
  beta_->setPointsVisible(true);
  AddSeries(beta_);
  SetTitle(tr("Temperature per stage (β = 0: prior, 1: posterior)"));
  SetAxisTitles(tr("stage"), tr("temperature β"));
  SetNiceRange(x_axis(), 0.0, 1.0);
  SetNiceRange(y_axis(), 0.0, 1.0);
}

void SmcStageTemperaturePlot::SetStages(const SmcStageTable& table) {
  QList<QPointF> points;
  for (int s = 0; s < table.size(); ++s) {
    const double beta = table.beta[static_cast<std::size_t>(s)];
    if (std::isfinite(beta)) points.append(QPointF(table.stage[static_cast<std::size_t>(s)], beta));
  }
  beta_->replace(points);
  const int last = table.size() > 0 ? table.stage.back() : 1;
  SetNiceRange(x_axis(), 0.0, std::max(last, 1));
  x_axis()->setLabelFormat(QStringLiteral("%d"));
}

}  // namespace bps::widgets
