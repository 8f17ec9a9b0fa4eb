#include "experiment/gradient_runner.h"

#include <stdexcept>

#include "experiment/gradient_run.h"

namespace bps {

GradientRunner::GradientRunner(const ExperimentModel& model,
                               std::optional<std::uint64_t> seed_override)
    : learner_(MakePolicyGradient(model, seed_override)) {
  parameter_names_ = model.policy().parameter_names();
}

void GradientRunner::Initialize() {
  learner_->Initialize();
  records_.clear();
  records_.reserve(static_cast<std::size_t>(iterations_total()));
  initialized_ = true;
}

const IterationRecord& GradientRunner::Step() {
  if (!initialized_) throw std::logic_error("GradientRunner::Step before Initialize");
  const GradientIterate& iterate = learner_->Step();  // the learner checks !done()
  IterationRecord record;
  record.iteration = iterate.iteration;
  record.theta = iterate.theta;
  record.objective = iterate.average_return;
  record.accepted = false;
  records_.push_back(std::move(record));
  return records_.back();
}

bool GradientRunner::done() const { return initialized_ && learner_->done(); }

int GradientRunner::iterations_done() const {
  return initialized_ ? learner_->iterations_done() : 0;
}

int GradientRunner::iterations_total() const { return learner_->options().iterations; }

Eigen::VectorXd GradientRunner::PointEstimate() const {
  return initialized_ ? learner_->theta() : learner_->options().initial_theta;
}

int GradientRunner::rollouts_per_iteration() const { return learner_->options().episodes; }

}  // namespace bps
