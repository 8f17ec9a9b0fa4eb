#include "bench_chains.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bench_timing.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment/run/pmmh_runner.h"
#include "experiment/run/report_text.h"
#include "experiment/types/algorithms/pmmh_type.h"

namespace bps::cli {

namespace {

double TimedRun(const ExperimentModel& model, int threads) {
  PmmhRunner runner(model, std::nullopt);
  runner.set_threads(threads);
  const BenchClock::time_point start = BenchClock::now();
  runner.Initialize();
  while (!runner.done()) runner.Step();
  return SecondsSince(start);
}

}  // namespace

std::string ChainsBenchFigures::Line() const {
  return internal::Format("%d chains x %d iterations of %s: 1 thread %.2f s, %d threads %.2f s, "
                          "speed-up %.2fx",
                          chains, iterations, preset.c_str(), one_thread_seconds, threads,
                          many_threads_seconds, Speedup());
}

ChainsBenchFigures BenchChains(int chains, int iterations, int repeats, int threads,
                               const std::string& preset) {
  const std::optional<std::string> json = PresetJson(preset);
  if (!json) throw std::invalid_argument("bench chains: no preset '" + preset + "'");
  Experiment experiment = ParseExperiment(*json);
  SetAlgorithmCount(experiment, "chains", chains);
  if (!experiment.algorithm.Holds<PmmhSpec>()) {
    throw std::invalid_argument("bench chains: preset '" + preset + "' is not pmmh");
  }
  experiment.algorithm.As<PmmhSpec>().mh.iterations = iterations;
  ValidateExperiment(experiment);
  const ExperimentModel model(experiment);
  ChainsBenchFigures figures;
  figures.preset = preset;
  figures.chains = chains;
  figures.iterations = iterations;
  figures.threads = threads;
  figures.one_thread_seconds = INFINITY;
  figures.many_threads_seconds = INFINITY;
  for (int r = 0; r < std::max(repeats, 1); ++r) {
    figures.one_thread_seconds = std::min(figures.one_thread_seconds, TimedRun(model, 1));
    figures.many_threads_seconds = std::min(figures.many_threads_seconds, TimedRun(model, threads));
  }
  return figures;
}

}  // namespace bps::cli
