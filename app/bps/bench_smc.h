#pragma once
/// `bps bench` figure for the tempered SMC sampler (issue 13, Performance): from theta = 0 at
/// the thesis' kappa = 1, how many rollouts and how much wall time each sampler needs before
/// its answer balances the pole, the tempered sampler (cartpole-REWARD-n1-smc, from the prior)
/// against plain PMMH (cartpole-REWARD-n1, the thesis' chain from theta = 0) given the same
/// rollout budget: the rollouts the tempered run spent.
///
/// "Balances": the noise-free test run from the thesis' start (phi = 10 deg) succeeds. The
/// tempered sampler's answer is checked after every stage (its population's mean), PMMH's
/// every kCheckEvery iterations (its point estimate, the last quarter's mean). At the end both
/// answers' balance rates from 100 random starts (metrics/balance_rate.h) are given too.
/// Each seed is one run of each sampler; the times are the samplers' own (Initialize() to the
/// check), without files.

#include <string>
#include <vector>

namespace bps::cli {

/// One sampler's figures over the seeds.
struct SamplerToBalance {
  int seeds = 0;
  int reached = 0;                       ///< seeds whose answer balanced within the budget
  std::vector<long long> rollouts_to;    ///< per reaching seed, rollouts when it first did
  std::vector<double> seconds_to;        ///< per reaching seed, wall time when it first did
  long long rollouts = 0;                ///< spent in all, summed over the seeds
  double seconds = 0.0;                  ///< wall time in all, summed over the seeds
  double mean_final_balance_rate = 0.0;  ///< of the final answers, over the seeds, in [0, 1]
};

struct SmcBenchFigures {
  std::string reward;  ///< "quadratic" or "interval"
  int seeds = 0;
  int population = 0;  ///< M of the tempered runs
  SamplerToBalance tempered;
  SamplerToBalance pmmh;
  /// "    tempered SMC  10/10 balanced; to balance: median 20,500 rollouts, 5.1 s; ..." and
  /// the PMMH line, each ending with '\n'.
  std::string Lines() const;
};

/// The `reward`'s tempered preset, with `population` theta-particles (0: the preset's), and
/// PMMH at the same budget, seeds 1..`seeds`.
SmcBenchFigures BenchSmc(const std::string& reward, int seeds, int population = 0);

}  // namespace bps::cli
