#include "math/log_sum_exp.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bps {

double LogSumExp(const std::vector<double>& values) {
  constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();
  double largest = kMinusInfinity;
  for (double value : values) largest = std::max(largest, value);
  if (largest == kMinusInfinity) return kMinusInfinity;
  double sum = 0.0;
  for (double value : values) sum += std::exp(value - largest);
  return largest + std::log(sum);
}

}  // namespace bps
