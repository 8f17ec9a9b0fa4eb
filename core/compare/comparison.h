#pragma once
/// A comparison run step by step (STYLE.md, "Algorithms can be stepped"): the runs of a
/// ComparePlan one after another, each driven through ExperimentRunner, each finished run's
/// point estimate scored by the noise-free test run (metrics/test_run.h). `bps compare` and
/// the workbench's compare worker thread both call Step() until done(), checking their own
/// stop flag (Ctrl-C, the Stop button) in between, and read progress and results from here.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "compare/compare_plan.h"
#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"
#include "metrics/balance_rate.h"
#include "metrics/test_run.h"

namespace bps {

/// One finished run of one entry of the plan.
struct CompareRun {
  int entry = 0;  ///< index into ComparePlan::entries
  int run = 1;    ///< 1-based
  std::uint64_t seed = 0;
  std::string algorithm;       ///< experiment.algorithm.type
  int iterations_done = 0;     ///< adaptive PD may stop before its planned count
  double seconds = 0.0;        ///< wall time from Initialize() to the last Step()
  /// The learning curve as the runner records it (IterationRecord::objective): PMMH log J_hat
  /// at iterations 0..K, a gradient method the batch's average return at 1..K, adaptive PD
  /// the run's mean |e| in mm at 1..K. `curve_quantity` names it.
  std::string curve_quantity;
  std::vector<double> curve;
  int curve_first_iteration = 0;
  int rollouts_per_iteration = 1;
  /// PMMH: the posterior mean over the last quarter of the samples; the others the final theta.
  Eigen::VectorXd point_estimate;
  TestRunScore score;  ///< the noise-free test run of point_estimate
  /// point_estimate's noise-free test runs from kBalanceStarts starts of the plant's initial
  /// distribution (metrics/balance_rate.h); no runs (starts 0) for a task without success
  /// bounds (the pantograph tracks, it does not balance).
  BalanceRate balance;
};

/// The run's curve as a return R per iteration, so that algorithms overlay on one axis: a
/// gradient method's average batch return, PMMH's log J_hat / kappa (R itself for N = 1);
/// empty when the objective is not a return (adaptive PD's tracking error).
std::vector<double> ReturnCurve(const CompareRun& run, double kappa);

class Comparison {
 public:
  /// Takes the plan (MakeComparePlan validated it). The test run of every entry starts from
  /// the first entry's TestRunInitialState (a group shares its plant), or the entry's own
  /// where the state dimension differs.
  explicit Comparison(ComparePlan plan);
  ~Comparison();
  Comparison(const Comparison&) = delete;
  Comparison& operator=(const Comparison&) = delete;

  /// One iteration of the run in progress; starts the next run first (building its model and
  /// runner and calling Initialize(): PMMH estimates its initial state there) when none is in
  /// progress. Returns true when this step finished a run: it is then finished_runs().back()
  /// and runner() is still its runner, until the next Step(). Requires !done().
  bool Step();
  /// Every run of the plan finished.
  bool done() const;
  /// No run in progress: the next Step() starts run next_run() of entry next_entry().
  bool between_runs() const { return runner_ == nullptr || runner_->done(); }
  int next_entry() const { return next_entry_; }
  int next_run() const { return next_run_; }

  const ComparePlan& plan() const { return plan_; }
  const std::vector<CompareRun>& finished_runs() const { return finished_; }
  /// The finished runs of entry `entry`, in run order.
  std::vector<CompareRun> RunsOf(int entry) const;

  /// The run in progress (or just finished): its runner, experiment (seed applied), entry and
  /// run number; runner() is null before the first Step().
  const ExperimentRunner* runner() const { return runner_.get(); }
  const Experiment& current_experiment() const;
  int current_entry() const { return current_entry_; }
  int current_run() const { return current_run_; }

  /// Progress in the algorithms' own iterations and in rollouts (episodes), including the run
  /// in progress. PMMH's initial estimate counts as one iteration's rollouts. The planned
  /// totals shrink when an adaptive-PD run stops early, so that a bar reaches its end.
  long long iterations_done() const;
  long long iterations_planned() const;
  long long rollouts_done() const;
  long long rollouts_planned() const;

  /// The initial state every test run starts from (SI units, the plant's state order).
  const std::vector<double>& test_initial_state() const { return initial_state_; }
  const std::vector<std::string>& state_names() const { return state_names_; }

 private:
  void StartRun();
  void FinishRun();

  ComparePlan plan_;
  std::vector<double> initial_state_;
  std::vector<std::string> state_names_;
  int next_entry_ = 0;
  int next_run_ = 1;
  int current_entry_ = -1;
  int current_run_ = 0;
  Experiment current_experiment_;
  std::unique_ptr<ExperimentModel> model_;  // outlives runner_ (declared first, freed last)
  std::unique_ptr<ExperimentRunner> runner_;
  std::chrono::steady_clock::time_point run_start_;
  std::vector<CompareRun> finished_;
  long long iterations_before_ = 0;  // of the finished runs
  long long rollouts_before_ = 0;
  long long unplanned_iterations_ = 0;  // planned but not run: adaptive PD stopped early
  long long unplanned_rollouts_ = 0;
};

}  // namespace bps
