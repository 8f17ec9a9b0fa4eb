#include "filters/resampling.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <boost/random/exponential_distribution.hpp>

#include "filters/mersenne_draws.h"

namespace bps {

namespace {

// How many of the four sums from c[i] the point passes (the sums are non-decreasing, so the
// passed ones come first), without branches.
inline int PassedOfFour(const std::int64_t* c, int i, std::int64_t point) {
  return (c[i] <= point) + (c[i + 1] <= point) + (c[i + 2] <= point) + (c[i + 3] <= point);
}

// The first particle from `i` whose cumulative sum is above `point`.
inline int AdvancePast(const std::int64_t* c, int i, std::int64_t point) {
  int passed;
  do {
    passed = PassedOfFour(c, i, point);
    i += passed;
  } while (passed == 4);
  return i;
}

// Inverts the weights' cumulative sum at the sorted points u[0] <= u[1] <= ... in [0, 1):
// ancestor m is the first particle i with u[m] < W_0 + ... + W_i, the last particle taking
// every remaining point (which absorbs the rounding when the weights sum to 1 - eps). The
// cumulative sums are formed first, in index order as before (the same doubles), as 64-bit
// patterns: for non-negative doubles the integer order is the numeric order, and an integer
// load and compare have a shorter latency than a floating-point one. Each point then counts
// how many of the next four sums it passes, and moves on unless it passed all four (about 2%
// of points when each particle takes about one). The points are merged as two halves at once,
// the second starting from its first point's particle (a binary search), so that two
// independent chains of loads and compares overlap: a merge is a chain of dependent steps,
// and one chain left the processor mostly waiting (a branchy merge mispredicts about half its
// tests instead).
void InvertSortedUniforms(const std::vector<double>& weights, const double* u, int count,
                          std::vector<int>& ancestors) {
  constexpr int kWindow = 4;
  const int n = static_cast<int>(weights.size());
  thread_local std::vector<std::int64_t> cumulative;
  // Sentinels past the last particle: larger than any point, so no point passes particle n - 1.
  cumulative.assign(n + kWindow, std::numeric_limits<std::int64_t>::max());
  double sum = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    sum += weights[i];
    cumulative[i] = std::bit_cast<std::int64_t>(sum);
  }
  ancestors.resize(count);
  if (count == 0) return;
  const std::int64_t* c = cumulative.data();
  const int half = count / 2;
  int first = 0;
  int second = static_cast<int>(
      std::upper_bound(c, c + std::max(n - 1, 0), std::bit_cast<std::int64_t>(u[half])) - c);
  for (int m = 0; m < half; ++m) {
    first = AdvancePast(c, first, std::bit_cast<std::int64_t>(u[m]));
    second = AdvancePast(c, second, std::bit_cast<std::int64_t>(u[half + m]));
    ancestors[m] = first;
    ancestors[half + m] = second;
  }
  if (count % 2 == 1) {
    ancestors[count - 1] = AdvancePast(c, second, std::bit_cast<std::int64_t>(u[count - 1]));
  }
}

// N sorted uniforms in O(N) into u[0 .. n): the normalised partial sums of N + 1 standard
// exponentials (Boost's ziggurat sampler, several times cheaper than -log(U)), drawn through
// MersenneDraws (the same numbers as from rng, cheaper).
void SortedUniforms(int n, Rng& rng, double* u) {
  boost::random::exponential_distribution<double> exponential;
  MersenneDraws draws(rng);
  double total = 0.0;
  for (int m = 0; m < n; ++m) {
    total += exponential(draws);
    u[m] = total;
  }
  total += exponential(draws);
  const double inverse_total = 1.0 / total;
  for (int m = 0; m < n; ++m) u[m] *= inverse_total;
}

// The points of one resampling, reused from call to call (one per thread: the filter
// resamples at every step, and an allocation per step showed in the profile).
std::vector<double>& PointScratch(int n) {
  thread_local std::vector<double> points;
  points.resize(n);
  return points;
}

}  // namespace

std::string ResamplingName(Resampling scheme) {
  switch (scheme) {
    case Resampling::kMultinomial: return "multinomial";
    case Resampling::kSystematic: return "systematic";
    case Resampling::kStratified: return "stratified";
    case Resampling::kResidual: return "residual";
  }
  return "multinomial";
}

std::optional<Resampling> ParseResampling(const std::string& name) {
  for (Resampling scheme : {Resampling::kMultinomial, Resampling::kSystematic,
                            Resampling::kStratified, Resampling::kResidual}) {
    if (ResamplingName(scheme) == name) return scheme;
  }
  return std::nullopt;
}

void Resample(Resampling scheme, const std::vector<double>& weights, Rng& rng,
              std::vector<int>& ancestors) {
  const int n = static_cast<int>(weights.size());
  if (scheme == Resampling::kResidual) {
    // floor(N W_i) copies deterministically, the remaining R draws multinomially from the
    // residual weights N W_i - floor(N W_i), normalised.
    ancestors.clear();
    std::vector<double> residual(n);
    double residual_total = 0.0;
    for (int i = 0; i < n; ++i) {
      const double expected = n * weights[i];
      const int copies = static_cast<int>(std::floor(expected));
      for (int c = 0; c < copies; ++c) ancestors.push_back(i);
      residual[i] = expected - copies;
      residual_total += residual[i];
    }
    const int remaining = n - static_cast<int>(ancestors.size());
    if (remaining <= 0) {
      ancestors.resize(n);
      return;
    }
    for (double& value : residual) value /= residual_total;
    std::vector<double>& u = PointScratch(remaining);
    SortedUniforms(remaining, rng, u.data());
    std::vector<int> extra;
    InvertSortedUniforms(residual, u.data(), remaining, extra);
    // Merge the two sorted lists so the result is sorted like the other schemes'.
    std::vector<int> merged;
    merged.reserve(n);
    std::size_t a = 0, b = 0;
    while (a < ancestors.size() || b < extra.size()) {
      if (b == extra.size() || (a < ancestors.size() && ancestors[a] <= extra[b])) {
        merged.push_back(ancestors[a++]);
      } else {
        merged.push_back(extra[b++]);
      }
    }
    ancestors = std::move(merged);
    return;
  }
  std::vector<double>& u = PointScratch(n);
  switch (scheme) {
    case Resampling::kMultinomial:
      SortedUniforms(n, rng, u.data());
      break;
    case Resampling::kStratified:
      for (int m = 0; m < n; ++m) u[m] = (m + Uniform01(rng)) / n;
      break;
    case Resampling::kSystematic: {
      const double offset = Uniform01(rng);
      for (int m = 0; m < n; ++m) u[m] = (m + offset) / n;
      break;
    }
    case Resampling::kResidual:
      break;  // above
  }
  InvertSortedUniforms(weights, u.data(), n, ancestors);
}

void ResampleSortedSystematic(const std::vector<double>& weights, const std::vector<double>& keys,
                              double uniform, std::vector<int>& ancestors) {
  const int n = static_cast<int>(weights.size());
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&keys](int a, int b) {
    return keys[a] < keys[b] || (keys[a] == keys[b] && a < b);
  });
  std::vector<double> sorted_weights(n);
  for (int i = 0; i < n; ++i) sorted_weights[i] = weights[order[i]];
  std::vector<double>& u = PointScratch(n);
  for (int m = 0; m < n; ++m) u[m] = (m + uniform) / n;
  InvertSortedUniforms(sorted_weights, u.data(), n, ancestors);
  for (int& ancestor : ancestors) ancestor = order[ancestor];
}

}  // namespace bps
