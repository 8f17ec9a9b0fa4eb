#include "experiment_run.h"

#include <algorithm>
#include <chrono>
#include <memory>

#include "experiment/run/cmdstan_output.h"
#include "experiment/run/experiment_runner.h"
#include "interrupt.h"
#include "run_outputs.h"

namespace bps::cli {

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

int PlannedIterations(const Experiment& experiment) {
  return DescribeAlgorithm(experiment).iterations;
}

int RolloutsPerIteration(const Experiment& experiment) {
  return DescribeAlgorithm(experiment).rollouts_per_iteration;
}

long long PlannedRollouts(const Experiment& experiment) {
  return DescribeAlgorithm(experiment).planned_rollouts();
}

void SetIterations(Experiment& experiment, int iterations) {
  experiment.algorithm.set_iterations(iterations);
}

RunResult RunExperiment(const Experiment& experiment, const std::string& source,
                        const std::string& directory, const RunObserver& observer,
                        RunFormat format, const RunnerPreparation& prepare) {
  const ExperimentModel model(experiment);
  const std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model);
  const std::string table = DescribeAlgorithm(experiment).table_name;
  if (format == RunFormat::kCmdStan) PmmhCmdStanConfig(experiment, 0.0);  // throws if not MCMC
  RunOutputs outputs(directory, table, format);

  RunResult result;
  result.algorithm = experiment.algorithm.type();
  result.parameter_names = runner->parameter_names();
  result.iterations_total = runner->iterations_total();
  result.rollouts_per_iteration = runner->rollouts_per_iteration();
  result.curve_quantity = runner->objective().name;
  RunProgress progress;
  progress.iterations_total = result.iterations_total;
  if (prepare) prepare(*runner);
  const Clock::time_point start = Clock::now();
  runner->Initialize();
  while (!runner->done() && !InterruptRequested()) {
    runner->Step();
    if (observer) {
      progress.iterations_done = runner->iterations_done();
      progress.acceptance = runner->acceptance();
      progress.detail = runner->ProgressDetail();
      observer(progress);
    }
  }
  result.seconds = SecondsSince(start);
  result.iterations_done = runner->iterations_done();
  if (!runner->done()) return result;  // interrupted: the outputs' destructor cleans up

  outputs.Write(*runner, experiment, source, result.seconds);
  result.complete = true;
  result.point_estimate = runner->PointEstimate();
  const std::vector<IterationRecord>& records = runner->records();
  result.curve_first_iteration = records.empty() ? 0 : records.front().iteration;
  result.curve.reserve(records.size());
  for (const IterationRecord& record : records) result.curve.push_back(record.objective);
  std::string files;
  for (const std::string& name : outputs.written()) files += (files.empty() ? "" : ",") + name;
  result.report = runner->Report(result.seconds) + "wrote " + directory + "/{" + files + "}\n";
  return result;
}

}  // namespace bps::cli
