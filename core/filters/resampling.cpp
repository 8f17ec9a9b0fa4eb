#include "filters/resampling.h"

#include <algorithm>
#include <cmath>

#include <boost/random/exponential_distribution.hpp>

namespace bps {

namespace {

// Inverts the weights' cumulative sum at the sorted points u[0] <= u[1] <= ... in [0, 1): a
// merge of the two sorted sequences, written without data-dependent branches (the particle
// filter resamples at every step, and a branchy merge mispredicts about half its tests).
void InvertSortedUniforms(const std::vector<double>& weights, const std::vector<double>& u,
                          std::vector<int>& ancestors) {
  const int n = static_cast<int>(weights.size());
  const int count = static_cast<int>(u.size());
  ancestors.resize(count + 1);  // one spare slot: the loop writes before it knows it is done
  double cumulative = weights[0];
  int i = 0;
  int m = 0;
  while (m < count) {
    // Take particle i for point m if u[m] lies below its cumulative weight; the last particle
    // takes every remaining point, which absorbs the rounding when the weights sum to 1 - eps.
    const bool take = (u[m] < cumulative) | (i == n - 1);
    ancestors[m] = i;
    m += take;
    const int advance = !take;
    i += advance;
    cumulative += advance ? weights[i] : 0.0;
  }
  ancestors.resize(count);
}

// N sorted uniforms in O(N): the normalised partial sums of N + 1 standard exponentials
// (Boost's ziggurat sampler, several times cheaper than -log(U)).
std::vector<double> SortedUniforms(int n, Rng& rng) {
  boost::random::exponential_distribution<double> exponential;
  std::vector<double> u(n);
  double total = 0.0;
  for (int m = 0; m < n; ++m) {
    total += exponential(rng);
    u[m] = total;
  }
  total += exponential(rng);
  const double inverse_total = 1.0 / total;
  for (double& value : u) value *= inverse_total;
  return u;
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
  std::vector<double> u;
  switch (scheme) {
    case Resampling::kMultinomial:
      u = SortedUniforms(n, rng);
      break;
    case Resampling::kStratified:
      u.resize(n);
      for (int m = 0; m < n; ++m) u[m] = (m + Uniform01(rng)) / n;
      break;
    case Resampling::kSystematic: {
      u.resize(n);
      const double offset = Uniform01(rng);
      for (int m = 0; m < n; ++m) u[m] = (m + offset) / n;
      break;
    }
    case Resampling::kResidual: {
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
      std::vector<int> extra;
      InvertSortedUniforms(residual, SortedUniforms(remaining, rng), extra);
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
  }
  InvertSortedUniforms(weights, u, ancestors);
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
  std::vector<double> u(n);
  for (int m = 0; m < n; ++m) u[m] = (m + uniform) / n;
  InvertSortedUniforms(sorted_weights, u, ancestors);
  for (int& ancestor : ancestors) ancestor = order[ancestor];
}

}  // namespace bps
