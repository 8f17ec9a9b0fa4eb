#pragma once
/// A tempered SMC run's two fractions per stage (issue 13): the conditional ESS fraction of
/// each stage's reweighting (held at the target by the adaptive schedule, dashed) and the
/// acceptance rate of the stage's pseudo-marginal moves (low: the population hardly moves, and
/// its diversity comes from resampling alone). Both in [0, 1]; stage 0 (the prior draw) has
/// neither a reweighting nor moves and is left out.

#include "plots/chart_plot.h"
#include "plots/smc_stage_table.h"

class QLineSeries;

namespace bps::widgets {

class SmcStageRatePlot : public ChartPlot {
  Q_OBJECT

 public:
  explicit SmcStageRatePlot(QWidget* parent = nullptr);

  /// One point per stage >= 1 of `table` in each series.
  void SetStages(const SmcStageTable& table);
  /// The schedule's target ESS fraction, drawn dashed; NaN (or outside (0, 1)) hides it (a
  /// fixed schedule has no target).
  void SetTargetEss(double fraction);

  QLineSeries* ess_series() const { return ess_; }
  QLineSeries* acceptance_series() const { return acceptance_; }
  QLineSeries* target_series() const { return target_; }

 private:
  void DrawTarget();

  QLineSeries* ess_ = nullptr;
  QLineSeries* acceptance_ = nullptr;
  QLineSeries* target_ = nullptr;
  double target_fraction_ = -1.0;
  int last_stage_ = 1;
};

}  // namespace bps::widgets
