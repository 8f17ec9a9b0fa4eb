// The parts drawn from run 1's samples (chain 0): trace grids (thesis Figs. 5.6, 5.22-5.24),
// last-quarter histograms (5.7, 5.25) and pairwise scatter plots (5.32, 5.33).
#include <algorithm>
#include <cmath>
#include <limits>

#include "figures/figure_parts.h"

namespace bps::internal {
namespace {

// Rows of a record: every parameter has as many values as there are iterations.
int RecordRows(const FigureRunRecord& record) {
  std::size_t rows = record.iterations.size();
  for (const std::vector<double>& values : record.theta) rows = std::min(rows, values.size());
  return static_cast<int>(rows);
}

// Entry e's run-1 samples of parameter k over the last quarter; empty when there are none.
std::vector<double> LastQuarter(const FigureInputs& inputs, int e, int k) {
  const FigureRunRecord* record = inputs.first_run(e);
  if (record == nullptr || k < 0 || k >= static_cast<int>(record->theta.size())) return {};
  const int rows = RecordRows(*record);
  if (rows == 0) return {};
  const std::vector<double>& values = record->theta[k];
  return std::vector<double>(values.begin() + LastQuarterBegin(rows), values.begin() + rows);
}

// The MCMC entries that ran; notes name the others (gradient methods, entries without a run).
std::vector<int> McmcEntries(const FigureInputs& inputs, FigureData& figure) {
  std::vector<int> entries;
  std::vector<std::string> not_mcmc, not_run;
  for (int e = 0; e < inputs.entries(); ++e) {
    if (!inputs.is_mcmc(e)) {
      not_mcmc.push_back(inputs.entry(e).name);
    } else if (inputs.first_run(e) == nullptr) {
      not_run.push_back(inputs.entry(e).name);
    } else {
      entries.push_back(e);
    }
  }
  if (!not_mcmc.empty()) {
    figure.notes.push_back("MCMC samples only: " + JoinNames(not_mcmc) +
                           (not_mcmc.size() == 1 ? " is" : " are") + " left out");
  }
  if (!not_run.empty()) figure.notes.push_back("no run of " + JoinNames(not_run));
  return entries;
}

}  // namespace

void AddTraces(const FigureInputs& inputs, FigureData& figure) {
  int rows = 0;
  for (int e = 0; e < inputs.entries(); ++e) rows = std::max(rows, inputs.parameter_dim(e));
  std::vector<std::string> missing;
  for (int e = 0; e < inputs.entries(); ++e) {
    if (inputs.first_run(e) == nullptr) missing.push_back(inputs.entry(e).name);
  }
  // Row k holds parameter k of every preset, so the grid is read down a column (one preset's
  // parameters) or along a row (one parameter over the presets).
  for (int k = 0; k < rows; ++k) {
    for (int e = 0; e < inputs.entries(); ++e) {
      FigurePanel panel;
      panel.title = k == 0 ? inputs.label(e) : "";
      panel.x = MakeAxis("iteration", "", "");
      const FigureRunRecord* record = inputs.first_run(e);
      if (k >= inputs.parameter_dim(e) || record == nullptr) {
        figure.panels.push_back(std::move(panel));  // keeps the grid; nothing to draw
        continue;
      }
      panel.y = inputs.ParameterAxis(e, k);
      FigureSeries series;
      series.name = inputs.label(e);
      const int count = k < static_cast<int>(record->theta.size()) ? RecordRows(*record) : 0;
      const int stride = std::max(1, (count + kMaxTracePoints - 1) / kMaxTracePoints);
      for (int i = 0; i < count; i += stride) {
        series.x.push_back(static_cast<double>(record->iterations[i]));
        series.y.push_back(record->theta[k][i]);
      }
      panel.series.push_back(std::move(series));
      figure.panels.push_back(std::move(panel));
    }
  }
  if (!missing.empty()) figure.notes.push_back("no run of " + JoinNames(missing));
}

void AddHistograms(const FigureInputs& inputs, FigureData& figure) {
  const std::vector<int> entries = McmcEntries(inputs, figure);
  if (entries.empty()) return;
  int dimension = 0;
  for (int e : entries) dimension = std::max(dimension, inputs.parameter_dim(e));
  for (int k = 0; k < dimension; ++k) {
    // One set of bins over the pooled range, so that the presets' bars compare.
    std::vector<std::vector<double>> samples;
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    for (int e : entries) {
      samples.push_back(LastQuarter(inputs, e, k));
      for (double value : samples.back()) {
        if (!std::isfinite(value)) continue;
        low = std::min(low, value);
        high = std::max(high, value);
      }
    }
    if (!(low <= high)) continue;  // no finite sample of this parameter
    if (low == high) {
      // A chain that never moved (a very short run): one bin's width of 1 around its value.
      low -= 0.5;
      high += 0.5;
    }
    const double width = (high - low) / kHistogramBins;
    FigurePanel panel;
    const int owner = *std::find_if(entries.begin(), entries.end(),
                                    [&](int e) { return k < inputs.parameter_dim(e); });
    panel.x = inputs.ParameterAxis(owner, k);
    panel.y = MakeAxis("count", "", "");
    for (std::size_t j = 0; j < entries.size(); ++j) {
      if (k >= inputs.parameter_dim(entries[j])) continue;
      std::vector<double> counts(kHistogramBins, 0.0);
      for (double value : samples[j]) {
        if (!std::isfinite(value)) continue;
        const int bin = std::clamp(static_cast<int>((value - low) / width), 0, kHistogramBins - 1);
        counts[bin] += 1.0;
      }
      FigureSeries series;
      series.name = inputs.label(entries[j]);
      series.style = SeriesStyle::kBars;
      series.bar_width = width;
      for (int b = 0; b < kHistogramBins; ++b) {
        series.x.push_back(low + (b + 0.5) * width);
        series.y.push_back(counts[b]);
      }
      panel.series.push_back(std::move(series));
    }
    figure.panels.push_back(std::move(panel));
  }
}

void AddScatter(const FigureInputs& inputs, FigureData& figure) {
  const std::vector<int> entries = McmcEntries(inputs, figure);
  if (entries.empty()) return;
  const int first = inputs.spec().scatter_pair[0];
  const int second = inputs.spec().scatter_pair[1];
  const int owner = entries.front();
  const int dimension = inputs.parameter_dim(owner);
  if (first < 0 || second < 0 || first >= dimension || second >= dimension) {
    figure.notes.push_back("the scatter pair (" + std::to_string(first + 1) + ", " +
                           std::to_string(second + 1) + ") is not within the " +
                           std::to_string(dimension) + " parameters");
    return;
  }
  FigurePanel panel;
  panel.x = inputs.ParameterAxis(owner, first);
  panel.y = inputs.ParameterAxis(owner, second);
  for (int e : entries) {
    FigureSeries series;
    series.name = inputs.label(e);
    series.style = SeriesStyle::kScatter;
    series.x = LastQuarter(inputs, e, first);
    series.y = LastQuarter(inputs, e, second);
    // The same rows; a malformed record gives no unpaired point.
    const std::size_t points = std::min(series.x.size(), series.y.size());
    series.x.resize(points);
    series.y.resize(points);
    panel.series.push_back(std::move(series));
  }
  figure.panels.push_back(std::move(panel));
}

}  // namespace bps::internal
