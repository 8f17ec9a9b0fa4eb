#pragma once
/// The tempered SMC run of an experiment ("smc_tempered", types/algorithms/smc_tempered_type.h)
/// behind ExperimentRunner. An iteration is a stage: iterations_done() counts the stages after
/// the initial population whose records have all been handed out, iterations_total() is the
/// file's "stages" (a bound: an adaptive run usually ends earlier, at final_beta).
///
/// Records: every stage's population, M records per stage, in stage-then-particle order, one
/// per Step() (as PmmhRunner hands out several chains' records): the first Step() of a stage
/// computes the whole stage (TemperedSmc::PlanStage, the particle mover, FinishStage) and
/// every Step() then returns the next particle's record. Initialize() computes stage 0 (the
/// prior draw and its estimates) and puts its M records in records() at once. A record:
///   iteration  the running index of the record, stage * M + particle (the workbench reads
///              iteration = first + row)
///   chain      0 (chains() is 1)
///   theta      the particle after the stage's moves
///   objective  its stored log J_hat
///   accepted   at least one of its moves this stage was accepted (false at stage 0)
///   values     value_columns(): stage, particle, weight (its normalised weight: 1/M, as the
///              sampler resamples at every stage), log_J_hat, log_prior, beta (the stage's),
///              ess (the stage's conditional ESS fraction), acceptance (the stage's rate),
///              log_evidence (log Z_hat so far) - the per-stage columns repeat on each of the
///              stage's records so that a view needs nothing but the records (the workbench's
///              stage view; a stage's records are all handed out together in effect, the
///              figures being known when the stage is computed)
/// table_first_record() is the newest fully handed-out stage's first record, so samples.csv
/// is the final weighted sample (M rows, weight column); extra_tables() gives stages.csv (one
/// row per stage: stage, beta, ess, capped, moves, accepted, acceptance, log_evidence,
/// estimates, rollouts, aborted, nan) and populations.csv (every record, samples.csv's
/// columns).
///
/// PointEstimate(): the weighted mean of the newest handed-out stage's population (the
/// posterior mean at final_beta); acceptance(): the moves accepted / decided over all stages so
/// far (-1 never: an SMC run has acceptance). The summary adds stages, final_beta_reached,
/// log_evidence, the population's weighted mean and sd, the ESS of the final weights, rollouts
/// and the stage table; Report() the brief line per stage and the posterior table.
///
/// Where the moves run: by default on the caller's thread, particle by particle, in index
/// order. set_particle_mover() replaces that (an MPI run spreads the particles over ranks:
/// app/bps/mpi_particle_mover.h, outside the core): the mover returns MoveParticle(plan, i)
/// for every i in index order, computed anywhere; the output is the same bits whichever mover
/// is used.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/run/experiment_runner.h"
#include "samplers/tempered_smc.h"

namespace bps {

/// Computes MoveParticle(plan, i) of `smc` for i = 0 .. M - 1 and returns them in index order.
using ParticleMover = std::function<std::vector<SmcMovedParticle>(const TemperedSmc& smc,
                                                                   const SmcStagePlan& plan)>;

/// The default mover: every particle in turn on this thread.
std::vector<SmcMovedParticle> MoveParticlesInTurn(const TemperedSmc& smc, const SmcStagePlan& plan);

class SmcRunner final : public ExperimentRunner {
 public:
  /// Builds the sampler now, so that a bad experiment throws here (ExperimentError). `model`
  /// must outlive the runner.
  SmcRunner(const ExperimentModel& model, std::optional<std::uint64_t> seed_override);

  /// Takes effect from the next stage computed (set it before Initialize for a whole run).
  void set_particle_mover(ParticleMover mover);

  void Initialize() override;
  const IterationRecord& Step() override;
  bool done() const override;

  int iterations_done() const override;
  int iterations_total() const override;
  const std::vector<IterationRecord>& records() const override { return records_; }

  RunObjective objective() const override;
  double acceptance() const override;
  Eigen::VectorXd PointEstimate() const override;
  /// M K N: one stage's rollouts.
  int rollouts_per_iteration() const override;
  /// One value per stage handed out, stage 0 first: the median of the population's log J_hat
  /// (a typical particle: robust to the -inf of failing policies and to the few lucky
  /// estimates that dominate a mean of J_hat).
  std::vector<double> LearningCurve() const override;
  int learning_curve_first_iteration() const override { return 0; }

  std::vector<std::string> value_columns() const override;
  std::size_t table_first_record() const override;
  std::vector<RunTable> extra_tables() const override;
  std::string SummaryFields(double seconds) const override;
  std::string Report(double seconds) const override;
  /// "stage 3, beta 0.0412".
  std::string ProgressDetail() const override;

  /// The sampler itself (its stage records and populations); valid until the next
  /// Initialize(). Its stages run ahead of records() by at most one stage.
  const TemperedSmc& sampler() const { return *smc_; }
  /// The run stopped at "stages" before reaching final_beta.
  bool stopped_at_stage_limit() const;

 private:
  // Record `particle` of stage `stage` (computed by the sampler); `accepted` as the header says.
  IterationRecord MakeRecord(int stage, int particle, bool accepted) const;
  // Stages the sampler has computed after the initial one (records_ may lag by one).
  int StagesComputed() const;

  const ExperimentModel& model_;
  std::optional<std::uint64_t> seed_override_;
  ParticleMover mover_;
  std::unique_ptr<TemperedSmc> smc_;
  std::vector<IterationRecord> records_;
  std::size_t handed_out_stage_first_ = 0;  // first record of the newest fully handed-out stage
  // Records computed, not yet handed out (the current stage's).
  std::vector<IterationRecord> queued_;
  std::size_t queue_next_ = 0;
  bool initialized_ = false;
};

}  // namespace bps
