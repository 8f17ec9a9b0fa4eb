#include "plots/adaptation_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QChart>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QPen>
#include <QValueAxis>

#include "plots/acceptance_plot.h"
#include "plots/series_decimation.h"

namespace bps::widgets {

int AdaptationWindow(int count) { return std::max(100, count / 50); }

AdaptationPlot::AdaptationPlot(QWidget* parent)
    : ChartPlot(parent),
      acceptance_(new QLineSeries(this)),
      scale_(new QLineSeries(this)),
      pre_run_(new QLineSeries(this)),
      target_line_(new QLineSeries(this)),
      scale_axis_(new QLogValueAxis(this)) {
  QPen acceptance_pen(QColor(31, 119, 180));
  acceptance_pen.setWidthF(1.5);
  acceptance_->setPen(acceptance_pen);
  QPen target_pen(QColor(31, 119, 180), 1.0, Qt::DashLine);
  target_line_->setPen(target_pen);
  QPen scale_pen(QColor(213, 94, 0));
  scale_pen.setWidthF(1.5);
  scale_->setPen(scale_pen);
  scale_->setName(tr("proposal scale s (right, log)"));
  QPen pre_run_pen(QColor(90, 90, 90), 1.5, Qt::DotLine);
  pre_run_->setPen(pre_run_pen);
  AddSeries(acceptance_);
  AddSeries(target_line_);
  AddSeries(pre_run_);
  chart()->addAxis(scale_axis_, Qt::AlignRight);
  chart()->addSeries(scale_);
  scale_->attachAxis(x_axis());
  scale_->attachAxis(scale_axis_);
  scale_axis_->setBase(10.0);
  // The grid belongs to the acceptance axis; the scale's decades would cross it with more lines.
  scale_axis_->setGridLineVisible(false);
  scale_axis_->setMinorGridLineVisible(false);
  scale_axis_->setLabelFormat(QStringLiteral("%.3g"));
  scale_axis_->setTitleText(tr("proposal scale s"));
  scale_axis_->setLabelsColor(QColor(213, 94, 0));
  scale_axis_->setRange(0.1, 1.0);
  SetAxisTitles(tr("iteration"), tr("acceptance rate"));
  SetNiceRange(y_axis(), 0.0, 1.0);
  SetData(nullptr, nullptr, 0, 1);
}

void AdaptationPlot::SetData(const bool* accepted, const double* scale, int count,
                             int first_iteration) {
  count = accepted != nullptr ? std::max(count, 0) : 0;
  first_iteration_ = first_iteration;
  last_iteration_ = first_iteration + count - 1;
  window_ = AdaptationWindow(count);
  acceptance_->setName(tr("acceptance, last %n proposals", nullptr, window_));
  const int columns = DecimationColumns();
  const std::vector<double> rate = WindowAcceptance(accepted, count, window_);
  acceptance_->replace(ToPointList(DecimateMinMax(rate.data(), count, first_iteration, columns)));

  const bool adapts = scale != nullptr && count > 0;
  SetTitle(scale != nullptr || count == 0
               ? tr("Acceptance and proposal scale")
               : tr("Acceptance in a window growing with the run (fixed proposal: no scale)"));
  scale_->setVisible(adapts);
  scale_axis_->setVisible(adapts);
  if (adapts) {
    // A log axis cannot show s <= 0: such values (and NaN) are gaps.
    std::vector<double> positive(scale, scale + count);
    for (double& s : positive) {
      if (!(s > 0.0) || !std::isfinite(s)) s = std::numeric_limits<double>::quiet_NaN();
    }
    scale_->replace(
        ToPointList(DecimateMinMax(positive.data(), count, first_iteration, columns)));
    double low = 0.0;
    double high = 0.0;
    if (FiniteMinMax(positive.data(), count, &low, &high)) {
      // Whole decades around the data, at least one.
      const double bottom = std::pow(10.0, std::floor(std::log10(low)));
      double top = std::pow(10.0, std::ceil(std::log10(high)));
      if (top <= bottom) top = 10.0 * bottom;
      // A hair wider, so that rounding in the axis' own log10 keeps the end decades labelled.
      scale_axis_->setRange(bottom * 0.999, top * 1.001);
    }
  } else {
    scale_->clear();
  }
  SetNiceRange(x_axis(), first_iteration, first_iteration + std::max(count - 1, 1));
  UpdateMarkers();
}

void AdaptationPlot::SetPreRunEnd(int iteration) {
  pre_run_end_ = iteration;
  UpdateMarkers();
}

void AdaptationPlot::SetTargetAcceptance(double target) {
  target_ = target > 0.0 && target < 1.0 ? target : -1.0;
  UpdateMarkers();
}

void AdaptationPlot::UpdateMarkers() {
  const bool has_data = last_iteration_ >= first_iteration_;
  if (target_ > 0.0 && has_data) {
    target_line_->setName(tr("target %1").arg(target_, 0, 'g', 3));
    target_line_->replace(QList<QPointF>{{x_axis()->min(), target_}, {x_axis()->max(), target_}});
    target_line_->setVisible(true);
  } else {
    target_line_->clear();
    target_line_->setVisible(false);
  }
  if (pre_run_end_ > 0 && has_data && last_iteration_ >= pre_run_end_) {
    pre_run_->setName(tr("end of pre-run (%1)").arg(pre_run_end_));
    pre_run_->replace(QList<QPointF>{{double(pre_run_end_), 0.0}, {double(pre_run_end_), 1.0}});
    pre_run_->setVisible(true);
  } else {
    pre_run_->clear();
    pre_run_->setVisible(false);
  }
}

}  // namespace bps::widgets
