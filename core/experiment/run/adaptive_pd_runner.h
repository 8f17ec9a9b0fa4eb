#pragma once
/// An adaptive-PD run (thesis Alg. 9, "algorithm": {"type": "adaptive_pd", ...}) behind
/// ExperimentRunner: one run of the episode per Step(), the gains adapting at every time step
/// and carried to the next run (algorithms/adaptive_pd.h). Records iterations 1..K with the
/// gains at each run's end and, as the objective, the run's mean tracking error in mm.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "algorithms/adaptive_pd.h"
#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"

namespace bps {

/// The adaptive-PD algorithm an experiment asks for. Keeps a reference to `model`'s plant,
/// policy and reward (`model` must outlive it). Uses experiment.seed unless `seed_override` is
/// given. Throws ExperimentError ("algorithm.type", ...) unless the algorithm is adaptive_pd.
std::unique_ptr<AdaptivePd> MakeAdaptivePd(const ExperimentModel& model,
                                           std::optional<std::uint64_t> seed_override = {});

class AdaptivePdRunner final : public ExperimentRunner {
 public:
  /// Builds the algorithm now, so that a bad experiment throws here.
  AdaptivePdRunner(const ExperimentModel& model, std::optional<std::uint64_t> seed_override);

  /// AdaptivePd::Initialize reseeds, so a restart repeats the first run exactly.
  void Initialize() override;
  const IterationRecord& Step() override;
  /// True once a stopping rule fired (AdaptivePd::stop_reason): settled cost or error, the
  /// iteration limit, or a failed run.
  bool done() const override;

  int iterations_done() const override;
  /// algorithm.iterations, the limit; a stopping rule may end the run earlier.
  int iterations_total() const override;
  const std::vector<IterationRecord>& records() const override { return records_; }

  /// "mean_abs_error_mm": the run's mean |e| in mm (lower is better).
  RunObjective objective() const override;
  /// -1: adaptive PD has no acceptance.
  double acceptance() const override { return -1.0; }
  /// The current gains (the end of the last completed run); the initial gains before
  /// Initialize().
  Eigen::VectorXd PointEstimate() const override;
  /// One episode per run.
  int rollouts_per_iteration() const override { return 1; }

  /// learning.csv: iteration, the gains by name (kp_x, kp_y, kd_x, kd_y), cost_mm2s,
  /// mean_abs_error_mm, discounted_return, failed_at.
  std::vector<std::string> theta_columns() const override { return parameter_names_; }
  std::vector<std::string> value_columns() const override;
  /// The stop reason, the options, initial and final gains and the last run's figures.
  std::string SummaryFields(double seconds) const override;
  std::string Report(double seconds) const override;
  std::string ProgressDetail() const override;

  const AdaptivePd& algorithm() const { return *algorithm_; }

 private:
  std::unique_ptr<AdaptivePd> algorithm_;
  bool initialized_ = false;
  std::vector<IterationRecord> records_;
};



}  // namespace bps
