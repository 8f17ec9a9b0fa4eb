#include "plots/parameter_histogram_panel.h"

#include <algorithm>
#include <vector>

#include "plots/histogram_plot.h"

namespace bps::widgets {

ParameterHistogramPanel::ParameterHistogramPanel(QWidget* parent) : PlotGrid(parent) {}

void ParameterHistogramPanel::SetParameters(const QStringList& names, const QStringList& units) {
  std::vector<QWidget*> plots;
  for (int i = 0; i < names.size(); ++i) {
    auto* histogram = new HistogramPlot();
    histogram->SetParameter(names[i], i < units.size() ? units[i] : QString());
    histogram->SetBurnIn(burn_in_);
    if (bins_ > 0) histogram->SetBinCount(bins_);
    histogram->SetPerChain(per_chain_);
    plots.push_back(histogram);
  }
  SetPlots(std::move(plots));
}

void ParameterHistogramPanel::SetSamples(const double* samples, int count, int dimension,
                                        int first_iteration) {
  SetParameterColumns(SplitColumns(samples, count, dimension), first_iteration);
}

void ParameterHistogramPanel::SetParameterColumns(const std::vector<std::vector<double>>& columns, int first_iteration) {
  const int plots = std::min(static_cast<int>(columns.size()), plot_count());
  for (int k = 0; k < plots; ++k) {
    if (!plot_shown(k)) continue;  // a hidden plot is drawn when it is shown again
    plot(k)->SetData(columns[k].data(), static_cast<int>(columns[k].size()), first_iteration);
  }
}

void ParameterHistogramPanel::SetChainColumns(
    const std::vector<std::vector<std::vector<double>>>& theta,
    const std::vector<int>& first_iterations) {
  const int plots = std::min(static_cast<int>(theta.size()), plot_count());
  for (int k = 0; k < plots; ++k) {
    if (plot_shown(k)) plot(k)->SetChains(theta[k], first_iterations);
  }
}

void ParameterHistogramPanel::SetPerChain(bool per_chain) {
  per_chain_ = per_chain;
  for (int k = 0; k < plot_count(); ++k) plot(k)->SetPerChain(per_chain);
}

void ParameterHistogramPanel::SetBurnIn(int burn_in_iterations) {
  burn_in_ = burn_in_iterations;
  for (int k = 0; k < plot_count(); ++k) plot(k)->SetBurnIn(burn_in_iterations);
}

void ParameterHistogramPanel::SetBinCount(int bins) {
  bins_ = bins;
  for (int k = 0; k < plot_count(); ++k) plot(k)->SetBinCount(bins);
}

HistogramPlot* ParameterHistogramPanel::plot(int index) const {
  return static_cast<HistogramPlot*>(plot_widget(index));
}

}  // namespace bps::widgets
