#pragma once
/// `bps bench` figure for correlated pseudo-marginal MH (issue 12, Performance): ESS per second
/// (the minimum over the parameters of the rank-normalised bulk ESS, over the summary's
/// window, divided by the sampling time) of ordinary PMMH against CPM with rho = 0.99 on the
/// same budget (iterations, seeds, proposal), one chain of a preset with N = 1. Target: CPM
/// >= 3x ordinary in ESS/s.
///
/// Each variant runs the same seeds; ESS and seconds are summed over them, so one lucky seed
/// does not decide the figure. The time is Initialize() to done() (no files, no summary).

#include <string>
#include <vector>

namespace bps::cli {

struct SamplerFigures {
  double rho = 0.0;
  double acceptance = 0.0;   ///< over all seeds' iterations
  double min_bulk_ess = 0.0;  ///< summed over the seeds
  double seconds = 0.0;       ///< summed over the seeds
  double EssPerSecond() const { return min_bulk_ess / seconds; }
};

struct CorrelatedBenchFigures {
  std::string preset;
  int iterations = 0;
  int seeds = 0;
  bool adaptive = false;
  double kappa = 0.0;
  SamplerFigures ordinary;
  SamplerFigures correlated;

  double Ratio() const { return correlated.EssPerSecond() / ordinary.EssPerSecond(); }
  /// "  ordinary PMMH:  acceptance 25.0%, min bulk ESS 209.0, 9.63 s, 21.7 ESS/s" and the
  /// correlated line, each ending with '\n'.
  std::string Lines() const;
};

/// `preset` with one chain, `iterations` iterations, N = 1, seeds 1..`seeds`, the proposal
/// made adaptive (Alg. 8 from the preset's Sigma_q) when `adaptive`, kappa replaced when
/// `kappa` > 0 and the chains started at `start` when it is not empty; rho = 0 against
/// rho = `rho`.
CorrelatedBenchFigures BenchCorrelated(const std::string& preset, int iterations, int seeds,
                                       bool adaptive, double rho, double kappa = 0.0,
                                       const std::vector<double>& start = {});

}  // namespace bps::cli
