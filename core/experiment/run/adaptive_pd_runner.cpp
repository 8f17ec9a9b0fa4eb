#include "experiment/run/adaptive_pd_runner.h"

#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "experiment/run/report_text.h"

// lupdate extracts QT_TRANSLATE_NOOP(context, text) by name; the core has no Qt, so here the
// macro is the identity.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

std::unique_ptr<AdaptivePd> MakeAdaptivePd(const ExperimentModel& model,
                                           std::optional<std::uint64_t> seed_override) {
  const Experiment& experiment = model.experiment();
  if (!experiment.algorithm.Holds<AdaptivePdOptions>()) {
    throw ExperimentError("algorithm.type",
                          "'" + experiment.algorithm.type() + "' is not adaptive_pd");
  }
  try {
    return std::make_unique<AdaptivePd>(model.episode(),
                                        experiment.algorithm.As<AdaptivePdOptions>(),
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
  record.values = {iterate.cost, iterate.mean_abs_error, iterate.discounted_return,
                   static_cast<double>(iterate.failed_at)};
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


RunObjective AdaptivePdRunner::objective() const {
  return {"mean_abs_error_mm", "mm", false,
          QT_TRANSLATE_NOOP("RunObjective", "Mean tracking error of the run"),
          QT_TRANSLATE_NOOP("RunObjective", "mean |e| [mm]"), QT_TRANSLATE_NOOP("RunObjective", "run")};
}

std::vector<std::string> AdaptivePdRunner::value_columns() const {
  return {"cost_mm2s", "mean_abs_error_mm", "discounted_return", "failed_at"};
}

std::string AdaptivePdRunner::SummaryFields(double) const {
  const AdaptivePdOptions& options = algorithm_->options();
  const AdaptivePdIterate& last = algorithm_->history().back();
  const nlohmann::json json = {
      {"method", "adaptive_pd"},
      {"stop_reason", AdaptivePdStopName(algorithm_->stop_reason())},
      {"iterations", algorithm_->iterations_done()},
      {"max_iterations", options.max_iterations},
      {"eta", options.eta},
      {"error_unit", options.error_unit},
      {"epsilon", options.epsilon},
      {"delta", options.delta},
      {"gain_floor", options.gain_floor},
      {"initial_theta", internal::ToStdVector(options.initial_theta)},
      {"final_theta", internal::ToStdVector(algorithm_->theta())},
      {"final_cost_mm2s", last.cost},
      {"final_mean_abs_error_mm", last.mean_abs_error},
      {"final_discounted_return", last.discounted_return},
  };
  return json.dump();
}

std::string AdaptivePdRunner::Report(double seconds) const {
  using internal::Format;
  const std::vector<AdaptivePdIterate>& history = algorithm_->history();
  std::string report = Format(
      "adaptive_pd: %d runs (stopped: %s), %.2f s; mean |e| %.6g mm in run 1, %.6g mm in run "
      "%d; cost J %.6g mm^2 s\n",
      algorithm_->iterations_done(), AdaptivePdStopName(algorithm_->stop_reason()).c_str(),
      seconds, history.front().mean_abs_error, history.back().mean_abs_error,
      history.back().iteration, history.back().cost);
  if (history.back().failed_at > 0) {
    report += Format("run %d failed at step %d; the final gains are those that started it\n",
                     history.back().iteration, history.back().failed_at);
  }
  report += Format("  %-14s %14s %14s\n", "parameter", "initial", "final");
  for (int k = 0; k < static_cast<int>(parameter_names_.size()); ++k) {
    report += Format("  %-14s %14.6g %14.6g\n", parameter_names_[k].c_str(),
                     algorithm_->options().initial_theta[k], algorithm_->theta()[k]);
  }
  return report;
}

std::string AdaptivePdRunner::ProgressDetail() const {
  if (records_.empty()) return "";
  return internal::Format("mean |e| %.4g mm", records_.back().objective);
}

}  // namespace bps
