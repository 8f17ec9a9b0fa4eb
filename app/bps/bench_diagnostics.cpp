#include "bench_diagnostics.h"
#include "bench_timing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "rollout/random.h"
#include "samplers/chain_summary.h"
#include "samplers/diagnostics/ar1_chain.h"
#include "samplers/diagnostics/convergence.h"
#include "samplers/diagnostics/direct_ess.h"

namespace bps::cli {

namespace {

constexpr int kSamples = 50000;
constexpr double kRhos[] = {0.5, 0.9, 0.99, 0.999};
constexpr int kChains = 4;

}  // namespace

DiagnosticsBenchFigures BenchDiagnostics(int repeats, double seconds) {
  DiagnosticsBenchFigures figures;
  figures.samples = kSamples;
  Rng rng(12);
  std::vector<std::vector<double>> parameters;
  for (double rho : kRhos) parameters.push_back(Ar1Chain(rho, kSamples, rng));
  figures.parameters = static_cast<int>(parameters.size());
  for (const std::vector<double>& p : parameters)
    figures.largest_relative_difference =
        std::max(figures.largest_relative_difference,
                 std::abs(EffectiveSampleSize(p) / DirectEffectiveSampleSize(p) - 1.0));

  double sink = 0.0;  // consumed below so that no call is optimised away
  figures.direct_seconds = BestSecondsPerCall(
      [&] {
        for (const std::vector<double>& p : parameters) sink += DirectEffectiveSampleSize(p);
      },
      repeats, seconds);
  figures.fft_seconds = BestSecondsPerCall(
      [&] {
        for (const std::vector<double>& p : parameters) sink += EffectiveSampleSize(p);
      },
      repeats, seconds);
  figures.slowest_direct_seconds = BestSecondsPerCall(
      [&] { sink += DirectEffectiveSampleSize(parameters.back()); }, repeats, seconds);
  figures.slowest_fft_seconds =
      BestSecondsPerCall([&] { sink += EffectiveSampleSize(parameters.back()); }, repeats, seconds);

  // A chain that moves 16 times at random iterations and holds its value in between.
  std::vector<std::vector<double>> stuck(parameters.size(), std::vector<double>(kSamples));
  std::vector<double> value(parameters.size(), 0.0);
  for (int i = 0; i < kSamples; ++i) {
    const bool move = Uniform01(rng) < 16.0 / kSamples;
    for (std::size_t k = 0; k < stuck.size(); ++k) {
      if (move) value[k] += StandardNormal(rng);
      stuck[k][static_cast<std::size_t>(i)] = value[k];
    }
  }
  for (const std::vector<double>& p : stuck)
    figures.largest_relative_difference =
        std::max(figures.largest_relative_difference,
                 std::abs(EffectiveSampleSize(p) / DirectEffectiveSampleSize(p) - 1.0));
  figures.stuck_direct_seconds = BestSecondsPerCall(
      [&] {
        for (const std::vector<double>& p : stuck) sink += DirectEffectiveSampleSize(p);
      },
      1, 0.0);  // one call: seconds each
  figures.stuck_fft_seconds = BestSecondsPerCall(
      [&] {
        for (const std::vector<double>& p : stuck) sink += EffectiveSampleSize(p);
      },
      repeats, seconds);

  std::vector<ChainDraws> as_chains;
  const int per_chain = kSamples / kChains;
  for (const std::vector<double>& p : parameters) {
    ChainDraws draws;
    for (int c = 0; c < kChains; ++c)
      draws.emplace_back(p.begin() + c * per_chain, p.begin() + (c + 1) * per_chain);
    as_chains.push_back(std::move(draws));
  }
  figures.diagnose_seconds = BestSecondsPerCall(
      [&] {
        for (const ChainDraws& draws : as_chains) sink += DiagnoseParameter(draws).ess_bulk;
      },
      repeats, seconds);
  if (sink == 42.0) std::printf(" ");
  return figures;
}

void PrintDiagnosticsBench(const DiagnosticsBenchFigures& f, const char* label) {
  std::printf("%s summary ESS, %d parameters x %d samples (AR(1), rho 0.5 to 0.999):\n", label,
              f.parameters, f.samples);
  std::printf("    direct sums (before issue 12): %10.3f ms\n", f.direct_seconds * 1e3);
  std::printf("    FFT (now):                     %10.3f ms  (%.1fx; figures agree to %.1e)\n",
              f.fft_seconds * 1e3, f.direct_seconds / f.fft_seconds, f.largest_relative_difference);
  std::printf("    rho = 0.999 alone: direct %.3f ms, FFT %.3f ms (%.1fx)\n",
              f.slowest_direct_seconds * 1e3, f.slowest_fft_seconds * 1e3,
              f.slowest_direct_seconds / f.slowest_fft_seconds);
  std::printf("    stuck chain (16 moves), 4 x %d: direct %.3f s, FFT %.3f ms (%.0fx)\n", f.samples,
              f.stuck_direct_seconds, f.stuck_fft_seconds * 1e3,
              f.stuck_direct_seconds / f.stuck_fft_seconds);
  std::printf("    diagnostics (R-hat, bulk/tail ESS, MCSE) as 4 chains: %8.3f ms\n",
              f.diagnose_seconds * 1e3);
}

}  // namespace bps::cli
