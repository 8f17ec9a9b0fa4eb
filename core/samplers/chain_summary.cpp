#include "samplers/chain_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "samplers/diagnostics/convergence.h"

namespace bps {

double EffectiveSampleSize(const std::vector<double>& chain) {
  const int n = static_cast<int>(chain.size());
  if (n < 4) return n;
  double mean = 0.0;
  for (double x : chain) mean += x;
  mean /= n;
  double variance = 0.0;
  for (double x : chain) variance += (x - mean) * (x - mean);
  variance /= n;
  // A constant chain (a PMMH run stuck at one state) carries the information of one draw.
  if (!(variance > 0.0)) return 1.0;
  // The biased (1/n) autocorrelations of every lag by FFT, O(n log n) (issue 12, point 7);
  // they equal the direct sums sum_i c_i c_{i+k} / (n gamma_0) to rounding (~1e-15).
  const std::vector<double> rho = Autocorrelation(chain, n - 1);
  // Geyer (1992): Gamma_m = rho_{2m} + rho_{2m+1} is positive and decreasing for a reversible
  // chain; sum while positive, forcing monotonicity. tau = -1 + 2 sum_m Gamma_m.
  double tau = -1.0;
  double previous_pair = std::numeric_limits<double>::infinity();
  for (int m = 0; 2 * m + 1 < n; ++m) {
    double pair = rho[2 * m] + rho[2 * m + 1];
    if (pair <= 0.0) break;
    pair = std::min(pair, previous_pair);
    tau += 2.0 * pair;
    previous_pair = pair;
  }
  // tau >= 1/n guards against an absurd ESS for anti-correlated chains.
  return n / std::max(tau, 1.0 / n);
}

ChainSummary SummarizeDraws(const Eigen::MatrixXd& draws, int first) {
  ChainSummary summary;
  const int rows = static_cast<int>(draws.rows());
  const int d = static_cast<int>(draws.cols());
  first = std::clamp(first, 0, std::max(0, rows - 1));
  summary.burn_in = first;
  const int count = rows - first;
  summary.posterior_mean = Eigen::VectorXd::Zero(d);
  summary.posterior_sd = Eigen::VectorXd::Zero(d);
  summary.ess = Eigen::VectorXd::Zero(d);
  if (count <= 0) return summary;
  for (int k = 0; k < d; ++k) {
    std::vector<double> column(count);
    for (int i = 0; i < count; ++i) column[i] = draws(first + i, k);
    double mean = 0.0;
    for (double x : column) mean += x;
    mean /= count;
    double sum_squares = 0.0;
    for (double x : column) sum_squares += (x - mean) * (x - mean);
    summary.posterior_mean[k] = mean;
    summary.posterior_sd[k] = count > 1 ? std::sqrt(sum_squares / (count - 1)) : 0.0;
    summary.ess[k] = EffectiveSampleSize(column);
  }
  return summary;
}

std::string ChainSummary::BriefReport() const {
  char buffer[256];
  const double ess_min = ess.size() > 0 ? ess.minCoeff() : 0.0;
  std::snprintf(buffer, sizeof buffer,
                "%d iterations, acceptance %.1f%%, ESS min %.1f over the last %d samples, %.2f s",
                iterations, 100.0 * acceptance_rate, ess_min,
                static_cast<int>(iterations + 1 - burn_in), seconds);
  return buffer;
}

}  // namespace bps
