#include "experiment/adaptive_pd_runner.h"

#include <stdexcept>
#include <utility>

namespace bps {

std::unique_ptr<AdaptivePd> MakeAdaptivePd(const ExperimentModel& model,
                                           std::optional<std::uint64_t> seed_override) {
  const Experiment& experiment = model.experiment();
  if (!experiment.algorithm.is_adaptive_pd()) {
    throw ExperimentError("algorithm.type",
                          "'" + experiment.algorithm.type + "' is not adaptive_pd");
  }
  try {
    return std::make_unique<AdaptivePd>(model.episode(), experiment.algorithm.adaptive_pd,
                                        seed_override.value_or(experiment.seed));
  } catch (const std::invalid_argument& error) {
    // Not expected: ValidateExperiment checks the options and the policy type first.
    throw ExperimentError("algorithm", error.what());
  }
}

AdaptivePdRunner::AdaptivePdRunner(const ExperimentModel& model,
                                   std::optional<std::uint64_t> seed_override)
    : algorithm_(MakeAdaptivePd(model, seed_override)) {
  parameter_names_ = model.policy().parameter_names();
}

void AdaptivePdRunner::Initialize() {
  algorithm_->Initialize();
  records_.clear();
  initialized_ = true;
}

const IterationRecord& AdaptivePdRunner::Step() {
  if (!initialized_) throw std::logic_error("AdaptivePdRunner::Step before Initialize");
  const AdaptivePdIterate& iterate = algorithm_->Step();  // checks !done()
  IterationRecord record;
  record.iteration = iterate.iteration;
  record.theta = iterate.theta;
  record.objective = iterate.mean_abs_error;
  record.accepted = false;
  records_.push_back(std::move(record));
  return records_.back();
}

bool AdaptivePdRunner::done() const { return initialized_ && algorithm_->done(); }

int AdaptivePdRunner::iterations_done() const {
  return initialized_ ? algorithm_->iterations_done() : 0;
}

int AdaptivePdRunner::iterations_total() const { return algorithm_->options().max_iterations; }

Eigen::VectorXd AdaptivePdRunner::PointEstimate() const {
  return initialized_ ? algorithm_->theta() : algorithm_->options().initial_theta;
}

std::unique_ptr<ExperimentRunner> MakeAdaptivePdRunner(const ExperimentModel& model,
                                                       std::optional<std::uint64_t> seed) {
  return std::make_unique<AdaptivePdRunner>(model, seed);
}

}  // namespace bps
