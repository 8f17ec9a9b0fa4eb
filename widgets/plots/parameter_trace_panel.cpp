#include "plots/parameter_trace_panel.h"

#include <algorithm>
#include <vector>

#include "plots/trace_plot.h"

namespace bps::widgets {

ParameterTracePanel::ParameterTracePanel(QWidget* parent) : PlotGrid(parent) {}

void ParameterTracePanel::SetParameters(const QStringList& names, const QStringList& units) {
  std::vector<QWidget*> plots;
  for (int i = 0; i < names.size(); ++i) {
    auto* trace = new TracePlot();
    trace->SetParameter(names[i], i < units.size() ? units[i] : QString());
    trace->SetBurnIn(burn_in_);
    plots.push_back(trace);
  }
  SetPlots(std::move(plots));
}

void ParameterTracePanel::SetSamples(const double* samples, int count, int dimension,
                                    int first_iteration) {
  SetParameterColumns(SplitColumns(samples, count, dimension), first_iteration);
}

void ParameterTracePanel::SetParameterColumns(const std::vector<std::vector<double>>& columns, int first_iteration) {
  const int plots = std::min(static_cast<int>(columns.size()), plot_count());
  for (int k = 0; k < plots; ++k) {
    if (!plot_shown(k)) continue;  // a hidden plot is drawn when it is shown again
    plot(k)->SetData(columns[k].data(), static_cast<int>(columns[k].size()), first_iteration);
  }
}

void ParameterTracePanel::SetChainColumns(
    const std::vector<std::vector<std::vector<double>>>& theta, int first_iteration) {
  const int plots = std::min(static_cast<int>(theta.size()), plot_count());
  for (int k = 0; k < plots; ++k) {
    if (plot_shown(k)) plot(k)->SetChains(theta[k], first_iteration);
  }
}

void ParameterTracePanel::SetBurnIn(int burn_in_iterations) {
  burn_in_ = burn_in_iterations;
  for (int k = 0; k < plot_count(); ++k) plot(k)->SetBurnIn(burn_in_iterations);
}

TracePlot* ParameterTracePanel::plot(int index) const {
  return static_cast<TracePlot*>(plot_widget(index));
}

}  // namespace bps::widgets
