#include "headless_speed.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>

#include "experiment/run/experiment_runner.h"

namespace bps::workbench {

double HeadlessIterationsPerSecond(const Experiment& experiment, int iterations) {
  if (iterations < 1) {
    throw std::invalid_argument("iterations: must be >= 1, got " + std::to_string(iterations));
  }
  const ExperimentModel model(experiment);
  std::unique_ptr<ExperimentRunner> runner = ExperimentRunner::Make(model);
  // Timed from Initialize(), as the workbench's run is timed from Start.
  const auto start = std::chrono::steady_clock::now();
  runner->Initialize();
  const int steps = std::min(iterations, runner->iterations_total());
  if (steps < 1) return 0.0;
  for (int i = 0; i < steps; ++i) runner->Step();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return steps / seconds;
}

}  // namespace bps::workbench
