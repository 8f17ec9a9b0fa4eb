#include "compare/compare_table.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace bps {

namespace {

// The shortest %.*g text that reads back as `value`: 1256.1 stays "1256.1".
std::string ShortestNumber(double value) {
  char buffer[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

}  // namespace

std::string ReferenceValueText(const ReferenceFigure& reference) {
  return reference.value ? ShortestNumber(*reference.value) : std::string();
}

std::string ReferenceText(const ReferenceFigure& reference) {
  if (!reference.value) return reference.note;
  const std::string value = ReferenceValueText(reference);
  return reference.unit.empty() ? value : value + " " + reference.unit;
}

CompareRow SummarizeRuns(const CompareEntry& entry, const std::vector<CompareRun>& runs) {
  CompareRow row;
  row.name = entry.name;
  row.algorithm = entry.experiment.algorithm.type();
  if (entry.experiment.reference) row.reference = ReferenceText(*entry.experiment.reference);
  row.runs = static_cast<int>(runs.size());
  if (runs.empty()) return row;
  for (const SignalIae& figure : runs.front().score.figures) {
    row.figure_names.push_back(figure.name);
  }
  const std::size_t figures = row.figure_names.size();
  row.mean_point_estimate = Eigen::VectorXd::Zero(runs.front().point_estimate.size());
  double settled = 0.0;
  double balance_sum = 0.0;
  int balance_runs = 0;
  for (const CompareRun& run : runs) {
    if (run.balance.starts > 0) {
      balance_sum += run.balance.rate();
      ++balance_runs;
    }
    row.balanced += run.score.balanced ? 1 : 0;
    row.diverged += run.score.diverged ? 1 : 0;
    row.mean_point_estimate += run.point_estimate;
    settled += SettledIteration(run.curve, run.curve_first_iteration);
  }
  row.mean_point_estimate /= static_cast<double>(runs.size());
  row.mean_balance_rate = balance_runs > 0 ? balance_sum / balance_runs : NAN;
  row.mean_settled_iteration = settled / static_cast<double>(runs.size());
  row.iterations_done = runs.front().iterations_done;
  for (std::size_t i = 0; i < figures; ++i) {
    std::vector<double> iae;
    std::vector<double> step_sum;
    for (const CompareRun& run : runs) {
      iae.push_back(run.score.figures.at(i).iae);
      step_sum.push_back(run.score.figures.at(i).step_sum);
    }
    row.iae.push_back(FiniteMoments(iae));
    row.step_sum.push_back(FiniteMoments(step_sum));
  }
  return row;
}

std::vector<CompareRow> CompareTable(const Comparison& comparison) {
  std::vector<CompareRow> rows;
  const std::vector<CompareEntry>& entries = comparison.plan().entries;
  for (int e = 0; e < static_cast<int>(entries.size()); ++e) {
    rows.push_back(SummarizeRuns(entries[e], comparison.RunsOf(e)));
  }
  return rows;
}

}  // namespace bps
