#pragma once
/// A policy-gradient run (REINFORCE, GPOMDP, eNAC) behind ExperimentRunner:
/// MakePolicyGradient's learner, one batch per Step(), its history as IterationRecords
/// (iterations 1..K, each with the theta its batch used).

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"
#include "gradients/policy_gradient.h"

namespace bps {

class GradientRunner final : public ExperimentRunner {
 public:
  /// Builds the learner now, so that a bad experiment throws here. `model` must outlive it.
  GradientRunner(const ExperimentModel& model, std::optional<std::uint64_t> seed_override);

  /// PolicyGradient::Initialize reseeds, so a restart repeats the first run exactly.
  void Initialize() override;
  const IterationRecord& Step() override;
  bool done() const override;

  int iterations_done() const override;
  int iterations_total() const override;
  const std::vector<IterationRecord>& records() const override { return records_; }

  RunObjective objective() const override;
  /// -1: a gradient method has no acceptance.
  double acceptance() const override { return -1.0; }
  /// The current theta (after the last update); the initial theta before Initialize().
  Eigen::VectorXd PointEstimate() const override;
  /// The batch size, algorithm.episodes.
  int rollouts_per_iteration() const override;

  /// learning.csv: iteration, theta_1..theta_d (the theta of the batch), average_return,
  /// step_size.
  std::vector<std::string> value_columns() const override;
  /// The method, step rule, initial and final theta, final and best average return.
  std::string SummaryFields(double seconds) const override;
  std::string Report(double seconds) const override;
  std::string ProgressDetail() const override;

  /// The learner itself (for learning.csv: gradients and step sizes).
  const PolicyGradient& learner() const { return *learner_; }

 private:
  std::unique_ptr<PolicyGradient> learner_;
  bool initialized_ = false;
  std::vector<IterationRecord> records_;
};

}  // namespace bps
