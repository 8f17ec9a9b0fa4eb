#include "experiment_run.h"

#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <memory>

#include "adaptive_pd_run_outputs.h"
#include "experiment/adaptive_pd_runner.h"
#include "experiment/gradient_run.h"
#include "experiment/pmmh_run.h"
#include "gradient_run_outputs.h"
#include "interrupt.h"
#include "run_outputs.h"

namespace bps::cli {

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// printf into a std::string, format-checked by the compiler.
[[gnu::format(printf, 1, 2)]] std::string Format(const char* format, ...) {
  char buffer[512];
  std::va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(buffer, sizeof buffer, format, arguments);
  va_end(arguments);
  return buffer;
}

std::string PmmhReport(const ChainSummary& summary, const MetropolisHastings& sampler,
                       const std::vector<std::string>& names, const std::string& directory) {
  std::string report = summary.BriefReport() + "\n";
  if (sampler.nan_count() > 0) {
    report += Format("%d NaN estimates were treated as rejections\n", sampler.nan_count());
  }
  report += Format("posterior over the last %d samples (burn-in %d):\n",
                   static_cast<int>(sampler.samples().size()) - summary.burn_in,
                   summary.burn_in);
  report += Format("  %-14s %14s %14s %10s\n", "parameter", "mean", "sd", "ESS");
  for (int k = 0; k < static_cast<int>(names.size()); ++k) {
    report += Format("  %-14s %14.6g %14.6g %10.1f\n", names[k].c_str(),
                     summary.posterior_mean[k], summary.posterior_sd[k], summary.ess[k]);
  }
  report += Format("wrote %s/{samples.csv,summary.json,experiment.json}\n", directory.c_str());
  return report;
}

RunResult RunPmmh(const Experiment& experiment, const std::string& source,
                  const std::string& directory, const RunObserver& observer) {
  const ExperimentModel model(experiment);
  std::unique_ptr<MetropolisHastings> sampler = MakePmmhSampler(model);
  RunOutputs outputs(directory);

  RunResult result;
  result.algorithm = experiment.algorithm.type;
  result.parameter_names = model.policy().parameter_names();
  result.iterations_total = experiment.algorithm.mh.iterations;
  result.rollouts_per_iteration = experiment.algorithm.filter.particles;
  result.curve_quantity = "log_J_hat";
  result.curve_first_iteration = 0;
  RunProgress progress;
  progress.iterations_total = result.iterations_total;
  const Clock::time_point start = Clock::now();
  sampler->Initialize();
  while (!sampler->done() && !InterruptRequested()) {
    sampler->Step();
    if (observer) {
      progress.iterations_done = sampler->iterations_done();
      progress.acceptance =
          static_cast<double>(sampler->accepted_count()) / progress.iterations_done;
      observer(progress);
    }
  }
  result.seconds = SecondsSince(start);
  result.iterations_done = sampler->iterations_done();
  if (!sampler->done()) return result;  // interrupted: the outputs' destructor cleans up

  RunRecord record;
  record.experiment = &experiment;
  record.source = source;
  record.parameter_names = result.parameter_names;
  record.sampler = sampler.get();
  record.summary = sampler->Summarize(result.seconds);
  outputs.Write(record);
  result.complete = true;
  result.point_estimate = record.summary.posterior_mean;
  result.curve.reserve(sampler->samples().size());
  for (const ChainSample& sample : sampler->samples()) result.curve.push_back(sample.log_j_hat);
  result.report = PmmhReport(record.summary, *sampler, result.parameter_names, directory);
  return result;
}

std::string GradientReport(const PolicyGradient& learner, const std::string& method,
                           const std::vector<std::string>& names, double seconds,
                           const std::string& directory) {
  const std::vector<GradientIterate>& history = learner.history();
  const PolicyGradientOptions& options = learner.options();
  std::string report =
      Format("%s: %d iterations x %d episodes, %.1f s; average return %.6g at iteration 1, "
             "%.6g at iteration %d\n",
             method.c_str(), learner.iterations_done(), options.episodes, seconds,
             history.front().average_return, history.back().average_return,
             history.back().iteration);
  if (learner.skipped_updates() > 0) {
    report += Format("%d updates were skipped (a non-finite gradient or step)\n",
                     learner.skipped_updates());
  }
  report += Format("  %-14s %14s %14s\n", "parameter", "initial", "final");
  for (int k = 0; k < static_cast<int>(names.size()); ++k) {
    report += Format("  %-14s %14.6g %14.6g\n", names[k].c_str(), options.initial_theta[k],
                     learner.theta()[k]);
  }
  report += Format("wrote %s/{learning.csv,summary.json,experiment.json}\n", directory.c_str());
  return report;
}

RunResult RunGradient(const Experiment& experiment, const std::string& source,
                      const std::string& directory, const RunObserver& observer) {
  const ExperimentModel model(experiment);
  std::unique_ptr<PolicyGradient> learner = MakePolicyGradient(model, std::nullopt);
  GradientRunOutputs outputs(directory);

  RunResult result;
  result.algorithm = experiment.algorithm.type;
  result.parameter_names = model.policy().parameter_names();
  result.iterations_total = learner->options().iterations;
  result.rollouts_per_iteration = learner->options().episodes;
  result.curve_quantity = "average_return";
  result.curve_first_iteration = 1;
  RunProgress progress;
  progress.iterations_total = result.iterations_total;
  progress.is_gradient = true;
  const Clock::time_point start = Clock::now();
  learner->Initialize();
  while (!learner->done() && !InterruptRequested()) {
    const GradientIterate& iterate = learner->Step();
    if (observer) {
      progress.iterations_done = learner->iterations_done();
      progress.average_return = iterate.average_return;
      observer(progress);
    }
  }
  result.seconds = SecondsSince(start);
  result.iterations_done = learner->iterations_done();
  if (!learner->done()) return result;

  GradientRunRecord record;
  record.experiment = &experiment;
  record.source = source;
  record.parameter_names = result.parameter_names;
  record.learner = learner.get();
  record.seconds = result.seconds;
  outputs.Write(record);
  result.complete = true;
  result.point_estimate = learner->theta();
  for (const GradientIterate& iterate : learner->history()) {
    result.curve.push_back(iterate.average_return);
  }
  result.report = GradientReport(*learner, result.algorithm, result.parameter_names,
                                 result.seconds, directory);
  return result;
}

std::string AdaptivePdReport(const AdaptivePd& algorithm, const std::vector<std::string>& names,
                             double seconds, const std::string& directory) {
  const std::vector<AdaptivePdIterate>& history = algorithm.history();
  std::string report = Format(
      "adaptive_pd: %d runs (stopped: %s), %.2f s; mean |e| %.6g mm in run 1, %.6g mm in run "
      "%d; cost J %.6g mm^2 s\n",
      algorithm.iterations_done(), AdaptivePdStopName(algorithm.stop_reason()).c_str(), seconds,
      history.front().mean_abs_error, history.back().mean_abs_error, history.back().iteration,
      history.back().cost);
  if (history.back().failed_at > 0) {
    report += Format("run %d failed at step %d; the final gains are those that started it\n",
                     history.back().iteration, history.back().failed_at);
  }
  report += Format("  %-14s %14s %14s\n", "parameter", "initial", "final");
  for (int k = 0; k < static_cast<int>(names.size()); ++k) {
    report += Format("  %-14s %14.6g %14.6g\n", names[k].c_str(),
                     algorithm.options().initial_theta[k], algorithm.theta()[k]);
  }
  report += Format("wrote %s/{learning.csv,summary.json,experiment.json}\n", directory.c_str());
  return report;
}

RunResult RunAdaptivePd(const Experiment& experiment, const std::string& source,
                        const std::string& directory, const RunObserver& observer) {
  const ExperimentModel model(experiment);
  std::unique_ptr<AdaptivePd> algorithm = MakeAdaptivePd(model);
  AdaptivePdRunOutputs outputs(directory);

  RunResult result;
  result.algorithm = experiment.algorithm.type;
  result.parameter_names = model.policy().parameter_names();
  result.iterations_total = algorithm->options().max_iterations;
  result.rollouts_per_iteration = 1;
  result.curve_quantity = "mean_abs_error_mm";
  result.curve_first_iteration = 1;
  RunProgress progress;
  progress.iterations_total = result.iterations_total;
  progress.is_adaptive_pd = true;
  const Clock::time_point start = Clock::now();
  algorithm->Initialize();
  while (!algorithm->done() && !InterruptRequested()) {
    const AdaptivePdIterate& iterate = algorithm->Step();
    if (observer) {
      progress.iterations_done = algorithm->iterations_done();
      progress.mean_abs_error_mm = iterate.mean_abs_error;
      observer(progress);
    }
  }
  result.seconds = SecondsSince(start);
  result.iterations_done = algorithm->iterations_done();
  if (!algorithm->done()) return result;

  AdaptivePdRunRecord record;
  record.experiment = &experiment;
  record.source = source;
  record.parameter_names = result.parameter_names;
  record.algorithm = algorithm.get();
  record.seconds = result.seconds;
  outputs.Write(record);
  result.complete = true;
  result.point_estimate = algorithm->theta();
  for (const AdaptivePdIterate& iterate : algorithm->history()) {
    result.curve.push_back(iterate.mean_abs_error);
  }
  result.report = AdaptivePdReport(*algorithm, result.parameter_names, result.seconds, directory);
  return result;
}

}  // namespace

int PlannedIterations(const Experiment& experiment) {
  const AlgorithmSpec& algorithm = experiment.algorithm;
  if (algorithm.is_gradient()) return algorithm.gradient.iterations;
  if (algorithm.is_adaptive_pd()) return algorithm.adaptive_pd.max_iterations;
  return algorithm.mh.iterations;
}

int RolloutsPerIteration(const Experiment& experiment) {
  const AlgorithmSpec& algorithm = experiment.algorithm;
  if (algorithm.is_gradient()) return algorithm.gradient.episodes;
  if (algorithm.is_adaptive_pd()) return 1;
  return algorithm.filter.particles;
}

long long PlannedRollouts(const Experiment& experiment) {
  // PMMH also estimates its initial state: K + 1 estimates.
  const long long estimates =
      PlannedIterations(experiment) + (experiment.algorithm.is_pmmh() ? 1 : 0);
  return estimates * RolloutsPerIteration(experiment);
}

void SetIterations(Experiment& experiment, int iterations) {
  experiment.algorithm.set_iterations(iterations);
}

RunResult RunExperiment(const Experiment& experiment, const std::string& source,
                        const std::string& directory, const RunObserver& observer) {
  if (experiment.algorithm.is_gradient()) {
    return RunGradient(experiment, source, directory, observer);
  }
  if (experiment.algorithm.is_adaptive_pd()) {
    return RunAdaptivePd(experiment, source, directory, observer);
  }
  return RunPmmh(experiment, source, directory, observer);
}

}  // namespace bps::cli
