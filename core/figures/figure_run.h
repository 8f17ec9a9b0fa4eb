#pragma once
/// Making one figure (issue 14): the figure's presets run through a Comparison (the same
/// plan, seeds and test-run scores as `bps compare`), step by step so that a worker thread
/// can show progress and stop between steps, keeping of each run what the figure needs (its
/// samples, its curve, its test run). Build() then turns them into the figure's data.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compare/compare_plan.h"
#include "compare/comparison.h"
#include "figures/figure_catalog.h"
#include "figures/figure_data.h"

namespace bps {

struct FigureOptions {
  std::optional<int> runs;  ///< overrides FigureSpec::runs (>= 1)
  /// Scales every preset's iteration count (at least 1 iteration each), keeping the thesis'
  /// equal load between algorithms: 0.1 for a quick look or the README's gallery. (0, 1].
  double iteration_fraction = 1.0;
  std::optional<std::uint64_t> seed;  ///< the first run's seed of every preset
};

/// What a finished run leaves behind for a figure.
struct FigureRunRecord {
  CompareRun run;  ///< curve, point estimate, test run (score.trajectory)
  /// The samples of chain 0 (PMMH) or the thetas used (gradient methods): theta[k][i] is
  /// parameter k at iteration iterations[i]; every iteration the runner recorded.
  std::vector<int> iterations;
  std::vector<std::vector<double>> theta;
};

class FigureRun {
 public:
  /// Plans the figure's runs; throws std::invalid_argument naming what is wrong (an unknown
  /// preset or group, runs < 1, a fraction outside (0, 1]) and ExperimentError for a preset
  /// that does not validate after the overrides.
  FigureRun(const FigureSpec& spec, const FigureOptions& options);
  ~FigureRun();
  FigureRun(const FigureRun&) = delete;
  FigureRun& operator=(const FigureRun&) = delete;

  /// One iteration of the run in progress (Comparison::Step); true when it finished a run.
  bool Step();
  bool done() const;
  /// Rollouts done / planned, in [0, 1].
  double progress() const;
  const FigureSpec& spec() const { return spec_; }
  const FigureOptions& options() const { return options_; }
  const ComparePlan& plan() const;
  const std::vector<FigureRunRecord>& records() const { return records_; }

  /// The figure (BuildFigure of what ran); requires done().
  FigureData Build() const;

 private:
  FigureSpec spec_;
  FigureOptions options_;
  std::unique_ptr<Comparison> comparison_;
  std::vector<FigureRunRecord> records_;
};

/// The figure from finished runs: `records` holds every run of every entry of `plan` (any
/// order). Pure: the tests build figures from runs they made themselves. Traces are thinned
/// to at most kMaxTracePoints points per series by a fixed stride (x stays the true
/// iteration); every other series keeps every point.
FigureData BuildFigure(const FigureSpec& spec, const ComparePlan& plan,
                       const std::vector<FigureRunRecord>& records,
                       const FigureOptions& options);

inline constexpr int kMaxTracePoints = 4000;
/// Bins of a kHistograms panel.
inline constexpr int kHistogramBins = 30;

}  // namespace bps
