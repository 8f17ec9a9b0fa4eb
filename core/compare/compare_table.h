#pragma once
/// The comparison table: one row per experiment, its test-run figures as mean +- sd over the
/// runs finished so far (thesis tables 5.3 and 5.5), the learned gains and the settled
/// iteration, and the reference figure the experiment file gives (Experiment::reference).
/// Both `bps compare` and the Compare window print these rows; they only format them.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "compare/compare_statistics.h"
#include "compare/comparison.h"
#include "experiment/experiment.h"

namespace bps {

struct CompareRow {
  std::string name;       ///< the entry's name (preset)
  std::string algorithm;  ///< algorithm.type
  int runs = 0;           ///< finished runs summarised
  int balanced = 0;       ///< runs whose test run balanced (TestRunScore::balanced)
  int diverged = 0;       ///< runs whose test run blew up (left out of the moments)
  /// Over the runs, the mean of each run's balance rate from kBalanceStarts starts
  /// (CompareRun::balance), in [0, 1]; NaN when no run measured one (a tracking task).
  double mean_balance_rate = 0.0;
  /// The reported signals' names, then the total's ("phi", "p", "a", "phi+p+a").
  std::vector<std::string> figure_names;
  /// Per figure: FiniteMoments over the runs of IAE = sum_t |x_t| dt (unit of the signal x s)
  /// and of the step sum sum_t |x_t| (the scale of the thesis' table 5.3).
  std::vector<MeanSd> iae;
  std::vector<MeanSd> step_sum;
  Eigen::VectorXd mean_point_estimate;  ///< over the runs; empty for no run
  double mean_settled_iteration = 0.0;  ///< SettledIteration averaged over the runs
  int iterations_done = 0;              ///< of the first run
  /// The experiment's reference figure as text (ReferenceText), "" when it has none.
  std::string reference;
};

/// The row of `entry` from `runs`, its finished runs (all with the same CompareRun::entry);
/// with no runs, only the name, algorithm and reference are set.
CompareRow SummarizeRuns(const CompareEntry& entry, const std::vector<CompareRun>& runs);
/// Every entry's row, in the plan's order.
std::vector<CompareRow> CompareTable(const Comparison& comparison);

/// "1256.1", "0.2457 mm" (value then unit), or the note ("did not converge"); the value in the
/// shortest form that reads back exactly.
std::string ReferenceText(const ReferenceFigure& reference);
/// The reference's value alone ("0.2457"), "" when it has only a note.
std::string ReferenceValueText(const ReferenceFigure& reference);

}  // namespace bps
