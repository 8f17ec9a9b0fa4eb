#pragma once
/// The PMMH run of an experiment behind ExperimentRunner: MakePmmhSampler's chain, one
/// proposal per Step(), its samples as IterationRecords (iteration 0 the initial state).
/// Plain or adaptive ("adaptive": true, thesis Alg. 8) alike: only the proposal differs, and
/// an adaptive run adds its scale to each record and its adaptation to the summary.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"
#include "experiment/run/pmmh_adaptation.h"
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
  /// "nan_count", "aborted_count", "rng", "proposal"}, and for an adaptive run "scales" (the
  /// samples' scale column); non-finite numbers as "inf", "-inf", "nan" (JSON has none). The
  /// proposal's adaptation state is in "proposal", exactly, so an adaptive run continues bit
  /// for bit.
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

  /// samples.csv: iteration, theta_1..theta_d, log_J_hat, log_prior, accepted (0/1); an
  /// adaptive run adds "scale": the global scale s the row's proposal was drawn with (in the
  /// pre-run, whose proposals use Sigma_q, and at iteration 0 the scale's starting value).
  std::vector<std::string> value_columns() const override;
  /// acceptance, posterior mean, sd and ESS over the last quarter (and over all samples and
  /// the last half, "other_windows"), NaN estimates, particles, kappa; an adaptive run adds
  /// "adaptation": {pre_run, target_acceptance, step_exponent, initial_scale, jitter,
  /// freeze_after, final_scale, final_mean (mu), final_covariance (s Sigma, what the last proposals
  /// were drawn with; Sigma_q if the run ended in the pre-run), acceptance_pre_run,
  /// acceptance_after_pre_run (null for a phase without iterations)}.
  std::string SummaryFields(double seconds) const override;
  /// The brief report and the posterior table; an adaptive run adds one adaptation line.
  std::string Report(double seconds) const override;

  /// The adaptation so far for an adaptive run (the scale and the covariance the next proposal
  /// is drawn with, the running mean, the acceptance before and after the pre-run); nullopt
  /// for plain PMMH. Meaningful from Initialize() (or RestoreCheckpoint) on. Not thread-safe:
  /// call it between Step()s from the thread that steps (a GUI worker copies it out with the
  /// records it publishes). O(iterations) for the acceptance counts.
  std::optional<AdaptationSnapshot> adaptation() const;

  /// The chain itself (for a summary or samples.csv), valid until the next Initialize().
  const MetropolisHastings& sampler() const { return *sampler_; }

 private:
  IterationRecord ToRecord(const ChainSample& sample, double scale) const;
  // The adaptive proposal inside sampler_, or null for plain PMMH.
  const AdaptiveMetropolis* adaptive_proposal() const;

  const ExperimentModel& model_;
  std::optional<std::uint64_t> seed_override_;
  std::unique_ptr<MetropolisHastings> sampler_;
  bool sampler_is_fresh_ = true;  // built and not yet initialised: Initialize can reuse it
  bool initialized_ = false;
  std::vector<IterationRecord> records_;
};

}  // namespace bps
