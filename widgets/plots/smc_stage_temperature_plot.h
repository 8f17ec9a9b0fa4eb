#pragma once
/// A tempered SMC run's temperature against its stage (issue 13): beta of each stage as points
/// joined by a line, up to final_beta (1: the posterior). On a log axis by default (the "log
/// scale" box under the chart): an adaptive schedule's temperatures grow by orders of
/// magnitude (1e-7, 1e-6, 1e-5, 0.4, 1 in a cart-pole run), and on a linear axis all but the
/// last stages lie on zero. Stage 0 (beta = 0, the prior) has no place on a log axis and is
/// drawn only on the linear one.

#include "plots/chart_plot.h"
#include "plots/smc_stage_table.h"

class QCheckBox;
class QLineSeries;
class QLogValueAxis;

namespace bps::widgets {

class SmcStageTemperaturePlot : public ChartPlot {
  Q_OBJECT

 public:
  explicit SmcStageTemperaturePlot(QWidget* parent = nullptr);

  /// One point per stage of `table` (the stage's beta at x = stage; beta > 0 only on the log
  /// axis).
  void SetStages(const SmcStageTable& table);
  /// Log (the default) or linear beta axis.
  void SetLogScale(bool log);
  bool log_scale() const { return log_; }

  QLineSeries* beta_series() const { return beta_; }
  QCheckBox* log_box() const { return log_box_; }

 private:
  void Redraw();

  QLineSeries* beta_ = nullptr;
  QLogValueAxis* log_axis_ = nullptr;
  QCheckBox* log_box_ = nullptr;
  SmcStageTable table_;
  bool log_ = false;
};

}  // namespace bps::widgets
