#pragma once
/// The trace of one parameter against the MCMC iteration (thesis figures 5.3, 5.9): the samples,
/// their running mean, and the burn-in region shaded. Live data is decimated to two points per
/// pixel column and each series is replaced once per SetData (STYLE.md, "Live data").

#include <vector>

#include <QColor>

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

  /// Several chains (issue 12): chains[c][i] is chain c's sample of iteration first_iteration
  /// + i; one series per chain in ChainColor(c), named "chain 1".."chain K" in the legend. With
  /// K > 1 the running mean is hidden (K means over K traces would hide the traces); with one
  /// chain this is SetData.
  void SetChains(const std::vector<std::vector<double>>& chains, int first_iteration);
  /// Chains drawn by the last SetData/SetChains (1 for SetData).
  int chain_count() const { return chain_count_; }
  /// Chain c's series; chain 0's is trace_series().
  QLineSeries* chain_series(int chain) const;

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
  void SetChainCount(int chains);

  QLineSeries* trace_ = nullptr;
  QLineSeries* running_mean_ = nullptr;
  std::vector<QLineSeries*> extra_chains_;  // chains 1..K-1
  int chain_count_ = 1;
  QColor single_colour_;
  QLineSeries* burn_in_upper_ = nullptr;
  QLineSeries* burn_in_lower_ = nullptr;
  QAreaSeries* burn_in_area_ = nullptr;
  int burn_in_ = 0;
  int first_iteration_ = 0;
  int count_ = 0;
};

}  // namespace bps::widgets
