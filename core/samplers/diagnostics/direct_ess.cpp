#include "samplers/diagnostics/direct_ess.h"

#include <algorithm>
#include <limits>

namespace bps {

double DirectEffectiveSampleSize(const std::vector<double>& chain) {
  const int n = static_cast<int>(chain.size());
  if (n < 4) return n;
  double mean = 0.0;
  for (double x : chain) mean += x;
  mean /= n;
  std::vector<double> centred(n);
  for (int i = 0; i < n; ++i) centred[i] = chain[i] - mean;
  auto autocovariance = [&](int lag) {
    double sum = 0.0;
    for (int i = 0; i + lag < n; ++i) sum += centred[i] * centred[i + lag];
    return sum / n;
  };
  const double variance = autocovariance(0);
  if (!(variance > 0.0)) return 1.0;
  double tau = -1.0;
  double previous_pair = std::numeric_limits<double>::infinity();
  for (int m = 0; 2 * m + 1 < n; ++m) {
    double pair = (autocovariance(2 * m) + autocovariance(2 * m + 1)) / variance;
    if (pair <= 0.0) break;
    pair = std::min(pair, previous_pair);
    tau += 2.0 * pair;
    previous_pair = pair;
  }
  return n / std::max(tau, 1.0 / n);
}

}  // namespace bps
