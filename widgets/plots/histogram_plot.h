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
  std::vector<double> kept_;  // those after burn-in
  std::vector<double> counts_;
  std::vector<double> edges_;
  double mean_ = 0.0;
  int bins_ = kDefaultBins;
  int burn_in_ = 0;
};

}  // namespace bps::widgets
