#pragma once
/// One TracePlot per parameter in a grid (thesis figures 5.3 and 5.9).

#include <vector>

#include <QStringList>

#include "plots/plot_grid.h"

namespace bps::widgets {

class TracePlot;

class ParameterTracePanel : public PlotGrid {
  Q_OBJECT

 public:
  explicit ParameterTracePanel(QWidget* parent = nullptr);

  /// One plot per name (e.g. "k_phi"); units[i], if given, labels plot i's y axis. Replaces the
  /// previous plots; the burn-in carries over.
  void SetParameters(const QStringList& names, const QStringList& units = QStringList());

  /// samples is count x dimension, row-major (row i = iteration first_iteration + i), with
  /// dimension == plot_count(); each plot gets its column. Read during the call only.
  void SetSamples(const double* samples, int count, int dimension, int first_iteration);
  /// The same from columns[k][i] (parameter k, iteration first_iteration + i). Plots hidden
  /// by SetShown are skipped (30 decimations a refresh for plots nobody sees): call again after
  /// showing them.
  void SetParameterColumns(const std::vector<std::vector<double>>& columns, int first_iteration);

  /// Several chains: theta[k][c][i] is parameter k of chain c at iteration first_iteration + i
  /// (TracePlot::SetChains). Hidden plots are skipped as above.
  void SetChainColumns(const std::vector<std::vector<std::vector<double>>>& theta,
                       int first_iteration);

  void SetBurnIn(int burn_in_iterations);
  TracePlot* plot(int index) const;

 private:
  int burn_in_ = 0;
};

}  // namespace bps::widgets
