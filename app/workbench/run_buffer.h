#pragma once
/// The run's data as the GUI sees it: columns of every iteration so far (per-parameter theta,
/// the objective, accepted flags, running acceptance) and the latest noise-free test run. The
/// worker appends under a mutex; the GUI copies only what is new since its last read (on its
/// ~30 ms timer), so neither side slows down however long the run (STYLE.md, "Live data").

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "experiment/run/experiment_runner.h"
#include "rollout/episode.h"

namespace bps::workbench {

/// A slice of the run's rows, column by column. Row r of the run is iteration[r - first_row].
struct RunRows {
  /// The rows begin a run the reader has not seen (a new Start): drop what was read before.
  bool restarted = false;
  int first_row = 0;                      ///< index in the run of the first row here
  std::vector<int> iteration;             ///< PMMH 0, 1, ...; gradient methods 1, 2, ...
  /// IterationRecord::chain of the row, from 0. Several chains' rows may interleave in any
  /// order; each chain's own rows come in increasing iteration (chain_rows.h splits them).
  std::vector<int> chain;
  std::vector<std::vector<double>> theta; ///< theta[k][i]: parameter k of row i
  std::vector<double> objective;          ///< log J_hat (PMMH) or average return (gradient)
  std::vector<std::uint8_t> accepted;     ///< 1 when the row's proposal was accepted
  /// Accepted proposals / iterations of the row's chain up to and including the row (0 at
  /// PMMH's iteration 0); NaN throughout for an algorithm without acceptance (a gradient method).
  std::vector<double> running_acceptance;
  /// The adaptive proposal's global scale the row's iteration used (the runner's "scale" value
  /// column; NaN where a record lacks it); empty for a run without one (RunInfo::has_scale).
  std::vector<double> scale;
  /// values[c][i]: IterationRecord::values[c] of row i (ExperimentRunner::value_columns()
  /// order; NaN where a record has fewer), as many columns as the run's first record has. The
  /// tempered SMC's stage view reads its stage figures here (plots/smc_stage_table.h).
  std::vector<std::vector<double>> values;

  int size() const { return static_cast<int>(iteration.size()); }
  /// Appends `more`, which must continue these rows (more.first_row == first_row + size());
  /// how the GUI grows its own copy from RunBuffer::ReadNew.
  void Append(const RunRows& more);
};

/// Where a reader is: which run, and how many of its rows it has read.
struct RunCursor {
  std::uint64_t run = 0;
  int rows = 0;
};

/// The current run's description, set when it starts.
struct RunInfo {
  std::uint64_t run = 0;  ///< increases with every Reset(); 0 before the first run
  std::vector<std::string> parameter_names;
  std::string objective_name;  ///< objective.name: "log_J_hat", "average_return", ...
  bps::RunObjective objective;  ///< the runner's: name, unit and the texts a view shows
  bool has_acceptance = false;
  bool has_scale = false;       ///< the runner has a "scale" value column (adaptive MCMC)
  int first_iteration = 0;      ///< the first record's iteration (PMMH 0: its initial state)
  int iterations_total = 0;
};

/// A noise-free episode of the policy at the run's point estimate, from a fixed initial state.
struct TestRun {
  Trajectory trajectory;
  Eigen::VectorXd theta;  ///< the point estimate it used
  int iteration = 0;      ///< the last iteration done when theta was taken
  std::uint64_t serial = 0;  ///< increases with every test run stored, across runs
};

class RunBuffer {
 public:
  /// Starts a new run: clears the rows and the test run. `expected_rows` reserves the
  /// columns so that appends never reallocate mid-run. `scale_column`, if >= 0, is the index
  /// in IterationRecord::values of the proposal scale (RunRows::scale).
  void Reset(std::vector<std::string> parameter_names, bps::RunObjective objective,
             bool has_acceptance, int first_iteration, int iterations_total, int expected_rows,
             int scale_column = -1);
  /// The worker's side: one iteration's record (theta of the run's dimension).
  void Append(const IterationRecord& record);
  /// The worker's side: replaces the test run; its serial is assigned here.
  void SetTestRun(TestRun test_run);

  /// Copies the rows `cursor` has not read and advances it. A cursor of another run (or a
  /// fresh one) gets every row of the current run with `restarted` set. Costs O(new rows).
  RunRows ReadNew(RunCursor* cursor) const;
  /// Every row of the current run (for export).
  RunRows ReadAll() const;
  int size() const;
  RunInfo info() const;
  /// The test run if one newer than `*seen_serial` is stored (then *seen_serial is updated);
  /// nullopt otherwise. Pass a pointer to 0 for whatever is there.
  std::optional<TestRun> NewTestRun(std::uint64_t* seen_serial) const;
  std::optional<TestRun> latest_test_run() const;

 private:
  RunRows CopyRows(int first) const;  // requires mutex_ held

  mutable std::mutex mutex_;
  RunInfo info_;
  RunRows rows_;
  std::vector<int> accepted_by_chain_;  // accepted proposals so far, per chain
  int scale_column_ = -1;
  std::optional<TestRun> test_run_;
  std::uint64_t test_run_serial_ = 0;
};

}  // namespace bps::workbench
