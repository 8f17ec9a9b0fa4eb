#include "compare_report.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "compare/compare_statistics.h"
#include "compare/compare_table.h"
#include "io/csv_writer.h"
#include "progress_reporter.h"
#include "tracking_metrics.h"

namespace bps::cli {

namespace {

// Tracking figure `index` (0 RMSE x, 1 RMSE y, 2 IAE x, 3 IAE y; mm and mm s) of every run.
std::vector<double> TrackingOverRuns(const std::vector<CompareRun>& runs,
                                     const PlanarTracking& tracking, int index) {
  std::vector<double> values;
  for (const CompareRun& run : runs) {
    const TrackingMetrics m = ComputeTracking(run.score.trajectory, tracking);
    const double figures[4] = {m.rmse_x_mm, m.rmse_y_mm, m.iae_x_mm_s, m.iae_y_mm_s};
    values.push_back(figures[index]);
  }
  return values;
}

// The plant's tracking when the comparison's plant follows a planar path (the pantograph).
std::optional<PlanarTracking> ComparisonTracking(const Comparison& comparison) {
  if (comparison.plan().entries.empty()) return std::nullopt;
  return TrackingOf(comparison.plan().entries.front().experiment);
}

// The first entry's figure names as CSV column stems: the signals, then "total".
std::vector<std::string> ColumnStems(const std::vector<CompareRow>& rows) {
  std::vector<std::string> stems = rows.front().figure_names;
  if (!stems.empty()) stems.back() = "total";
  return stems;
}

std::string ReferenceValue(const CompareEntry& entry) {
  return entry.experiment.reference ? ReferenceValueText(*entry.experiment.reference) : "";
}

std::string JoinTheta(const Eigen::VectorXd& theta) {
  std::string text;
  char buffer[32];
  for (int k = 0; k < theta.size(); ++k) {
    std::snprintf(buffer, sizeof buffer, "%.10g", theta[k]);
    if (k > 0) text += ";";
    text += buffer;
  }
  return text;
}

// Decimals that give a table number about four significant digits; -1 for the %g range.
int TableDecimals(double value) {
  const double size = std::abs(value);
  if (!std::isfinite(value) || size >= 1e7 || (size < 1e-3 && value != 0.0)) return -1;
  return size >= 1000.0 ? 0 : size >= 100.0 ? 1 : size >= 10.0 ? 2 : 3;
}

std::string TableNumber(double value, int decimals) {
  char buffer[32];
  if (decimals < 0 || !std::isfinite(value)) {
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  }
  return buffer;
}

// "mean +- sd", the sd to the mean's decimals (or %g when it would round to 0); "*" when
// some runs were left out as diverged, "diverged" when all were.
std::string MeanSdText(const MeanSd& moments) {
  if (moments.count > 0 && moments.excluded == moments.count) return "diverged";
  const std::string mark = moments.excluded > 0 ? "*" : "";
  const int decimals = TableDecimals(moments.mean);
  const std::string mean = TableNumber(moments.mean, decimals);
  if (std::isnan(moments.sd)) return mean + mark;
  const bool visible = decimals >= 0 && moments.sd >= 0.5 * std::pow(10.0, -decimals);
  return mean + " +- " + TableNumber(moments.sd, visible || moments.sd == 0.0 ? decimals : -1) +
         mark;
}

// The mean balance rate from many starts as a percentage, "-" when none was measured.
std::string BalanceRateText(double rate) {
  if (std::isnan(rate)) return "-";
  char text[16];
  std::snprintf(text, sizeof text, "%.0f%%", 100.0 * rate);
  return text;
}

void PrintBlock(const std::vector<CompareRow>& rows, bool with_dt, int name_width) {
  const std::vector<std::string>& names = rows.front().figure_names;
  const int count = static_cast<int>(names.size());
  std::printf("  %-12s  %-*s", "algorithm", name_width, "preset");
  for (int i = 0; i < count; ++i) std::printf("  %18s", names[i].c_str());
  std::printf("  %8s  %10s%s\n", "balanced", "100 starts", with_dt ? "" : "  thesis 5.3");
  for (const CompareRow& row : rows) {
    std::printf("  %-12s  %-*s", row.algorithm.c_str(), name_width, row.name.c_str());
    for (int i = 0; i < count; ++i) {
      std::printf("  %18s", MeanSdText(with_dt ? row.iae[i] : row.step_sum[i]).c_str());
    }
    char balanced[32];
    std::snprintf(balanced, sizeof balanced, "%d/%d", row.balanced, row.runs);
    std::printf("  %8s  %10s", balanced, BalanceRateText(row.mean_balance_rate).c_str());
    if (!with_dt) std::printf("  %s", row.reference.empty() ? "-" : row.reference.c_str());
    std::printf("\n");
  }
}

void PrintTrackingBlock(const Comparison& comparison, const std::vector<CompareRow>& rows,
                        int name_width) {
  std::printf("\ntracking error of the test run (mm; IAE = sum_t |e_t| dt in mm s), beside the\n"
              "thesis' table 5.5 IAE (mm):\n");
  std::printf("  %-12s  %-*s", "algorithm", name_width, "preset");
  for (const char* name : {"RMSE x", "RMSE y", "IAE x", "IAE y"}) std::printf("  %18s", name);
  std::printf("  %s\n", "thesis 5.5");
  const PlanarTracking tracking = *ComparisonTracking(comparison);
  for (std::size_t e = 0; e < rows.size(); ++e) {
    const std::vector<CompareRun> runs = comparison.RunsOf(static_cast<int>(e));
    std::printf("  %-12s  %-*s", rows[e].algorithm.c_str(), name_width, rows[e].name.c_str());
    for (int figure = 0; figure < 4; ++figure) {
      const MeanSd moments = FiniteMoments(TrackingOverRuns(runs, tracking, figure));
      std::printf("  %18s", MeanSdText(moments).c_str());
    }
    const std::string thesis = ReferenceValue(comparison.plan().entries[e]);
    std::printf("  %s\n", thesis.empty() ? "-" : thesis.c_str());
  }
  std::printf("\nlearned gains (kp_x, kp_y, kd_x, kd_y; mean over the runs) and the iteration\n"
              "at which the learning curve first came within 10%% of its last-quarter mean\n"
              "(of its rise from the first value; mean over the runs):\n");
  for (const CompareRow& row : rows) {
    std::printf("  %-*s  theta = (%s), settled at iteration %.0f of %d\n", name_width + 14,
                row.name.c_str(), JoinTheta(row.mean_point_estimate).c_str(),
                row.mean_settled_iteration, row.iterations_done);
  }
}

}  // namespace

void WriteCurves(std::FILE* file, const Comparison& comparison) {
  CsvWriter csv(file);
  csv.Header({"preset", "algorithm", "quantity", "iteration", "rollouts", "mean", "sd", "runs"});
  const std::vector<CompareEntry>& entries = comparison.plan().entries;
  for (int e = 0; e < static_cast<int>(entries.size()); ++e) {
    const std::vector<CompareRun> runs = comparison.RunsOf(e);
    if (runs.empty()) continue;
    std::vector<const std::vector<double>*> curves;
    for (const CompareRun& run : runs) curves.push_back(&run.curve);
    const CompareRun& first = runs.front();
    for (const CurvePoint& point : CurveStatistics(curves, first.curve_first_iteration,
                                                   first.rollouts_per_iteration)) {
      csv.Text(entries[e].name).Text(first.algorithm).Text(first.curve_quantity);
      csv.Int(point.iteration).Int(point.rollouts).Double(point.mean).Double(point.sd);
      csv.Int(static_cast<long long>(runs.size()));
      csv.EndRow();
    }
  }
}

void WriteTestRuns(std::FILE* file, const Comparison& comparison) {
  CsvWriter csv(file);
  const std::vector<std::string> stems = ColumnStems(CompareTable(comparison));
  std::vector<std::string> header = {"preset", "algorithm", "run", "seed", "seconds",
                                     "failed_at", "balanced", "diverged", "balance_rate"};
  for (const std::string& stem : stems) header.push_back("iae_" + stem);
  for (const std::string& stem : stems) header.push_back("sum_" + stem);
  header.insert(header.end(), {"final_curve_value", "point_estimate"});
  csv.Header(header);
  const std::vector<CompareEntry>& entries = comparison.plan().entries;
  for (int e = 0; e < static_cast<int>(entries.size()); ++e) {
    for (const CompareRun& run : comparison.RunsOf(e)) {
      csv.Text(entries[e].name).Text(run.algorithm).Int(run.run);
      csv.Int(static_cast<long long>(run.seed)).Double(run.seconds);
      csv.Int(run.score.trajectory.failed_at).Int(run.score.balanced ? 1 : 0);
      csv.Int(run.score.diverged ? 1 : 0);
      csv.Double(run.balance.starts > 0 ? run.balance.rate() : NAN);
      for (const SignalIae& figure : run.score.figures) csv.Double(figure.iae);
      for (const SignalIae& figure : run.score.figures) csv.Double(figure.step_sum);
      csv.Double(run.curve.empty() ? NAN : run.curve.back());
      csv.Text(JoinTheta(run.point_estimate));
      csv.EndRow();
    }
  }
}

void WriteComparison(std::FILE* file, const Comparison& comparison) {
  CsvWriter csv(file);
  const std::vector<CompareRow> rows = CompareTable(comparison);
  const std::vector<std::string> stems = ColumnStems(rows);
  std::vector<std::string> header = {"preset", "algorithm", "runs", "balanced", "diverged",
                                     "mean_balance_rate"};
  for (const char* prefix : {"iae_", "sum_"}) {
    for (const std::string& stem : stems) {
      header.push_back(prefix + stem + "_mean");
      header.push_back(prefix + stem + "_sd");
    }
  }
  header.push_back("thesis_table_5_3");
  const std::optional<PlanarTracking> tracking = ComparisonTracking(comparison);
  if (tracking) {
    for (const char* name : {"rmse_x_mm", "rmse_y_mm", "iae_x_mm_s", "iae_y_mm_s"}) {
      header.push_back(std::string(name) + "_mean");
      header.push_back(std::string(name) + "_sd");
    }
    header.push_back("thesis_table_5_5_iae_mm");
  }
  csv.Header(header);
  for (std::size_t e = 0; e < rows.size(); ++e) {
    const CompareRow& row = rows[e];
    csv.Text(row.name).Text(row.algorithm);
    csv.Int(row.runs).Int(row.balanced).Int(row.diverged).Double(row.mean_balance_rate);
    for (const std::vector<MeanSd>* figures : {&row.iae, &row.step_sum}) {
      for (const MeanSd& moments : *figures) csv.Double(moments.mean).Double(moments.sd);
    }
    csv.Text(row.reference);
    if (tracking) {
      const std::vector<CompareRun> runs = comparison.RunsOf(static_cast<int>(e));
      for (int figure = 0; figure < 4; ++figure) {
        const MeanSd moments = FiniteMoments(TrackingOverRuns(runs, *tracking, figure));
        csv.Double(moments.mean).Double(moments.sd);
      }
      csv.Text(ReferenceValue(comparison.plan().entries[e]));
    }
    csv.EndRow();
  }
}

void PrintCompareTable(const std::string& group, const Comparison& comparison, double seconds) {
  const std::vector<CompareRow> rows = CompareTable(comparison);
  const Experiment& first = comparison.plan().entries.front().experiment;
  std::printf("bps compare %s: %zu presets x %d runs, %s\n", group.c_str(), rows.size(),
              comparison.plan().runs, ProgressReporter::FormatDuration(seconds).c_str());
  const std::vector<double>& initial_state = comparison.test_initial_state();
  const std::vector<std::string>& state_names = comparison.state_names();
  std::string state;
  for (std::size_t k = 0; k < initial_state.size(); ++k) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%s%s = %.6g", k > 0 ? ", " : "",
                  k < state_names.size() ? state_names[k].c_str() : "?", initial_state[k]);
    state += buffer;
  }
  std::printf("test run: noise-free, %d steps from s_1 = (%s)\n"
              "(SI units) at each run's point estimate (pmmh: posterior mean of the last\n"
              "quarter; policy gradients: final theta); mean +- sd over the runs\n",
              first.horizon, state.c_str());
  int width = 6;
  for (const CompareRow& row : rows) width = std::max(width, static_cast<int>(row.name.size()));
  std::printf("\nsum_t |x_t| without dt (the scale of the thesis' table 5.3):\n");
  PrintBlock(rows, false, width);
  std::printf("\nIAE = sum_t |x_t| dt:\n");
  PrintBlock(rows, true, width);
  if (ComparisonTracking(comparison)) PrintTrackingBlock(comparison, rows, width);
  int diverged = 0;
  for (const CompareRow& row : rows) diverged += row.diverged;
  if (diverged > 0) {
    std::printf("\n* over the runs whose test run stayed finite; %d test run%s diverged (a\n"
                "non-finite state), 'diverged' where all of a preset's did\n",
                diverged, diverged == 1 ? "" : "s");
  }
}

}  // namespace bps::cli
