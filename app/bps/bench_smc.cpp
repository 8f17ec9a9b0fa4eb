#include "bench_smc.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "bench_timing.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment/run/pmmh_runner.h"
#include "experiment/run/report_text.h"
#include "experiment/run/smc_runner.h"
#include "experiment/types/algorithms/pmmh_type.h"
#include "experiment/types/algorithms/smc_tempered_type.h"
#include "metrics/balance_rate.h"
#include "metrics/test_run.h"

namespace bps::cli {

namespace {

// PMMH's answer is checked this often (iterations): the last quarter's mean moves slowly, and a
// check (one test run, 1000 steps) costs about one iteration's rollout.
constexpr int kCheckEvery = 500;

Experiment Preset(const std::string& name) {
  const std::optional<std::string> json = PresetJson(name);
  if (!json) throw std::runtime_error("bench: no preset " + name);
  Experiment experiment = ParseExperiment(*json);
  if (experiment.name.empty()) experiment.name = name;
  return experiment;
}

void Reached(SamplerToBalance& figures, bool* reached, long long rollouts, double seconds) {
  if (*reached) return;
  *reached = true;
  ++figures.reached;
  figures.rollouts_to.push_back(rollouts);
  figures.seconds_to.push_back(seconds);
}

// One tempered run; returns the rollouts it spent.
long long RunTempered(const Experiment& experiment, SamplerToBalance& figures) {
  const ExperimentModel model(experiment);
  SmcRunner runner(model, std::nullopt);
  const int population = experiment.algorithm.As<SmcTemperedSpec>().smc.particles;
  const int particles = experiment.algorithm.As<SmcTemperedSpec>().filter.particles;
  const BenchClock::time_point start = BenchClock::now();
  runner.Initialize();
  bool reached = false;
  auto check = [&] {
    // The estimates so far are the sampler's own count (every estimate is N rollouts).
    const long long rollouts = runner.sampler().stages().back().estimates * particles;
    if (ScoreTestRun(model, runner.PointEstimate()).balanced) {
      Reached(figures, &reached, rollouts, SecondsSince(start));
    }
  };
  check();
  while (!runner.done()) {
    runner.Step();
    if (runner.records().size() % population == 0) check();
  }
  figures.seconds += SecondsSince(start);
  const long long spent = runner.sampler().stages().back().estimates * particles;
  figures.rollouts += spent;
  figures.mean_final_balance_rate += MeasureBalanceRate(model, runner.PointEstimate()).rate();
  return spent;
}

void RunPmmh(Experiment experiment, long long budget, SamplerToBalance& figures) {
  PmmhSpec& spec = experiment.algorithm.As<PmmhSpec>();
  const int particles = spec.filter.particles;
  // The same rollouts: the initial estimate and `iterations` proposals of N rollouts each.
  spec.mh.iterations = static_cast<int>(std::max<long long>(1, budget / particles - 1));
  ValidateExperiment(experiment);
  const ExperimentModel model(experiment);
  PmmhRunner runner(model, std::nullopt);
  const BenchClock::time_point start = BenchClock::now();
  runner.Initialize();
  bool reached = false;
  while (!runner.done()) {
    runner.Step();
    const int done = runner.iterations_done();
    if (done % kCheckEvery == 0 || runner.done()) {
      if (ScoreTestRun(model, runner.PointEstimate()).balanced) {
        Reached(figures, &reached, static_cast<long long>(done + 1) * particles,
                SecondsSince(start));
      }
    }
  }
  figures.seconds += SecondsSince(start);
  figures.rollouts += static_cast<long long>(runner.iterations_done() + 1) * particles;
  figures.mean_final_balance_rate += MeasureBalanceRate(model, runner.PointEstimate()).rate();
}

template <typename T>
T Median(std::vector<T> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

std::string Line(const char* label, const SamplerToBalance& figures) {
  std::string line = internal::Format("    %-13s %d/%d balanced", label, figures.reached,
                                      figures.seeds);
  if (figures.reached > 0) {
    line += internal::Format("; to balance: median %lld rollouts, %.2f s",
                             Median(figures.rollouts_to), Median(figures.seconds_to));
  }
  line += internal::Format("; in all %lld rollouts, %.1f s; final answer balances from %.0f%% "
                           "of 100 starts\n",
                           figures.rollouts, figures.seconds,
                           100.0 * figures.mean_final_balance_rate);
  return line;
}

}  // namespace

std::string SmcBenchFigures::Lines() const {
  return Line("tempered SMC", tempered) + Line("plain PMMH", pmmh);
}

SmcBenchFigures BenchSmc(const std::string& reward, int seeds, int population) {
  SmcBenchFigures figures;
  figures.reward = reward;
  figures.seeds = seeds;
  Experiment tempered = Preset("cartpole-" + reward + "-n1-smc");
  if (population > 0) tempered.algorithm.As<SmcTemperedSpec>().smc.particles = population;
  figures.population = tempered.algorithm.As<SmcTemperedSpec>().smc.particles;
  Experiment pmmh = Preset("cartpole-" + reward + "-n1");
  figures.tempered.seeds = figures.pmmh.seeds = seeds;
  for (int seed = 1; seed <= seeds; ++seed) {
    tempered.seed = pmmh.seed = static_cast<std::uint64_t>(seed);
    ValidateExperiment(tempered);
    const long long budget = RunTempered(tempered, figures.tempered);
    RunPmmh(pmmh, budget, figures.pmmh);
  }
  figures.tempered.mean_final_balance_rate /= seeds;
  figures.pmmh.mean_final_balance_rate /= seeds;
  return figures;
}

}  // namespace bps::cli
