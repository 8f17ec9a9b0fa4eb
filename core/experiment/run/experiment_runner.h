#pragma once
/// One learning run of an experiment, whichever its algorithm, behind one steppable interface:
/// what the GUI worker, `bps compare` and the tests drive (STYLE.md, "Algorithms can be
/// stepped"). Initialize() then Step() until done(); the caller pauses or stops between steps.
///
/// An iteration is the algorithm's own unit: a PMMH proposal (N rollouts), a policy-gradient
/// batch, an adaptive-PD run. Each Step() returns that iteration's record; the runner keeps
/// them all (a 50,000-iteration run is a few MB).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "experiment/experiment.h"

namespace bps {

/// One iteration's record: a row of samples.csv / learning.csv.
struct IterationRecord {
  int iteration = 0;         ///< PMMH: 0 is the initial state; gradient methods start at 1
  int chain = 0;             ///< which chain (or learner) of the run produced it, from 0
  Eigen::VectorXd theta;     ///< PMMH: the chain's state after it; gradient: the theta used
  /// The learning curve's value: PMMH log J_hat of the chain's state, a gradient method the
  /// batch's average return R. objective() says which.
  double objective = 0.0;
  bool accepted = false;     ///< PMMH: this iteration's proposal was accepted; else false
  /// The row's other columns, one per ExperimentRunner::value_columns() (integers and flags
  /// as whole numbers).
  std::vector<double> values;
};

/// The translation context of RunObjective's texts (QT_TRANSLATE_NOOP in the runners' files;
/// a Qt view translates them with QCoreApplication::translate).
inline constexpr char kRunObjectiveContext[] = "RunObjective";

/// What IterationRecord::objective is, and how a view shows it.
struct RunObjective {
  std::string name;  ///< its column: "log_J_hat", "average_return", "mean_abs_error_mm"
  std::string unit;  ///< "" for a dimensionless figure, "mm" for the tracking error
  bool higher_is_better = true;
  const char* title = "";       ///< the curve's title, "log Ĵ of the chain's state"
  const char* axis = "";        ///< its value axis, "log Ĵ"
  const char* iterations = "";  ///< its iteration axis, "iteration" or "run"
};

/// A table a run writes beside its main one (tempered SMC: stages.csv, populations.csv).
struct RunTable {
  std::string name;  ///< the file name, "stages.csv"
  std::string csv;   ///< its whole text: RFC 4180 CSV with a header row, ending in '\n'
};

class ExperimentRunner {
 public:
  /// The runner for `model.experiment()`'s algorithm; keeps a reference to `model`, which
  /// must outlive it. Uses experiment.seed unless `seed_override` is given.
  static std::unique_ptr<ExperimentRunner> Make(const ExperimentModel& model,
                                                std::optional<std::uint64_t> seed_override = {});
  virtual ~ExperimentRunner() = default;

  /// Starts (or restarts, repeating the same numbers) the run; PMMH evaluates iteration 0.
  virtual void Initialize() = 0;
  /// One iteration (of one chain: a runner of K chains hands out its records one per Step(),
  /// so K Step()s advance every chain by one iteration). Requires Initialize() and !done().
  virtual const IterationRecord& Step() = 0;
  virtual bool done() const = 0;
  /// Independent chains (or learners) the run has, >= 1: PMMH's "chains", else 1. records()
  /// then interleaves them in iteration-then-chain order, IterationRecord::chain saying which.
  virtual int chains() const { return 1; }

  /// Whether SaveCheckpoint/RestoreCheckpoint work for this algorithm (PMMH: yes).
  virtual bool can_checkpoint() const { return false; }
  /// The run so far as the text of one JSON object: enough for RestoreCheckpoint to continue
  /// exactly where it stopped (the chain, its stored estimate, the generator's and the
  /// proposal's states). Requires Initialize() (or RestoreCheckpoint) and can_checkpoint();
  /// throws std::logic_error otherwise.
  virtual std::string SaveCheckpoint() const;
  /// Instead of Initialize(): continues a run of the same experiment from SaveCheckpoint's
  /// text, so that Step() then gives what it would have given had the run not stopped (for the
  /// same episode results). Throws std::invalid_argument naming what does not fit.
  virtual void RestoreCheckpoint(const std::string& checkpoint);

  /// Iterations completed by Step(), per chain (PMMH's initial state does not count).
  virtual int iterations_done() const = 0;
  virtual int iterations_total() const = 0;
  /// Every record so far, in order (PMMH's first is iteration 0; several chains: iteration
  /// then chain).
  virtual const std::vector<IterationRecord>& records() const = 0;

  /// The meaning of IterationRecord::objective.
  virtual RunObjective objective() const = 0;
  /// objective().name.
  std::string objective_name() const { return objective().name; }
  /// Accepted proposals / iterations for an MCMC run; -1 for an algorithm without acceptance.
  virtual double acceptance() const = 0;
  /// The run's answer so far: MCMC the mean of the last quarter of the samples (the thesis'
  /// point estimate), a gradient method its current theta.
  virtual Eigen::VectorXd PointEstimate() const = 0;
  /// Rollouts simulated per iteration (PMMH the particle count, a gradient method its batch).
  virtual int rollouts_per_iteration() const = 0;
  /// The learning curve a comparison draws, one value of objective() per iteration from
  /// learning_curve_first_iteration() on. By default every record's objective (PMMH log J_hat
  /// at iterations 0..K, a gradient method's average return at 1..K); an algorithm with
  /// several records per iteration says better (tempered SMC: one value per stage).
  virtual std::vector<double> LearningCurve() const;
  /// The iteration of LearningCurve()'s first value: the first record's iteration by default.
  virtual int learning_curve_first_iteration() const;

  /// The policy's parameter names, e.g. "k_phi".
  const std::vector<std::string>& parameter_names() const { return parameter_names_; }

  // What the run writes (run/run_writer.h turns these into its table, named by the
  // algorithm: AlgorithmFacts::table_name).
  /// The columns of theta in the table: theta_1 .. theta_d unless the algorithm says better.
  virtual std::vector<std::string> theta_columns() const;
  /// The names of IterationRecord::values, in order ("log_J_hat", "log_prior", "accepted").
  virtual std::vector<std::string> value_columns() const = 0;
  /// The first of records() that the main table (samples.csv) holds: 0, every record, unless
  /// the run's answer is a part of them. Tempered SMC: the newest stage's population, so that
  /// samples.csv is the weighted posterior sample and the earlier stages go to
  /// populations.csv (extra_tables). run_writer, the CmdStan output and the workbench's
  /// histograms start here.
  virtual std::size_t table_first_record() const { return 0; }
  /// Tables written beside the main one; none unless the algorithm has them. Requires done().
  virtual std::vector<RunTable> extra_tables() const { return {}; }
  /// The algorithm's own summary.json fields, as the text of one JSON object; requires a
  /// finished run (done()). `seconds` is the run's wall time.
  virtual std::string SummaryFields(double seconds) const = 0;
  /// The lines `bps run` prints when the run is done (each ends with '\n'), before the line
  /// naming the files.
  virtual std::string Report(double seconds) const = 0;
  /// A short figure for a progress line ("average return -751.7"); "" when the acceptance
  /// rate says enough (MCMC).
  virtual std::string ProgressDetail() const { return ""; }

 protected:
  std::vector<std::string> parameter_names_;
};

}  // namespace bps
