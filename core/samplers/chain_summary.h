#pragma once
/// What an MCMC run reports about itself (Ceres' Summary::BriefReport in spirit).

#include <string>
#include <vector>

#include <Eigen/Core>

namespace bps {

struct ChainSummary {
  int iterations = 0;
  /// accepted proposals / decided iterations (iterations - aborted; identical to accepted /
  /// iterations when nothing aborted)
  double acceptance_rate = 0.0;
  Eigen::VectorXd posterior_mean; ///< over the last quarter of the samples (the thesis' choice)
  Eigen::VectorXd posterior_sd;   ///< same window, sample standard deviation
  Eigen::VectorXd ess;            ///< effective sample size per parameter, same window
  double seconds = 0.0;           ///< wall time of the run
  int burn_in = 0;                ///< samples dropped before the window
  int chain = 0;                  ///< the chain's index (MetropolisHastingsOptions::chain)
  int aborted = 0;                ///< iterations whose estimate was aborted (no decision)

  /// One line, e.g. "5000 iterations, acceptance 26.1%, ESS min 41.2, 3.1 s".
  std::string BriefReport() const;
};

/// Effective sample size of a scalar chain: n / (1 + 2 sum_k rho_k) with the autocorrelations
/// rho_k summed by Geyer's initial monotone sequence estimator (pairs of lags summed while
/// positive and non-increasing). A constant chain (zero variance, e.g. a stuck PMMH run) has
/// ESS 1: it carries the information of a single draw. The autocorrelations come from an FFT
/// (O(n log n)); the numbers are those of the direct sums this function used before issue 12.
/// This single-chain estimator is NOT Stan's: it does not split the chain, uses
/// rho_k = gamma_k / gamma_0 (Stan's one-chain formula gives rho_k - 1/(n - 1)), stops at the
/// first non-positive pair without adding its even half, and bounds tau below by 1/n (Stan:
/// 1/log10 n). It is kept for the pinned summary.json figures; the multi-chain
/// EffectiveSampleSize(const ChainDraws&) in samplers/diagnostics/convergence.h follows Stan.
double EffectiveSampleSize(const std::vector<double>& chain);

/// Mean, sd and ESS of each column of `draws` (rows are iterations), for rows [first, end).
ChainSummary SummarizeDraws(const Eigen::MatrixXd& draws, int first);

}  // namespace bps
