#include "compare/comparison.h"

#include <stdexcept>
#include <utility>

namespace bps {

std::vector<double> ReturnCurve(const CompareRun& run, double kappa) {
  std::vector<double> curve;
  if (run.curve_quantity == "average_return") return run.curve;
  if (run.curve_quantity != "log_J_hat") return curve;
  curve.reserve(run.curve.size());
  for (double log_j : run.curve) curve.push_back(log_j / kappa);
  return curve;
}

Comparison::Comparison(ComparePlan plan) : plan_(std::move(plan)) {
  if (!plan_.entries.empty()) {
    const ExperimentModel model(plan_.entries.front().experiment);
    initial_state_ = TestRunInitialState(model);
    state_names_ = model.plant().state_names();
  }
}

Comparison::~Comparison() = default;

bool Comparison::done() const {
  return next_entry_ >= static_cast<int>(plan_.entries.size()) && between_runs();
}

const Experiment& Comparison::current_experiment() const {
  if (current_entry_ < 0) throw std::logic_error("Comparison: no run started yet");
  return current_experiment_;
}

std::vector<CompareRun> Comparison::RunsOf(int entry) const {
  std::vector<CompareRun> runs;
  for (const CompareRun& run : finished_) {
    if (run.entry == entry) runs.push_back(run);
  }
  return runs;
}

void Comparison::StartRun() {
  current_entry_ = next_entry_;
  current_run_ = next_run_;
  if (++next_run_ > plan_.runs) {
    next_run_ = 1;
    ++next_entry_;
  }
  current_experiment_ = RunExperimentOf(plan_.entries[current_entry_], current_run_);
  runner_.reset();  // before the model it refers to
  model_ = std::make_unique<ExperimentModel>(current_experiment_);
  runner_ = ExperimentRunner::Make(*model_);
  run_start_ = std::chrono::steady_clock::now();
  runner_->Initialize();
}

void Comparison::FinishRun() {
  const CompareEntry& entry = plan_.entries[current_entry_];
  CompareRun run;
  run.entry = current_entry_;
  run.run = current_run_;
  run.seed = current_experiment_.seed;
  run.algorithm = current_experiment_.algorithm.type();
  run.iterations_done = runner_->iterations_done();
  run.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start_).count();
  run.curve_quantity = runner_->objective_name();
  run.curve = runner_->LearningCurve();
  run.curve_first_iteration = runner_->learning_curve_first_iteration();
  run.rollouts_per_iteration = runner_->rollouts_per_iteration();
  run.point_estimate = runner_->PointEstimate();
  const bool same_plant =
      static_cast<int>(initial_state_.size()) == model_->plant().state_dim();
  run.score = same_plant ? ScoreTestRun(*model_, run.point_estimate, initial_state_)
                         : ScoreTestRun(*model_, run.point_estimate);
  if (!model_->plant().task().success_bounds.empty()) {
    run.balance = MeasureBalanceRate(*model_, run.point_estimate);
  }
  iterations_before_ += run.iterations_done;
  rollouts_before_ += DescribeAlgorithm(current_experiment_).initial_rollouts +
                      static_cast<long long>(run.iterations_done) * run.rollouts_per_iteration;
  unplanned_iterations_ += entry.iterations - run.iterations_done;
  unplanned_rollouts_ += static_cast<long long>(entry.iterations - run.iterations_done) *
                         entry.rollouts_per_iteration;
  finished_.push_back(std::move(run));
}

bool Comparison::Step() {
  if (done()) throw std::logic_error("Comparison::Step after done()");
  if (between_runs()) StartRun();
  runner_->Step();
  if (!runner_->done()) return false;
  FinishRun();
  return true;
}

long long Comparison::iterations_done() const {
  const bool in_progress = runner_ != nullptr && !runner_->done();
  return iterations_before_ + (in_progress ? runner_->iterations_done() : 0);
}

long long Comparison::iterations_planned() const {
  return plan_.iterations_planned() - unplanned_iterations_;
}

long long Comparison::rollouts_done() const {
  if (runner_ == nullptr || runner_->done()) return rollouts_before_;
  return rollouts_before_ + DescribeAlgorithm(current_experiment_).initial_rollouts +
         static_cast<long long>(runner_->iterations_done()) * runner_->rollouts_per_iteration();
}

long long Comparison::rollouts_planned() const {
  return plan_.rollouts_planned() - unplanned_rollouts_;
}

}  // namespace bps
