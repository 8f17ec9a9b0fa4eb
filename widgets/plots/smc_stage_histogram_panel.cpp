#include "plots/smc_stage_histogram_panel.h"

#include <algorithm>

#include "plots/smc_stage_histogram_plot.h"

namespace bps::widgets {

SmcStageHistogramPanel::SmcStageHistogramPanel(QWidget* parent) : PlotGrid(parent) {}

void SmcStageHistogramPanel::SetParameters(const QStringList& names, const QStringList& units) {
  std::vector<QWidget*> plots;
  for (int i = 0; i < names.size(); ++i) {
    auto* histogram = new SmcStageHistogramPlot();
    histogram->SetParameter(names[i], i < units.size() ? units[i] : QString());
    plots.push_back(histogram);
  }
  SetPlots(std::move(plots));
}

void SmcStageHistogramPanel::SetStages(const std::vector<std::vector<double>>& columns,
                                       const SmcStageTable& table,
                                       const std::vector<int>& stages) {
  const int plots = std::min(static_cast<int>(columns.size()), plot_count());
  for (int k = 0; k < plots; ++k) {
    if (!plot_shown(k)) continue;
    plot(k)->SetStages(columns[k].data(), static_cast<int>(columns[k].size()), table, stages);
  }
}

SmcStageHistogramPlot* SmcStageHistogramPanel::plot(int index) const {
  return static_cast<SmcStageHistogramPlot*>(plot_widget(index));
}

}  // namespace bps::widgets
