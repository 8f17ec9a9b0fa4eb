// The learning-curve parts: the normalised average return (thesis Fig. 5.2) and the
// convergence bands at equal load (Figs. 5.8, 5.34).
#include <algorithm>
#include <cmath>

#include "compare/compare_statistics.h"
#include "compare/comparison.h"
#include "figures/figure_parts.h"

namespace bps::internal {
namespace {

// Mean +- sd over entry e's runs of their return curves (ReturnCurve); empty when the entry's
// objective is not a return (adaptive PD) or it has no runs.
std::vector<CurvePoint> EntryReturnStatistics(const FigureInputs& inputs, int e) {
  const std::vector<const FigureRunRecord*>& runs = inputs.runs(e);
  if (runs.empty()) return {};
  const double kappa = inputs.entry(e).experiment.kappa;
  std::vector<std::vector<double>> curves;
  for (const FigureRunRecord* record : runs) curves.push_back(ReturnCurve(record->run, kappa));
  std::vector<const std::vector<double>*> pointers;
  for (const std::vector<double>& curve : curves) {
    if (curve.empty()) return {};
    pointers.push_back(&curve);
  }
  const CompareRun& first = runs.front()->run;
  return CurveStatistics(pointers, first.curve_first_iteration, first.rollouts_per_iteration);
}

// Names the entries without a curve: those that did not run, and those whose objective is
// not a return (adaptive PD's tracking error).
void NoteLeftOut(const FigureInputs& inputs, const std::vector<int>& left_out,
                 FigureData& figure) {
  std::vector<std::string> not_run, not_return;
  for (int e : left_out) {
    (inputs.runs(e).empty() ? not_run : not_return).push_back(inputs.entry(e).name);
  }
  if (!not_run.empty()) figure.notes.push_back("no run of " + JoinNames(not_run));
  if (!not_return.empty()) {
    figure.notes.push_back(JoinNames(not_return) + (not_return.size() == 1 ? " has" : " have") +
                           " no return curve (its objective is not a return)");
  }
}

}  // namespace

void AddNormalisedReturn(const FigureInputs& inputs, FigureData& figure) {
  FigurePanel panel;
  panel.x = MakeAxis("iteration", "", "");
  panel.y = MakeAxis("normalised return", "", "");
  std::vector<int> left_out;
  std::vector<std::string> flat;
  for (int e = 0; e < inputs.entries(); ++e) {
    const std::vector<CurvePoint> points = EntryReturnStatistics(inputs, e);
    if (points.empty()) {
      left_out.push_back(e);
      continue;
    }
    double low = points.front().mean, high = points.front().mean;
    for (const CurvePoint& point : points) {
      low = std::min(low, point.mean);
      high = std::max(high, point.mean);
    }
    const double range = high - low;
    FigureSeries series;
    series.name = inputs.label(e);
    for (const CurvePoint& point : points) {
      series.x.push_back(static_cast<double>(point.iteration));
      // A flat curve has no range to rescale by: it is drawn at 0.
      series.y.push_back(range > 0.0 ? (point.mean - low) / range : 0.0);
    }
    if (!(range > 0.0)) flat.push_back(series.name);
    panel.series.push_back(std::move(series));
  }
  NoteLeftOut(inputs, left_out, figure);
  if (!flat.empty()) {
    figure.notes.push_back(JoinNames(flat) + ": the mean return is flat (or not finite), drawn at 0");
  }
  figure.panels.push_back(std::move(panel));
}

void AddConvergence(const FigureInputs& inputs, FigureData& figure) {
  const bool log_return = inputs.spec().log_return;
  FigurePanel panel;
  panel.x = MakeAxis("rollouts", "", "");
  panel.y = MakeAxis(log_return ? "-R" : "return R", "", "");
  panel.y.log_scale = log_return;
  const double sign = log_return ? -1.0 : 1.0;
  std::vector<int> left_out;
  for (int e = 0; e < inputs.entries(); ++e) {
    const std::vector<CurvePoint> points = EntryReturnStatistics(inputs, e);
    if (points.empty()) {
      left_out.push_back(e);
      continue;
    }
    FigureSeries series;
    series.name = inputs.label(e);
    series.style = SeriesStyle::kBand;
    for (const CurvePoint& point : points) {
      // One run has no sd (NaN): its band is the line itself.
      const double sd = std::isnan(point.sd) ? 0.0 : point.sd;
      const double y = sign * point.mean;
      series.x.push_back(static_cast<double>(point.rollouts));
      series.y.push_back(y);
      series.low.push_back(y - sd);
      series.high.push_back(y + sd);
    }
    panel.series.push_back(std::move(series));
  }
  NoteLeftOut(inputs, left_out, figure);
  KeepOutlierOffAxis(panel, figure);
  figure.panels.push_back(std::move(panel));
}

}  // namespace bps::internal
