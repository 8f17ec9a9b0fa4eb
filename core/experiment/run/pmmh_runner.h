#pragma once
/// The PMMH run of an experiment behind ExperimentRunner: MakePmmhSampler's chain, one
/// proposal per Step(), its samples as IterationRecords (iteration 0 the initial state).

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"
#include "samplers/metropolis_hastings.h"

namespace bps {

class PmmhRunner final : public ExperimentRunner {
 public:
  /// Builds the sampler now, so that a bad experiment throws here (ExperimentError) rather than
  /// in Initialize(). `model` must outlive the runner.
  PmmhRunner(const ExperimentModel& model, std::optional<std::uint64_t> seed_override);

  /// MetropolisHastings does not reseed its generator, so a restart builds a fresh sampler
  /// from the same seed: the restarted chain repeats the first one exactly.
  void Initialize() override;
  const IterationRecord& Step() override;
  bool done() const override;

  bool can_checkpoint() const override { return true; }
  /// {"samples": [{iteration, theta, log_j_hat, log_prior, accepted, aborted}...], "accepted",
  /// "nan_count", "aborted_count", "rng", "proposal"}; non-finite numbers as "inf", "-inf",
  /// "nan" (JSON has none).
  std::string SaveCheckpoint() const override;
  void RestoreCheckpoint(const std::string& checkpoint) override;

  int iterations_done() const override;
  int iterations_total() const override;
  const std::vector<IterationRecord>& records() const override { return records_; }

  RunObjective objective() const override;
  /// Accepted proposals / iterations; 0 before the first Step().
  double acceptance() const override;
  /// The mean of the last quarter of the chain after its initial state, the window of
  /// MetropolisHastings::Summarize (the thesis' point estimate); the initial theta before
  /// Initialize().
  Eigen::VectorXd PointEstimate() const override;
  int rollouts_per_iteration() const override;

  /// samples.csv: iteration, theta_1..theta_d, log_J_hat, log_prior, accepted (0/1).
  std::vector<std::string> value_columns() const override;
  /// acceptance, posterior mean, sd and ESS over the last quarter (and over all samples and
  /// the last half, "other_windows"), NaN estimates, particles, kappa.
  std::string SummaryFields(double seconds) const override;
  /// The brief report and the posterior table.
  std::string Report(double seconds) const override;

  /// The chain itself (for a summary or samples.csv), valid until the next Initialize().
  const MetropolisHastings& sampler() const { return *sampler_; }

 private:
  static IterationRecord ToRecord(const ChainSample& sample);

  const ExperimentModel& model_;
  std::optional<std::uint64_t> seed_override_;
  std::unique_ptr<MetropolisHastings> sampler_;
  bool sampler_is_fresh_ = true;  // built and not yet initialised: Initialize can reuse it
  bool initialized_ = false;
  std::vector<IterationRecord> records_;
};

}  // namespace bps
