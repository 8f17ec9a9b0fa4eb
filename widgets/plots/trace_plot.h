#pragma once
/// The trace of one parameter against the MCMC iteration (thesis figures 5.3, 5.9): the samples,
/// their running mean, and the burn-in region shaded. Live data is decimated to two points per
/// pixel column and each series is replaced once per SetData (STYLE.md, "Live data").

#include "plots/chart_plot.h"

class QAreaSeries;
class QLineSeries;

namespace bps::widgets {

class TracePlot : public ChartPlot {
  Q_OBJECT

 public:
  explicit TracePlot(QWidget* parent = nullptr);

  /// The parameter's name and unit for the title and y axis, e.g. ("k_phi", "N/rad"); an empty
  /// unit leaves the bracket out.
  void SetParameter(const QString& name, const QString& unit = QString());

  /// values[i] is the sample of iteration first_iteration + i, i in [0, count). The data is
  /// read during the call only. Non-finite samples are not drawn and not averaged.
  void SetData(const double* values, int count, int first_iteration);

  /// Iterations [0, burn_in) are burn-in and shaded (the part of it inside the data's range).
  void SetBurnIn(int burn_in_iterations);
  int burn_in() const { return burn_in_; }

  QLineSeries* trace_series() const { return trace_; }
  /// Cumulative mean of the finite samples from the first one given: m_k = mean(values[0..k]).
  QLineSeries* running_mean_series() const { return running_mean_; }
  /// The shaded burn-in rectangle; empty when no given iteration is burn-in.
  QAreaSeries* burn_in_series() const { return burn_in_area_; }

 private:
  void UpdateBurnInShading();

  QLineSeries* trace_ = nullptr;
  QLineSeries* running_mean_ = nullptr;
  QLineSeries* burn_in_upper_ = nullptr;
  QLineSeries* burn_in_lower_ = nullptr;
  QAreaSeries* burn_in_area_ = nullptr;
  int burn_in_ = 0;
  int first_iteration_ = 0;
  int count_ = 0;
};

}  // namespace bps::widgets
