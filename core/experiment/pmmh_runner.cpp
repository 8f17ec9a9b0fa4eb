#include "experiment/pmmh_runner.h"

#include <algorithm>
#include <stdexcept>

#include "experiment/pmmh_run.h"

namespace bps {

PmmhRunner::PmmhRunner(const ExperimentModel& model, std::optional<std::uint64_t> seed_override)
    : model_(model),
      seed_override_(seed_override),
      sampler_(MakePmmhSampler(model, seed_override)) {
  parameter_names_ = model.policy().parameter_names();
}

IterationRecord PmmhRunner::ToRecord(const ChainSample& sample) {
  IterationRecord record;
  record.iteration = sample.iteration;
  record.theta = sample.theta;
  record.objective = sample.log_j_hat;
  record.accepted = sample.accepted;
  return record;
}

void PmmhRunner::Initialize() {
  if (!sampler_is_fresh_) sampler_ = MakePmmhSampler(model_, seed_override_);
  sampler_is_fresh_ = false;
  sampler_->Initialize();
  records_.clear();
  records_.reserve(static_cast<std::size_t>(iterations_total()) + 1);
  records_.push_back(ToRecord(sampler_->samples().front()));
  initialized_ = true;
}

const IterationRecord& PmmhRunner::Step() {
  if (!initialized_) throw std::logic_error("PmmhRunner::Step before Initialize");
  records_.push_back(ToRecord(sampler_->Step()));  // the sampler checks !done()
  return records_.back();
}

bool PmmhRunner::done() const { return initialized_ && sampler_->done(); }

int PmmhRunner::iterations_done() const { return initialized_ ? sampler_->iterations_done() : 0; }

int PmmhRunner::iterations_total() const { return sampler_->options().iterations; }

double PmmhRunner::acceptance() const {
  const int done = iterations_done();
  return done > 0 ? static_cast<double>(sampler_->accepted_count()) / done : 0.0;
}

Eigen::VectorXd PmmhRunner::PointEstimate() const {
  if (records_.empty()) return sampler_->options().initial_theta;
  // Same window as MetropolisHastings::Summarize: the last max(1, K / 4) of rows 1..K, or the
  // initial state alone while K = 0.
  const int rows = static_cast<int>(records_.size());
  const int first = rows - std::max(1, (rows - 1) / 4);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(records_.front().theta.size());
  for (int i = first; i < rows; ++i) sum += records_[i].theta;
  return sum / static_cast<double>(rows - first);
}

int PmmhRunner::rollouts_per_iteration() const {
  return model_.experiment().algorithm.filter.particles;
}

}  // namespace bps
