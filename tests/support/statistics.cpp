#include "support/statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bps::testing {

SampleMoments Moments(const std::vector<double>& values) {
  SampleMoments moments;
  moments.count = static_cast<int>(values.size());
  if (moments.count == 0) return moments;
  double sum = 0.0;
  for (double x : values) sum += x;
  moments.mean = sum / moments.count;
  if (moments.count < 2) return moments;
  double squares = 0.0;
  for (double x : values) squares += (x - moments.mean) * (x - moments.mean);
  moments.variance = squares / (moments.count - 1);
  moments.sd = std::sqrt(moments.variance);
  moments.standard_error = moments.sd / std::sqrt(static_cast<double>(moments.count));
  return moments;
}

double VarianceStandardError(const std::vector<double>& values) {
  const SampleMoments moments = Moments(values);
  if (moments.count < 2) return 0.0;
  double fourth = 0.0;
  for (double x : values) {
    const double d = (x - moments.mean) * (x - moments.mean);
    fourth += d * d;
  }
  fourth /= moments.count;
  const double spread = fourth - moments.variance * moments.variance;
  return std::sqrt(std::max(spread, 0.0) / moments.count);
}

double BatchMeansStandardError(const std::vector<double>& chain, int batches) {
  const int n = static_cast<int>(chain.size());
  if (batches <= 0) batches = static_cast<int>(std::floor(std::sqrt(static_cast<double>(n))));
  if (batches < 2 || n < 2 * batches) throw std::invalid_argument("chain too short for batches");
  const int length = n / batches;
  // The first n - batches * length draws are dropped so every batch has the same length.
  const int start = n - batches * length;
  std::vector<double> means(batches);
  for (int b = 0; b < batches; ++b) {
    double sum = 0.0;
    for (int i = 0; i < length; ++i) sum += chain[start + b * length + i];
    means[b] = sum / length;
  }
  return Moments(means).standard_error;
}

std::vector<double> Tail(const std::vector<double>& values, int first) {
  return std::vector<double>(values.begin() + first, values.end());
}

}  // namespace bps::testing
