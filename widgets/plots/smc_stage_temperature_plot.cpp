#include "plots/smc_stage_temperature_plot.h"

#include <algorithm>
#include <cmath>

#include <QBoxLayout>
#include <QChart>
#include <QCheckBox>
#include <QLineSeries>
#include <QFont>
#include <QLogValueAxis>
#include <QPen>
#include <QValueAxis>

namespace bps::widgets {

SmcStageTemperaturePlot::SmcStageTemperaturePlot(QWidget* parent)
    : ChartPlot(parent), beta_(new QLineSeries(this)), log_axis_(new QLogValueAxis()) {
  beta_->setName(tr("temperature β"));
  QPen pen(QColor(200, 80, 20));
  pen.setWidthF(2.0);
  beta_->setPen(pen);
  beta_->setPointsVisible(true);
  AddSeries(beta_);
  // Both y axes stay on the chart (it owns them); the series is attached to one at a time.
  log_axis_->setBase(10.0);
  log_axis_->setLabelFormat(QStringLiteral("%.0e"));
  // Eight decades of "1e-07" labels are elided to "..." in a narrow plot (the window beside
  // the Hardware dock): a slightly smaller font keeps them whole.
  QFont labels = log_axis_->labelsFont();
  labels.setPointSizeF(labels.pointSizeF() * 0.8);
  log_axis_->setLabelsFont(labels);
  log_axis_->setTitleText(tr("β"));
  chart()->addAxis(log_axis_, Qt::AlignLeft);
  log_axis_->setVisible(false);
  SetTitle(tr("Temperature β per stage"));
  SetAxisTitles(tr("stage"), tr("β"));  // "temperature β" is cut in a quarter window
  SetNiceRange(x_axis(), 0.0, 1.0);
  SetNiceRange(y_axis(), 0.0, 1.0);
  log_box_ = new QCheckBox(tr("log scale"), this);
  log_box_->setToolTip(tr("Temperatures on a log axis: the early stages' small steps show "
                          "(stage 0, β = 0, is drawn on the linear axis only)"));
  static_cast<QBoxLayout*>(layout())->addWidget(log_box_);
  connect(log_box_, &QCheckBox::toggled, this, &SmcStageTemperaturePlot::SetLogScale);
  log_box_->setChecked(true);
}

void SmcStageTemperaturePlot::SetStages(const SmcStageTable& table) {
  table_ = table;
  Redraw();
}

void SmcStageTemperaturePlot::SetLogScale(bool log) {
  if (log != log_) {
    log_ = log;
    beta_->detachAxis(log ? static_cast<QAbstractAxis*>(y_axis()) : log_axis_);
    beta_->attachAxis(log ? static_cast<QAbstractAxis*>(log_axis_) : y_axis());
    y_axis()->setVisible(!log);
    log_axis_->setVisible(log);
  }
  if (log_box_->isChecked() != log) log_box_->setChecked(log);
  Redraw();
}

void SmcStageTemperaturePlot::Redraw() {
  QList<QPointF> points;
  double smallest = 1.0;
  for (int s = 0; s < table_.size(); ++s) {
    const double beta = table_.beta[static_cast<std::size_t>(s)];
    if (!std::isfinite(beta) || (log_ && !(beta > 0.0))) continue;
    points.append(QPointF(table_.stage[static_cast<std::size_t>(s)], beta));
    if (beta > 0.0) smallest = std::min(smallest, beta);
  }
  beta_->replace(points);
  if (log_) {
    // Whole decades from below the smallest temperature to 1.
    log_axis_->setRange(std::pow(10.0, std::floor(std::log10(smallest))), 1.0);
  }
  const int last = table_.size() > 0 ? table_.stage.back() : 1;
  SetNiceRange(x_axis(), 0.0, std::max(last, 1));
  x_axis()->setLabelFormat(QStringLiteral("%d"));
}

}  // namespace bps::widgets
