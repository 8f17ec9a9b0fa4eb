#include "plots/smc_stage_rate_plot.h"

#include <algorithm>
#include <cmath>

#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

namespace bps::widgets {

SmcStageRatePlot::SmcStageRatePlot(QWidget* parent)
    : ChartPlot(parent),
      ess_(new QLineSeries(this)),
      acceptance_(new QLineSeries(this)),
      target_(new QLineSeries(this)) {
  ess_->setName(tr("ESS"));
  QPen ess_pen(QColor(31, 119, 180));
  ess_pen.setWidthF(2.0);
  ess_->setPen(ess_pen);
  ess_->setPointsVisible(true);
  acceptance_->setName(tr("acceptance"));
  QPen acceptance_pen(QColor(0, 150, 100));
  acceptance_pen.setWidthF(2.0);
  acceptance_->setPen(acceptance_pen);
  acceptance_->setPointsVisible(true);
  target_->setName(tr("target"));
  QPen target_pen(QColor(31, 119, 180, 140));
  target_pen.setStyle(Qt::DashLine);
  target_->setPen(target_pen);
  AddSeries(target_);
  AddSeries(ess_);
  AddSeries(acceptance_);
  SetTitle(tr("ESS and acceptance per stage"));
  SetAxisTitles(tr("stage"), tr("fraction of M"));
  SetNiceRange(x_axis(), 0.0, 1.0);
  SetNiceRange(y_axis(), 0.0, 1.0);
}

void SmcStageRatePlot::SetStages(const SmcStageTable& table) {
  QList<QPointF> ess;
  QList<QPointF> acceptance;
  for (int s = 0; s < table.size(); ++s) {
    const auto at = static_cast<std::size_t>(s);
    if (table.stage[at] == 0) continue;  // the prior draw: no reweighting, no moves
    if (std::isfinite(table.ess[at])) ess.append(QPointF(table.stage[at], table.ess[at]));
    if (std::isfinite(table.acceptance[at])) {
      acceptance.append(QPointF(table.stage[at], table.acceptance[at]));
    }
  }
  ess_->replace(ess);
  acceptance_->replace(acceptance);
  last_stage_ = table.size() > 0 ? std::max(table.stage.back(), 1) : 1;
  SetNiceRange(x_axis(), 0.0, last_stage_);
  x_axis()->setLabelFormat(QStringLiteral("%d"));
  DrawTarget();
}

void SmcStageRatePlot::SetTargetEss(double fraction) {
  target_fraction_ = std::isfinite(fraction) && fraction > 0.0 && fraction < 1.0 ? fraction : -1.0;
  DrawTarget();
}

void SmcStageRatePlot::DrawTarget() {
  target_->setVisible(target_fraction_ > 0.0);
  if (target_fraction_ <= 0.0) {
    target_->clear();
    return;
  }
  target_->replace(QList<QPointF>{QPointF(0.0, target_fraction_),
                                  QPointF(last_stage_, target_fraction_)});
}

}  // namespace bps::widgets
