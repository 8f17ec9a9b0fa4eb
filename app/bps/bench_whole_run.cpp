#include "bench_whole_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "bench_scalar_cart_pole.h"
#include "bench_timing.h"
#include "experiment/experiment.h"
#include "experiment/presets/presets.h"
#include "experiment/types/algorithms/pmmh_type.h"
#include "experiment_run.h"
#include "rollout/random.h"
#include "samplers/chain_summary.h"
#include "samplers/diagnostics/convergence.h"

namespace bps::cli {

namespace {

constexpr char kPreset[] = "cartpole-quadratic-n1";
constexpr int kSummarySamples = 50000;

// A fresh directory under the system's temporary one; removed by the caller.
std::filesystem::path TemporaryDirectory() {
  std::string pattern = (std::filesystem::temp_directory_path() / "bps-bench-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("bench: cannot create a temporary directory under " +
                             std::filesystem::temp_directory_path().string());
  }
  return pattern;
}

// 4 parameters x 50,000 samples of a stuck PMMH-like chain (16 moves, as the thesis' preset
// accepts): the summary's own input shape, and its worst case for the ESS's lag sums.
Eigen::MatrixXd StuckDraws(int samples) {
  Rng rng(13);
  Eigen::MatrixXd draws(samples, 4);
  Eigen::RowVector4d current(0.0, 0.0, 0.0, 0.0);
  for (int i = 0; i < samples; ++i) {
    if (i % (samples / 16) == 0) {
      for (int k = 0; k < 4; ++k) current(k) = StandardNormal(rng);
    }
    draws.row(i) = current;
  }
  return draws;
}

}  // namespace

WholeRunBenchFigures BenchWholeRun(int iterations, int repeats) {
  const std::optional<std::string> json = PresetJson(kPreset);
  if (!json) throw std::invalid_argument(std::string("bench: no preset '") + kPreset + "'");
  Experiment experiment = ParseExperiment(*json);
  if (!experiment.algorithm.Holds<PmmhSpec>()) {
    throw std::invalid_argument(std::string("bench: preset '") + kPreset + "' is not pmmh");
  }
  if (iterations > 0) SetIterations(experiment, iterations);
  const PmmhSpec& pmmh = experiment.algorithm.As<PmmhSpec>();
  WholeRunBenchFigures figures;
  figures.preset = kPreset;
  figures.iterations = pmmh.mh.iterations;
  figures.episodes = figures.iterations + 1LL;
  // The scalar loop runs at the chain's starting gain, where the thesis' chain stays (it
  // accepts about 0.03% of its proposals): the pole falls and swings as in the run's rollouts,
  // so both take the same paths through sin and cos. No episode there ends early.
  const Eigen::VectorXd start = pmmh.mh.initial_theta;
  if (start.size() != 4) throw std::invalid_argument("bench: the preset's initial_theta is not 4 gains");

  figures.run_seconds = INFINITY;
  figures.loop_seconds = INFINITY;
  figures.scalar_seconds = INFINITY;
  double sink = 0.0;  // consumed below so that no loop is optimised away
  for (int r = 0; r < std::max(repeats, 1); ++r) {
    const std::filesystem::path directory = TemporaryDirectory();
    const BenchClock::time_point run_start = BenchClock::now();
    const RunResult result = RunExperiment(experiment, std::string("preset ") + kPreset,
                                           directory.string(), {});
    const double run_seconds = SecondsSince(run_start);
    std::filesystem::remove_all(directory);
    if (!result.complete) throw std::runtime_error("bench: the run was interrupted");
    if (run_seconds < figures.run_seconds) {
      figures.run_seconds = run_seconds;
      figures.loop_seconds = result.seconds;
    }
    Rng scalar_rng(1);
    const BenchClock::time_point scalar_start = BenchClock::now();
    for (long long e = 0; e < figures.episodes; ++e) {
      sink += ScalarCartPoleEpisode(start.data(), scalar_rng).discounted_return;
    }
    figures.scalar_seconds = std::min(figures.scalar_seconds, SecondsSince(scalar_start));
  }

  // The summary alone: what the run computes after its loop, on 50,000 x 4 samples.
  figures.summary_samples = kSummarySamples;
  const Eigen::MatrixXd draws = StuckDraws(kSummarySamples);
  figures.summary_seconds = BestSecondsPerCall(
      [&] {
        const ChainSummary summary = SummarizeDraws(draws, kSummarySamples / 4 * 3);
        sink += summary.ess.sum();
        for (int k = 0; k < 4; ++k) {
          const std::vector<double> column(draws.col(k).data(),
                                           draws.col(k).data() + kSummarySamples);
          sink += DiagnoseParameter(ChainDraws{column}).ess_bulk;
        }
      },
      std::max(repeats, 1), 0.1);
  if (sink == 42.0) std::printf(" ");
  return figures;
}

void PrintWholeRunBench(const WholeRunBenchFigures& f, const char* label, bool quick) {
  std::printf("%s bps run --preset %s, %d iterations%s, in-process (RunExperiment, files to a\n"
              "    temporary directory): %.2f s (%.2f s the runner's steps, %.3f s summary and "
              "files)\n",
              label, f.preset.c_str(), f.iterations, quick ? " (--quick; the preset has 50000)" : "",
              f.run_seconds, f.loop_seconds, f.run_seconds - f.loop_seconds);
  std::printf("    scalar loop, the same %lld episodes of 1000 steps:     %.2f s\n", f.episodes,
              f.scalar_seconds);
  std::printf("    ratio run/scalar:                  %8.3f    target <= 1.15  %s\n", f.Ratio(),
              f.Ratio() <= 1.15 ? "PASS" : "MISS");
  std::printf("    summary of %d samples x 4 parameters (SummarizeDraws and DiagnoseParameter "
              "of each): %.3f ms\n",
              f.summary_samples, f.summary_seconds * 1e3);
}

}  // namespace bps::cli
