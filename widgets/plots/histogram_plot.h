#pragma once
/// The histogram of one parameter's samples after burn-in (the posterior marginal of thesis
/// figures 5.4 and 5.10), with the sample mean marked by a vertical line. The bin count is set
/// with the spin box under the chart or SetBinCount.

#include <vector>

#include "plots/chart_plot.h"

class QAreaSeries;
class QLineSeries;
class QSpinBox;

namespace bps::widgets {

class HistogramPlot : public ChartPlot {
  Q_OBJECT

 public:
  explicit HistogramPlot(QWidget* parent = nullptr);

  /// The parameter's name and unit, for the title and x axis; an empty unit is left out.
  void SetParameter(const QString& name, const QString& unit = QString());

  /// values[i] is the sample of iteration first_iteration + i. Only iterations >= burn_in and
  /// finite values are counted; they are copied, so the bins can change later.
  void SetData(const double* values, int count, int first_iteration);
  /// Several chains (issue 12): chains[c][i] is chain c's sample of iteration
  /// first_iterations[c] + i (a missing entry: 0). The burn-in cuts each chain by its own
  /// iterations; the bins are over the pooled samples.
  void SetChains(const std::vector<std::vector<double>>& chains,
                 const std::vector<int>& first_iterations);
  /// false (the default): one histogram of the pooled samples. true, with more than one chain:
  /// each chain's counts over the same bins as a step line in ChainColor(c), no pooled area.
  void SetPerChain(bool per_chain);
  bool per_chain() const { return per_chain_; }
  int chain_count() const { return chains_; }
  /// Chain c's samples per bin (bin_count() entries), after burn-in; empty for no such chain.
  std::vector<double> chain_bin_counts(int chain) const;
  /// Chain c's step line (drawn when per_chain() and chain_count() > 1); nullptr if none.
  QLineSeries* chain_series(int chain) const;
  void SetBurnIn(int burn_in_iterations);
  /// Equal-width bins over [min, max] of the counted samples; clamped to [1, kMaxBins].
  void SetBinCount(int bins);

  int bin_count() const { return bins_; }
  int burn_in() const { return burn_in_; }
  /// Samples per bin, bin_count() entries; they sum to the counted samples.
  const std::vector<double>& bin_counts() const { return counts_; }
  /// bin_count() + 1 edges, increasing.
  const std::vector<double>& bin_edges() const { return edges_; }
  /// Mean of the counted samples (NaN when there is none).
  double mean() const { return mean_; }
  int counted_samples() const { return static_cast<int>(kept_.size()); }

  QAreaSeries* histogram_series() const { return area_; }
  QLineSeries* mean_series() const { return mean_line_; }
  QSpinBox* bin_spin_box() const { return bin_spin_; }

  static constexpr int kMaxBins = 500;
  static constexpr int kDefaultBins = 30;

 private:
  void Rebuild();

  QLineSeries* outline_ = nullptr;
  QLineSeries* baseline_ = nullptr;
  QAreaSeries* area_ = nullptr;
  QLineSeries* mean_line_ = nullptr;
  QSpinBox* bin_spin_ = nullptr;
  std::vector<double> values_;  // all finite samples given, with their iterations
  std::vector<int> iterations_;
  std::vector<int> chain_of_;  // the chain of each entry of values_
  std::vector<int> kept_chain_;
  std::vector<QLineSeries*> chain_lines_;
  int chains_ = 1;
  bool per_chain_ = false;
  std::vector<double> kept_;  // those after burn-in
  std::vector<double> counts_;
  std::vector<double> edges_;
  double mean_ = 0.0;
  int bins_ = kDefaultBins;
  int burn_in_ = 0;
};

}  // namespace bps::widgets
