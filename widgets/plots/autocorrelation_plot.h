#pragma once
/// The autocorrelation of one parameter's post-burn-in draws against the lag, one line per
/// chain in ChainColor(c) (issue 12, point 4): how many iterations apart two draws must be to
/// be nearly independent. A dotted zero line; the y axis spans [-0.2, 1] at least.

#include <vector>

#include "plots/chart_plot.h"
#include "plots/plot_grid.h"

class QLineSeries;

namespace bps::widgets {

class AutocorrelationPlot : public ChartPlot {
  Q_OBJECT

 public:
  explicit AutocorrelationPlot(QWidget* parent = nullptr);

  void SetParameter(const QString& name);
  /// rho[c][lag] for lag 0, 1, ...: chain c's autocorrelation (bps::Autocorrelation).
  void SetData(const std::vector<std::vector<double>>& rho);

  int chain_count() const { return static_cast<int>(lines_.size()); }
  QLineSeries* chain_series(int chain) const;

 private:
  std::vector<QLineSeries*> lines_;
  QLineSeries* zero_ = nullptr;
};

/// One AutocorrelationPlot per parameter in a grid, shown as the parameter picker chooses.
class AutocorrelationPanel : public PlotGrid {
  Q_OBJECT

 public:
  explicit AutocorrelationPanel(QWidget* parent = nullptr);
  void SetParameters(const QStringList& names);
  /// rho[k][c][lag]: parameter k's plot gets rho[k] (fewer entries: those plots are emptied).
  void SetData(const std::vector<std::vector<std::vector<double>>>& rho);
  AutocorrelationPlot* plot(int index) const;
};

}  // namespace bps::widgets
