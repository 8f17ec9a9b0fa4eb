#include "experiment/run/smc_runner.h"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "experiment/run/report_text.h"
#include "experiment/types/algorithms/smc_tempered_type.h"
#include "filters/particle_filter.h"

// lupdate extracts QT_TRANSLATE_NOOP(context, text) by name; the core has no Qt, so here the
// macro is the identity.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

const SmcTemperedSpec& SpecOf(const ExperimentModel& model) {
  const Experiment& experiment = model.experiment();
  if (!experiment.algorithm.Holds<SmcTemperedSpec>()) {
    throw ExperimentError("algorithm.type",
                          "'" + experiment.algorithm.type() + "' is not smc_tempered");
  }
  return experiment.algorithm.As<SmcTemperedSpec>();
}

// The sampler over the model's particle filter: the plain pseudo-marginal estimate, or for
// rho > 0 the estimate at given normals (a device cannot take them: refused as PMMH does).
std::unique_ptr<TemperedSmc> MakeSampler(const ExperimentModel& model, std::uint64_t seed) {
  const SmcTemperedSpec& spec = SpecOf(model);
  auto filter = std::make_shared<ParticleFilter>(model.episode_source(), model.experiment().kappa,
                                                 spec.filter);
  try {
    if (spec.smc.rho > 0.0) {
      const int dimension = filter->noise_dimension();
      if (dimension < 0) {
        throw ExperimentError("algorithm.rho",
                              "correlated moves (rho > 0) need a simulated plant; this run's "
                              "estimates come from a device, whose random numbers cannot be "
                              "given");
      }
      NoiseLogTarget target = [filter](const Eigen::VectorXd& theta, const double* normals) {
        return filter->EstimateLogJ(theta.data(), normals);
      };
      return std::make_unique<TemperedSmc>(spec.smc, std::move(target), dimension, seed);
    }
    return std::make_unique<TemperedSmc>(spec.smc, MakePmmhLogTarget(std::move(filter)), seed);
  } catch (const std::invalid_argument& error) {
    // The options were validated with the file; what is left is the sampler's own refusal.
    throw ExperimentError("algorithm", error.what());
  }
}

}  // namespace

std::vector<SmcMovedParticle> MoveParticlesInTurn(const TemperedSmc& smc,
                                                  const SmcStagePlan& plan) {
  std::vector<SmcMovedParticle> moved;
  const int m = smc.options().particles;
  moved.reserve(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) moved.push_back(smc.MoveParticle(plan, i));
  return moved;
}

SmcRunner::SmcRunner(const ExperimentModel& model, std::optional<std::uint64_t> seed_override)
    : model_(model), seed_override_(seed_override), mover_(MoveParticlesInTurn) {
  parameter_names_ = model.policy().parameter_names();
  smc_ = MakeSampler(model, seed_override.value_or(model.experiment().seed));
}

void SmcRunner::set_particle_mover(ParticleMover mover) {
  if (!mover) throw std::invalid_argument("SmcRunner::set_particle_mover: an empty mover");
  mover_ = std::move(mover);
}

void SmcRunner::Initialize() {
  // A fresh sampler each time, so that a restarted run repeats the same numbers.
  if (!records_.empty()) {
    smc_ = MakeSampler(model_, seed_override_.value_or(model_.experiment().seed));
  }
  smc_->Initialize();
  records_.clear();
  queued_.clear();
  queue_next_ = 0;
  handed_out_stage_first_ = 0;
  const int m = smc_->options().particles;
  records_.reserve(static_cast<std::size_t>(m) * 8);  // grows with the stages, unknown ahead
  for (int i = 0; i < m; ++i) records_.push_back(MakeRecord(0, i, false));
  initialized_ = true;
}

IterationRecord SmcRunner::MakeRecord(int stage, int particle, bool accepted) const {
  const SmcPopulation& population = smc_->populations()[static_cast<std::size_t>(stage)];
  const SmcStageRecord& figures = smc_->stages()[static_cast<std::size_t>(stage)];
  const int m = smc_->options().particles;
  IterationRecord record;
  record.iteration = stage * m + particle;
  record.chain = 0;
  record.theta = population.theta.row(particle).transpose();
  record.objective = population.log_j_hat[particle];
  record.accepted = accepted;
  record.values = {static_cast<double>(stage),
                   static_cast<double>(particle),
                   population.weights[particle],
                   population.log_j_hat[particle],
                   smc_->LogPrior(record.theta),
                   figures.beta,
                   figures.ess_fraction,
                   figures.acceptance_rate,
                   figures.log_evidence};
  return record;
}

int SmcRunner::StagesComputed() const { return static_cast<int>(smc_->stages().size()) - 1; }

const IterationRecord& SmcRunner::Step() {
  if (!initialized_) throw std::logic_error("SmcRunner::Step before Initialize");
  if (queue_next_ == queued_.size()) {
    if (done()) throw std::logic_error("SmcRunner::Step after done()");
    const SmcStagePlan plan = smc_->PlanStage();
    std::vector<SmcMovedParticle> moved = mover_(*smc_, plan);
    std::vector<bool> accepted(moved.size());
    for (std::size_t i = 0; i < moved.size(); ++i) accepted[i] = moved[i].accepted > 0;
    smc_->FinishStage(plan, std::move(moved));  // checks the mover's count and dimensions
    const int stage = StagesComputed();
    queued_.clear();
    for (std::size_t i = 0; i < accepted.size(); ++i) {
      queued_.push_back(MakeRecord(stage, static_cast<int>(i), accepted[i]));
    }
    queue_next_ = 0;
  }
  records_.push_back(std::move(queued_[queue_next_++]));
  if (queue_next_ == queued_.size()) handed_out_stage_first_ = records_.size() - queued_.size();
  return records_.back();
}

bool SmcRunner::done() const {
  if (!initialized_ || queue_next_ != queued_.size()) return false;
  return smc_->done() || StagesComputed() >= iterations_total();
}

bool SmcRunner::stopped_at_stage_limit() const { return done() && !smc_->done(); }

int SmcRunner::iterations_done() const {
  if (!initialized_) return 0;
  return static_cast<int>(records_.size() / static_cast<std::size_t>(smc_->options().particles)) -
         1;
}

int SmcRunner::iterations_total() const {
  return model_.experiment().algorithm.As<SmcTemperedSpec>().max_stages;
}

RunObjective SmcRunner::objective() const {
  return {"log_J_hat", "", true,
          QT_TRANSLATE_NOOP("RunObjective", "log Ĵ of the population's particles"),
          QT_TRANSLATE_NOOP("RunObjective", "log Ĵ"),
          QT_TRANSLATE_NOOP("RunObjective", "stage × population + particle")};
}

double SmcRunner::acceptance() const {
  const int stages = iterations_done();
  long long moves = 0;
  long long accepted = 0;
  for (int s = 1; s <= stages; ++s) {
    moves += smc_->stages()[static_cast<std::size_t>(s)].moves;
    accepted += smc_->stages()[static_cast<std::size_t>(s)].accepted;
  }
  return moves > 0 ? static_cast<double>(accepted) / static_cast<double>(moves) : 0.0;
}

Eigen::VectorXd SmcRunner::PointEstimate() const {
  if (!initialized_) return smc_->options().prior_mean;
  return smc_->populations()[static_cast<std::size_t>(iterations_done())].WeightedMean();
}

int SmcRunner::rollouts_per_iteration() const {
  const SmcTemperedSpec& spec = model_.experiment().algorithm.As<SmcTemperedSpec>();
  return spec.smc.particles * spec.smc.moves_per_stage * spec.filter.particles;
}

std::vector<double> SmcRunner::LearningCurve() const {
  std::vector<double> curve;
  if (!initialized_) return curve;
  const std::size_t m = static_cast<std::size_t>(smc_->options().particles);
  std::vector<double> stage_values(m);
  for (std::size_t first = 0; first + m <= records_.size(); first += m) {
    for (std::size_t i = 0; i < m; ++i) stage_values[i] = records_[first + i].objective;
    // The lower median for an even M: a value some particle has.
    std::nth_element(stage_values.begin(), stage_values.begin() + (m - 1) / 2,
                     stage_values.end());
    curve.push_back(stage_values[(m - 1) / 2]);
  }
  return curve;
}

std::vector<std::string> SmcRunner::value_columns() const {
  return {"stage", "particle", "weight", "log_J_hat", "log_prior",
          "beta", "ess", "acceptance", "log_evidence"};
}

std::size_t SmcRunner::table_first_record() const { return handed_out_stage_first_; }

std::string SmcRunner::ProgressDetail() const {
  if (!initialized_) return "";
  const int stage = iterations_done();
  return internal::Format("stage %d, beta %.4g", stage,
                          smc_->stages()[static_cast<std::size_t>(stage)].beta);
}

}  // namespace bps
