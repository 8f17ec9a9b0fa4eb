#pragma once
/// The PMMH run of an experiment behind ExperimentRunner: MakePmmhSampler's chain, one
/// proposal per Step(), its samples as IterationRecords (iteration 0 the initial state).
/// Plain or adaptive ("adaptive": true, thesis Alg. 8) alike: only the proposal differs, and
/// an adaptive run adds its scale to each record and its adaptation to the summary.
///
/// Several chains ("chains": K, issue 12): K independent samplers (pmmh_run.h: their seeds and
/// starts), stepped in parallel on a ChainPool of min(K, threads) threads. The records are in
/// iteration-then-chain order (iteration 0 of chains 0..K-1, then iteration 1 of each, ...),
/// one per Step(), as the ExperimentRunner interface has them: the runner computes a block of
/// kBlock iterations of every chain in parallel when the previous block's records are all
/// handed out, and each Step() then hands out the next record. So K Step()s advance every
/// chain by one iteration; a block is short (tens of milliseconds on the cart-pole) so a GUI
/// between Step()s stays live, and long enough that the threads' hand-over costs nothing
/// measurable. Each chain owns its generator, so the records do not depend on the thread
/// count nor on the block size. One chain is stepped on the caller's thread, one iteration per
/// Step() (a device's episode runs when asked), exactly as before several chains existed.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/run/chain_pool.h"
#include "experiment/run/experiment_runner.h"
#include "experiment/run/pmmh_adaptation.h"
#include "samplers/metropolis_hastings.h"

namespace bps {

struct PmmhDiagnostics;

class PmmhRunner final : public ExperimentRunner {
 public:
  /// Iterations of every chain computed per block when K > 1 (see the file comment).
  static constexpr int kBlock = 16;

  /// Builds the samplers now, so that a bad experiment throws here (ExperimentError) rather
  /// than in Initialize(). `model` must outlive the runner.
  PmmhRunner(const ExperimentModel& model, std::optional<std::uint64_t> seed_override);

  /// Threads to step K > 1 chains on, >= 1, or 0 (the default): min(K, the hardware's
  /// concurrency). Takes effect at the next Initialize(); the records are the same for any.
  /// An episode source other than the simulator (a device: one thread at a time) always has
  /// its chains stepped in turn on the caller's thread; a tuning session, which checkpoints,
  /// needs one chain.
  void set_threads(int threads);
  /// The threads the chains are stepped on (1 for one chain).
  int threads() const;

  /// MetropolisHastings does not reseed its generator, so a restart builds fresh samplers
  /// from the same seed: the restarted chains repeat the first ones exactly. Evaluates every
  /// chain's initial state (iteration 0); records() then holds K records.
  void Initialize() override;
  /// The next record (iteration-then-chain order), computing the next block when needed.
  const IterationRecord& Step() override;
  bool done() const override;
  int chains() const override { return static_cast<int>(samplers_.size()); }

  /// One chain only: a checkpoint holds one chain's state (SaveCheckpoint throws
  /// std::logic_error, RestoreCheckpoint std::invalid_argument for K > 1).
  bool can_checkpoint() const override { return chains() == 1; }
  /// {"samples": [{iteration, theta, log_j_hat, log_prior, accepted, aborted}...], "accepted",
  /// "nan_count", "aborted_count", "rng", "proposal"}, and for an adaptive run "scales" (the
  /// samples' scale column); non-finite numbers as "inf", "-inf", "nan" (JSON has none). The
  /// proposal's adaptation state is in "proposal", exactly, so an adaptive run continues bit
  /// for bit.
  std::string SaveCheckpoint() const override;
  void RestoreCheckpoint(const std::string& checkpoint) override;

  /// Per chain: iterations whose records every chain has handed out (K chains of n iterations
  /// are n iterations of progress).
  int iterations_done() const override;
  /// Per chain: "iterations".
  int iterations_total() const override;
  const std::vector<IterationRecord>& records() const override { return records_; }

  RunObjective objective() const override;
  /// Accepted proposals / iterations of the records handed out, all chains pooled; 0 before
  /// the first Step().
  double acceptance() const override;
  /// The mean of the last quarter of each chain after its initial state, the window of
  /// MetropolisHastings::Summarize (the thesis' point estimate), pooled: the mean over all
  /// chains' windows (equal windows, so the mean of the chains' means); chain 0's initial
  /// theta before Initialize().
  Eigen::VectorXd PointEstimate() const override;
  int rollouts_per_iteration() const override;

  /// samples.csv: iteration, theta_1..theta_d, log_J_hat, log_prior, accepted (0/1) (and
  /// run_writer's "chain"); an
  /// adaptive run adds "scale": the global scale s the row's proposal was drawn with (in the
  /// pre-run, whose proposals use Sigma_q, and at iteration 0 the scale's starting value).
  std::vector<std::string> value_columns() const override;
  /// acceptance, posterior mean, sd and ESS over the last quarter (and over all samples and
  /// the last half, "other_windows"), NaN estimates, particles, kappa; an adaptive run adds
  /// "adaptation": {pre_run, target_acceptance, step_exponent, initial_scale, jitter,
  /// freeze_after, final_scale, final_mean (mu), final_covariance (s Sigma, what the last proposals
  /// were drawn with; Sigma_q if the run ended in the pre-run), acceptance_pre_run,
  /// acceptance_after_pre_run (null for a phase without iterations)}.
  /// Always "chains": K, "pooled_point_estimate" (PointEstimate()) and "per_chain": [{chain,
  /// initial_theta, acceptance_rate, accepted, nan_count, aborted, posterior_mean,
  /// posterior_sd, ess, acceptance_over_time}] (each chain's last quarter; acceptance_over_time
  /// the whole chain's, acceptance_history.h), "diagnostics" (pmmh_diagnostics.h; its
  /// "warnings" include a stuck chain's) and "estimator_noise" (estimator_noise.h: the
  /// variance of log J_hat at PointEstimate(), "not measured" on a device). The diagnostics
  /// and the noise are computed once per finished run, by whichever of SummaryFields() and
  /// Report() comes first. For K = 1 the other keys are the chain's, as before; for K > 1
  /// they pool the chains: iterations and burn_in per chain,
  /// acceptance_rate all accepted / all decided, accepted, nan_count, aborted summed,
  /// posterior_mean and posterior_sd over all chains' windows together, ess the sum of the
  /// chains' ESS (other_windows likewise), "adaptation" chain 0's.
  std::string SummaryFields(double seconds) const override;
  /// The brief report and the posterior table; an adaptive run adds one adaptation line; K > 1
  /// says K chains, gives each chain's acceptance, and pools the table as SummaryFields. Then
  /// the diagnostics (PmmhDiagnosticsReport): convergence, acceptance over time per chain,
  /// stuck-chain warnings, the estimator's noise.
  std::string Report(double seconds) const override;

  /// The adaptation so far for an adaptive run (the scale and the covariance the next proposal
  /// is drawn with, the running mean, the acceptance before and after the pre-run); nullopt
  /// for plain PMMH; chain 0's for K > 1. Meaningful from Initialize() (or RestoreCheckpoint)
  /// on. Not thread-safe: call it between Step()s from the thread that steps (a GUI worker
  /// copies it out with the records it publishes). O(iterations) for the acceptance counts.
  std::optional<AdaptationSnapshot> adaptation() const;

  /// Chain `chain` itself (for a summary or samples.csv), valid until the next Initialize();
  /// its samples run ahead of records() by up to a block.
  const MetropolisHastings& sampler(int chain = 0) const { return *samplers_.at(chain); }

 private:
  // DiagnosePmmhRun of the chains as they are, computed at the first call and kept until they
  // change (Initialize, Step, RestoreCheckpoint reset it); `burn_in` is the summary's, the
  // same for both callers. Not thread-safe, like the rest.
  const PmmhDiagnostics& Diagnostics(int burn_in) const;
  IterationRecord ToRecord(const ChainSample& sample, double scale) const;
  // The adaptive proposal inside chain `chain`'s sampler, or null for plain PMMH.
  const AdaptiveMetropolis* adaptive_proposal(int chain = 0) const;
  // Fresh samplers from the seed (unless the ones built are still unused).
  void Rebuild();
  // Steps every chain `iterations` times (on the pool for K > 1) and queues the records.
  void ComputeBlock(int iterations);
  // Runs task(k) for every chain k, in parallel for K > 1.
  void ForEachChain(const std::function<void(int)>& task);

  const ExperimentModel& model_;
  std::optional<std::uint64_t> seed_override_;
  std::vector<std::unique_ptr<MetropolisHastings>> samplers_;
  bool sampler_is_fresh_ = true;  // built and not yet initialised: Initialize can reuse them
  bool initialized_ = false;
  int threads_ = 0;  // set_threads(); 0 for the default
  std::unique_ptr<ChainPool> pool_;  // K > 1 and threads() > 1 only
  std::vector<IterationRecord> records_;
  // Computed, not yet handed out: per chain, in iteration order; queue_next_ indexes the
  // next record in iteration-then-chain order over them.
  std::vector<std::vector<IterationRecord>> queued_;
  std::size_t queue_next_ = 0;
  std::size_t queue_size_ = 0;
  mutable std::shared_ptr<const PmmhDiagnostics> diagnostics_;  // Diagnostics()' cache
};

}  // namespace bps
