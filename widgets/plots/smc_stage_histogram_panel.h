#pragma once
/// One SmcStageHistogramPlot per parameter in a grid: the population's marginals at a few
/// stages of a tempered SMC run, overlaid (issue 13).

#include <vector>

#include <QStringList>

#include "plots/plot_grid.h"
#include "plots/smc_stage_table.h"

namespace bps::widgets {

class SmcStageHistogramPlot;

class SmcStageHistogramPanel : public PlotGrid {
  Q_OBJECT

 public:
  explicit SmcStageHistogramPanel(QWidget* parent = nullptr);

  /// One plot per name; units[i], if given, labels plot i's axes. Replaces the old plots.
  void SetParameters(const QStringList& names, const QStringList& units = QStringList());
  /// columns[k][i] is parameter k in row i; every shown plot draws `stages` (indices into
  /// `table`). Hidden plots are skipped: call again after showing them.
  void SetStages(const std::vector<std::vector<double>>& columns, const SmcStageTable& table,
                 const std::vector<int>& stages);
  SmcStageHistogramPlot* plot(int index) const;
};

}  // namespace bps::widgets
