#pragma once
/// A tempered SMC run's temperature against its stage (issue 13): beta of each stage as points
/// joined by a line, from 0 (the prior, stage 0) to final_beta (1: the posterior). The y axis
/// is linear over [0, 1], so that a run's progress towards the posterior reads as a height;
/// the early stages' small temperatures are the stage table's (smc_stage_rate_plot.h shows
/// how hard each step was).

#include "plots/chart_plot.h"
#include "plots/smc_stage_table.h"

class QLineSeries;

namespace bps::widgets {

class SmcStageTemperaturePlot : public ChartPlot {
  Q_OBJECT

 public:
  explicit SmcStageTemperaturePlot(QWidget* parent = nullptr);

  /// One point per stage of `table` (the stage's beta at x = stage).
  void SetStages(const SmcStageTable& table);

  QLineSeries* beta_series() const { return beta_; }

 private:
  QLineSeries* beta_ = nullptr;
};

}  // namespace bps::widgets
