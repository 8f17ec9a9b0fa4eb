#include "experiment/run/gradient_runner.h"

#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "experiment/run/gradient_run.h"
#include "experiment/run/report_text.h"

// lupdate extracts QT_TRANSLATE_NOOP(context, text) by name; the core has no Qt, so here the
// macro is the identity.
#define QT_TRANSLATE_NOOP(context, text) text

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
  record.values = {iterate.average_return, iterate.step_size};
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

RunObjective GradientRunner::objective() const {
  return {"average_return", "", true,
          QT_TRANSLATE_NOOP("RunObjective", "Average return of the batch"),
          QT_TRANSLATE_NOOP("RunObjective", "average return R"),
          QT_TRANSLATE_NOOP("RunObjective", "iteration")};
}

std::vector<std::string> GradientRunner::value_columns() const {
  return {"average_return", "step_size"};
}

std::string GradientRunner::SummaryFields(double) const {
  const PolicyGradientOptions& options = learner_->options();
  const std::vector<GradientIterate>& history = learner_->history();
  // nlohmann writes NaN as null: what a reader should see for an undefined value.
  double final_return = std::numeric_limits<double>::quiet_NaN();
  double best_return = std::numeric_limits<double>::quiet_NaN();
  int best_iteration = 0;
  for (const GradientIterate& iterate : history) {
    final_return = iterate.average_return;
    if (best_iteration == 0 || iterate.average_return > best_return) {
      best_return = iterate.average_return;
      best_iteration = iterate.iteration;
    }
  }
  const nlohmann::json json = {
      {"method", GradientMethodName(options.method)},
      {"baseline", BaselineName(options.baseline)},
      {"step_rule", options.step_rule == StepRule::kFixed ? "fixed" : "normalised"},
      {"learning_rate", options.learning_rate},
      {"eps", options.eps},
      {"iterations", learner_->iterations_done()},
      {"episodes", options.episodes},
      {"initial_theta", internal::ToStdVector(options.initial_theta)},
      {"final_theta", internal::ToStdVector(learner_->theta())},
      {"final_average_return", final_return},
      {"best_average_return", best_return},
      {"best_iteration", best_iteration},
      {"skipped_updates", learner_->skipped_updates()},
  };
  return json.dump();
}

std::string GradientRunner::Report(double seconds) const {
  using internal::Format;
  const std::vector<GradientIterate>& history = learner_->history();
  const PolicyGradientOptions& options = learner_->options();
  std::string report =
      Format("%s: %d iterations x %d episodes, %.1f s; average return %.6g at iteration 1, "
             "%.6g at iteration %d\n",
             GradientMethodName(options.method).c_str(), learner_->iterations_done(),
             options.episodes, seconds, history.front().average_return,
             history.back().average_return, history.back().iteration);
  if (learner_->skipped_updates() > 0) {
    report += Format("%d updates were skipped (a non-finite gradient or step)\n",
                     learner_->skipped_updates());
  }
  report += Format("  %-14s %14s %14s\n", "parameter", "initial", "final");
  for (int k = 0; k < static_cast<int>(parameter_names_.size()); ++k) {
    report += Format("  %-14s %14.6g %14.6g\n", parameter_names_[k].c_str(),
                     options.initial_theta[k], learner_->theta()[k]);
  }
  return report;
}

std::string GradientRunner::ProgressDetail() const {
  if (records_.empty()) return "";
  return internal::Format("average return %.6g", records_.back().objective);
}

}  // namespace bps
