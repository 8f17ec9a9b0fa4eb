#pragma once
/// One parameter's population at a few stages of a tempered SMC run, overlaid (issue 13): each
/// chosen stage's histogram as a step line, lighter for earlier stages and darker for later
/// ones, named "stage s, β b" (the page shows one legend for all plots, SmcStagePage), so
/// that a reader sees at a glance how the population narrows from the prior (stage 0) to the
/// posterior (beta = 1). Overlaid rather than one stage at a time behind a slider: the
/// comparison is the point, and a slider hides it behind an interaction a new user must find.
///
/// Each stage is binned over its own range (BinCount equal bins) and drawn as a density
/// (count / (samples x bin width); its ticks are not labelled, the shape is what matters), so
/// that a wide prior and a narrow posterior are both drawn with their shape and equal areas;
/// on shared bins a narrow posterior would be one bar.

#include <vector>

#include "plots/chart_plot.h"
#include "plots/smc_stage_table.h"

class QLineSeries;

namespace bps::widgets {

class SmcStageHistogramPlot : public ChartPlot {
  Q_OBJECT

 public:
  explicit SmcStageHistogramPlot(QWidget* parent = nullptr);

  /// The parameter's name and unit, for the title and axes; an empty unit is left out.
  void SetParameter(const QString& name, const QString& unit = QString());

  /// values[i] is the parameter in row i of the run (count rows); `stages` are indices into
  /// `table` (PickSmcStages), each drawn from its rows. Non-finite values are left out.
  void SetStages(const double* values, int count, const SmcStageTable& table,
                 const std::vector<int>& stages);

  /// The stage numbers drawn, in order (SmcStageTable::stage of each).
  const std::vector<int>& shown_stages() const { return shown_; }
  /// The step line of the i-th stage drawn (nullptr past the end).
  QLineSeries* stage_series(int i) const;
  /// The samples binned for the i-th stage drawn.
  int stage_samples(int i) const;

  /// Bins of a stage of `samples` values: sqrt(samples) in [kMinBins, kMaxBins] (a common
  /// rule; 24 bins made a 200-particle population's five overlaid outlines a jagged tangle).
  static int BinCount(int samples);
  static constexpr int kMinBins = 8;
  static constexpr int kMaxBins = 40;
  /// At most this many stages are overlaid (more lines would not be told apart).
  static constexpr int kMaxStages = 6;

 private:
  std::vector<QLineSeries*> lines_;
  std::vector<int> shown_;
  std::vector<int> samples_;
  QString unit_;
};

/// The colour of the i-th of `count` overlaid stages: one hue, light (early) to dark (late).
QColor SmcStageColor(int i, int count);

}  // namespace bps::widgets
