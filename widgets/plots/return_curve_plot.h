#pragma once
/// The learning curve: log J_hat per MCMC iteration or the average batch return per gradient
/// iteration (the y title says which). Single-run mode draws one decimated line; compare mode
/// (thesis figures 5.8 and 5.12) draws, per named curve, the mean over its runs with the band
/// mean +- one sample standard deviation shaded in the curve's colour.

#include <vector>

#include <QString>

#include "plots/chart_plot.h"

class QAreaSeries;
class QLineSeries;

namespace bps::widgets {

/// One algorithm's repeated runs: runs[r][i] is run r's value at iteration first_iteration + i.
struct CurveRuns {
  QString name;
  std::vector<std::vector<double>> runs;
  int first_iteration = 0;
};

/// Mean and sample standard deviation (n - 1; 0 for a single run) across runs at each
/// iteration, over the shortest run's length (runs still going are compared where all have
/// data). Non-finite values are left out of that iteration's statistics.
struct CurveBand {
  std::vector<double> mean;
  std::vector<double> sd;
};
CurveBand ComputeCurveBand(const std::vector<std::vector<double>>& runs);

class ReturnCurvePlot : public ChartPlot {
  Q_OBJECT

 public:
  explicit ReturnCurvePlot(QWidget* parent = nullptr);

  /// Single-run mode: values[i] at iteration first_iteration + i. Clears compare mode's curves.
  void SetSingleRun(const double* values, int count, int first_iteration);

  /// Compare mode: one mean line and one band per curve. Clears the single run.
  void SetComparison(const std::vector<CurveRuns>& curves);

  QLineSeries* single_run_series() const { return single_; }
  int curve_count() const { return static_cast<int>(means_.size()); }
  QLineSeries* mean_series(int curve) const { return means_.at(static_cast<std::size_t>(curve)); }
  /// Upper series mean + sd, lower series mean - sd.
  QAreaSeries* band_series(int curve) const { return bands_.at(static_cast<std::size_t>(curve)); }

 private:
  void ClearComparison();

  QLineSeries* single_ = nullptr;
  std::vector<QLineSeries*> means_;
  std::vector<QAreaSeries*> bands_;
};

}  // namespace bps::widgets
