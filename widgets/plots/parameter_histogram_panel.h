#pragma once
/// One HistogramPlot per parameter in a grid (thesis figures 5.4 and 5.10).

#include <vector>

#include <QStringList>

#include "plots/plot_grid.h"

namespace bps::widgets {

class HistogramPlot;

class ParameterHistogramPanel : public PlotGrid {
  Q_OBJECT

 public:
  explicit ParameterHistogramPanel(QWidget* parent = nullptr);

  /// One plot per name; units[i], if given, labels plot i's x axis. Replaces the old plots;
  /// burn-in and bin count carry over.
  void SetParameters(const QStringList& names, const QStringList& units = QStringList());

  /// samples is count x dimension, row-major (row i = iteration first_iteration + i).
  void SetSamples(const double* samples, int count, int dimension, int first_iteration);
  /// The same from columns[k][i] (parameter k, iteration first_iteration + i). Plots hidden
  /// by SetShown are skipped (30 decimations a refresh for plots nobody sees): call again after
  /// showing them.
  void SetParameterColumns(const std::vector<std::vector<double>>& columns, int first_iteration);

  /// Several chains: theta[k][c][i] is parameter k of chain c at iteration
  /// first_iterations[c] + i (HistogramPlot::SetChains).
  void SetChainColumns(const std::vector<std::vector<std::vector<double>>>& theta,
                       const std::vector<int>& first_iterations);
  /// Pooled (false, the default) or per chain, for every plot (HistogramPlot::SetPerChain).
  void SetPerChain(bool per_chain);
  bool per_chain() const { return per_chain_; }

  void SetBurnIn(int burn_in_iterations);
  /// The same bin count for every plot (each plot's spin box still changes its own).
  void SetBinCount(int bins);
  HistogramPlot* plot(int index) const;

 private:
  int burn_in_ = 0;
  int bins_ = 0;  // 0: each plot's default
  bool per_chain_ = false;
};

}  // namespace bps::widgets
