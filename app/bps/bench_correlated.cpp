#include "bench_correlated.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "bench_timing.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment/run/pmmh_runner.h"
#include "experiment/run/report_text.h"
#include "experiment/types/algorithms/pmmh_type.h"

namespace bps::cli {

namespace {

// One chain's figures: sampling time, acceptance, min bulk ESS from the run's own diagnostics.
SamplerFigures RunOnce(const Experiment& experiment) {
  const ExperimentModel model(experiment);
  PmmhRunner runner(model, std::nullopt);
  const BenchClock::time_point start = BenchClock::now();
  runner.Initialize();
  while (!runner.done()) runner.Step();
  SamplerFigures figures;
  figures.seconds = SecondsSince(start);
  const nlohmann::json summary = nlohmann::json::parse(runner.SummaryFields(figures.seconds));
  figures.acceptance = summary["acceptance_rate"].get<double>();
  double smallest = std::numeric_limits<double>::infinity();
  for (const nlohmann::json& parameter : summary["diagnostics"]["parameters"]) {
    // null (NaN) for a chain that never moved: no effective samples.
    smallest = std::min(smallest, parameter["ess_bulk"].is_number()
                                      ? parameter["ess_bulk"].get<double>()
                                      : 0.0);
  }
  figures.min_bulk_ess = smallest;
  return figures;
}

SamplerFigures RunSeeds(Experiment experiment, double rho, int seeds) {
  experiment.algorithm.As<PmmhSpec>().rho = rho;
  SamplerFigures total;
  total.rho = rho;
  for (int seed = 1; seed <= seeds; ++seed) {
    experiment.seed = static_cast<std::uint64_t>(seed);
    ValidateExperiment(experiment);
    const SamplerFigures one = RunOnce(experiment);
    total.acceptance += one.acceptance / seeds;
    total.min_bulk_ess += one.min_bulk_ess;
    total.seconds += one.seconds;
  }
  return total;
}

std::string Line(const char* label, const SamplerFigures& figures) {
  return internal::Format(
      "    %-18s acceptance %5.1f%%, min bulk ESS %7.1f, %6.2f s, %8.2f ESS/s\n",
                          label, 100.0 * figures.acceptance, figures.min_bulk_ess, figures.seconds,
                          figures.EssPerSecond());
}

}  // namespace

std::string CorrelatedBenchFigures::Lines() const {
  const std::string label = internal::Format("rho = %g:", correlated.rho);
  return Line("ordinary PMMH:", ordinary) + Line(label.c_str(), correlated);
}

CorrelatedBenchFigures BenchCorrelated(const std::string& preset, int iterations, int seeds,
                                       bool adaptive, double rho, double kappa,
                                       const std::vector<double>& start) {
  const std::optional<std::string> json = PresetJson(preset);
  if (!json) throw std::invalid_argument("bench correlated: no preset '" + preset + "'");
  Experiment experiment = ParseExperiment(*json);
  if (!experiment.algorithm.Holds<PmmhSpec>()) {
    throw std::invalid_argument("bench correlated: preset '" + preset + "' is not pmmh");
  }
  PmmhSpec& spec = experiment.algorithm.As<PmmhSpec>();
  spec.chains = 1;
  spec.filter.particles = 1;
  spec.mh.iterations = iterations;
  if (adaptive) spec.adaptive = DefaultAdaptiveOptions(static_cast<int>(spec.mh.prior_mean.size()));
  if (!start.empty()) spec.mh.initial_theta = Eigen::Map<const Eigen::VectorXd>(
      start.data(), static_cast<Eigen::Index>(start.size()));
  if (kappa > 0.0) experiment.kappa = kappa;
  CorrelatedBenchFigures figures;
  figures.preset = preset;
  figures.iterations = iterations;
  figures.seeds = seeds;
  figures.adaptive = adaptive;
  figures.kappa = experiment.kappa;
  figures.ordinary = RunSeeds(experiment, 0.0, seeds);
  figures.correlated = RunSeeds(experiment, rho, seeds);
  return figures;
}

}  // namespace bps::cli
